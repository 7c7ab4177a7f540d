#include "CommandLine.h"
#include "GuiOptions.h"
#include "MainWindow.h"
#include "QuitOnSignal.h"

#include <QApplication>
#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>
#include <memory>

int main(int argc, char *argv[])
{
    QCoreApplication::setOrganizationName(QStringLiteral("ssl-station"));
    QCoreApplication::setApplicationName(QStringLiteral("ssl-station"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SSL_STATION_VERSION));

    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);

    const ssl::app::CommandLine commandLine;
    if (commandLine.isHeadless(args)) {
        // Headless: no display needed.
        QCoreApplication app(argc, argv);
        QTextStream out(stdout);
        QTextStream err(stderr);
        ssl::app::CommandLine::useUtf8(out);
        ssl::app::CommandLine::useUtf8(err);
        const int code = commandLine.runHeadless(app.arguments(), out, err);
        out.flush();
        err.flush();
        return code;
    }

    // `gui` options are checked before any display is needed.
    std::optional<ssl::app::GuiOptions> options;
    if (ssl::app::GuiOptions::isGuiCommand(args)) {
        QString why;
        options = ssl::app::GuiOptions::parse(args, &why);
        if (!options) {
            QTextStream err(stderr);
            ssl::app::CommandLine::useUtf8(err);
            err << "ssl-station gui: " << why << "\n(ssl-station gui --help lists the options)\n";
            return 2;
        }
    }
    QApplication app(argc, argv);
    // SIGTERM / SIGINT close the window as Quit does (settings saved, ports closed).
    ssl::app::QuitOnSignal quitOnSignal;
    // The remembered session, then the options over it. A port that cannot
    // be opened (radio unplugged, address taken) or a remembered file that
    // cannot be read is reported here and in the window; it stays up on what works.
    ssl::app::MainWindow window(nullptr, options ? &*options : nullptr);
    QObject::connect(&quitOnSignal, &ssl::app::QuitOnSignal::received, &window, &QWidget::close);
    {
        QTextStream err(stderr);
        ssl::app::CommandLine::useUtf8(err);
        for (const QString &problem : window.startupProblems())
            err << "ssl-station gui: " << problem << "\n";
    }
    window.show();
    return app.exec();
}
