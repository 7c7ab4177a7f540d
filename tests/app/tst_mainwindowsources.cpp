// The window's source / sink switching without dialogs (offscreen, loopback
// only): a bad spec keeps the simulation and the combos; an SSL-Vision source
// turns the simulator's radio into "none"; the simulator sink is refused then.
#include "EngineController.h"
#include "MainWindow.h"

#include <QComboBox>
#include <QStandardPaths>
#include <QUdpSocket>
#include <QtTest>

using ssl::app::MainWindow;

class TestMainWindowSources : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void switchesAndRefusesClearly()
    {
        MainWindow w;
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->simulated, 5000);
        QString error;
        QVERIFY(!w.startLiveSource(QStringLiteral("webcam"), {}, &error));
        QVERIFY(error.contains(QStringLiteral("unknown source")));
        QCOMPARE(w.engine()->sourceSpec(), QStringLiteral("sim"));
        QVERIFY(!w.selectSink(QStringLiteral("radio:/dev/nonexistent-tty"), &error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("simulator"));

        QUdpSocket probe;
        QVERIFY(probe.bind(QHostAddress(QHostAddress::LocalHost), 0));
        const quint16 port = probe.localPort();
        probe.close();
        QVERIFY2(w.startLiveSource(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(port), {}, &error), qPrintable(error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("none"));
        QVERIFY(!w.selectSink(QStringLiteral("simulator"), &error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("none"));
        QVERIFY(w.selectSink(QStringLiteral("grsim:127.0.0.1:%1").arg(port), &error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("grsim:127.0.0.1:%1").arg(port));
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && !w.engine()->latest()->simulated, 5000);
        // Back to the simulator: its radio again.
        w.selectSource(0);
        QCOMPARE(w.engine()->sourceSpec(), QStringLiteral("sim"));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("simulator"));
    }
};

QTEST_MAIN(TestMainWindowSources)
#include "tst_mainwindowsources.moc"
