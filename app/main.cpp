#include "CommandLine.h"
#include "GuiOptions.h"
#include "MainWindow.h"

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
    ssl::app::MainWindow window;
    if (options) {
        // A port that cannot be opened (radio unplugged, address taken) is
        // reported here and in the status bar; the window stays up on what works.
        QTextStream err(stderr);
        ssl::app::CommandLine::useUtf8(err);
        for (const QString &problem : window.apply(*options))
            err << "ssl-station gui: " << problem << "\n";
    }
    window.show();
    return app.exec();
}
