#include "CommandLine.h"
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
        const int code = commandLine.runHeadless(app.arguments(), out, err);
        out.flush();
        err.flush();
        return code;
    }

    QApplication app(argc, argv);
    ssl::app::MainWindow window;
    window.show();
    return app.exec();
}
