// The window's source / sink switching without dialogs (offscreen, loopback
// only): a bad spec keeps the simulation and the combos; an SSL-Vision source
// turns the simulator's radio into "none"; the simulator sink is refused then.
#include "EngineController.h"
#include "MainWindow.h"
#include "../common/LoopbackPort.h"

#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"

#include <QComboBox>
#include <QLabel>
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

        const quint16 port = freeLoopbackPort();
        QVERIFY2(w.startLiveSource(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(port), {}, &error), qPrintable(error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("none"));
        QVERIFY(!w.selectSink(QStringLiteral("simulator"), &error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("none"));
        QVERIFY(w.selectSink(QStringLiteral("grsim:127.0.0.1:%1").arg(port), &error));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("grsim:127.0.0.1:%1").arg(port));
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && !w.engine()->latest()->simulated, 5000);
        // Back to the simulator: its radio again.
        w.selectSource(ssl::app::MainWindow::SourceKind::SimDetections);
        QCOMPARE(w.engine()->sourceSpec(), QStringLiteral("sim"));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("simulator"));
    }

    void statusBarCountsWhatArrives()
    {
        // SSL-Vision and the referee on loopback ports: one good and two bad
        // vision datagrams, one referee message with 83 s left in the stage.
        MainWindow w;
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest(), 5000);
        const quint16 visionPort = freeLoopbackPort(), refereePort = freeLoopbackPort();
        QString error;
        QVERIFY2(w.startLiveSource(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(visionPort), {}, &error),
                 qPrintable(error));
        QVERIFY2(w.engine()->setReferee(true, QStringLiteral("127.0.0.1:%1").arg(refereePort), &error),
                 qPrintable(error));

        QUdpSocket tx;
        const QHostAddress lo(QHostAddress::LocalHost);
        ssl::DetectionFrame f;
        f.cameraId = 0;
        f.frameNumber = 1;
        f.captureTime_s = 1.7e9;
        f.sentTime_s = 1.7e9 + 0.001;
        tx.writeDatagram(ssl::net::SslVisionPublisher::encode(&f, nullptr), lo, visionPort);
        tx.writeDatagram(QByteArray("\xff\xff\xff not protobuf"), lo, visionPort);
        tx.writeDatagram(QByteArray(1, '\x0a'), lo, visionPort); // a field tag with its length cut off
        ssl::net::RefereeState r;
        r.command = ssl::net::RefereeState::Command::Stop;
        r.stage = ssl::net::RefereeState::Stage::NormalFirstHalf;
        r.commandCounter = 4;
        r.packetTime_s = 1.7e9;
        r.stageTimeLeft_s = 83.4;
        r.yellow.name = QStringLiteral("Tigers");
        r.yellow.score = 2;
        r.blue.score = 1;
        tx.writeDatagram(ssl::net::RefereeConversion::serialize(r), lo, refereePort);

        QTRY_VERIFY_WITH_TIMEOUT(w.inputStatusLabel()->text().contains(QStringLiteral("SSL-Vision 1 ok")), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.inputStatusLabel()->text().contains(QStringLiteral("2 rejected")), 5000);
        QVERIFY2(w.inputStatusLabel()->toolTip().contains(QStringLiteral("3 datagrams")),
                 qPrintable(w.inputStatusLabel()->toolTip()));
        QTRY_VERIFY_WITH_TIMEOUT(w.inputStatusLabel()->text().contains(QStringLiteral("referee 1 ok")), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.refereeStatusLabel()->text().contains(QStringLiteral("STOP")), 5000);
        const QString referee = w.refereeStatusLabel()->text();
        QVERIFY2(referee.contains(QStringLiteral("Tigers 2 : 1 blue")), qPrintable(referee));
        QVERIFY2(referee.contains(QStringLiteral("1:23 left")), qPrintable(referee));
        // The camera stamped 1.7e9 s (Nov 2023): years behind the station's
        // clock, an absurd offset shown in red, with the details in the tooltip.
        QTRY_VERIFY_WITH_TIMEOUT(w.clockStatusLabel()->text().contains(QStringLiteral(" years")), 5000);
        const QString clock = w.clockStatusLabel()->text();
        QVERIFY2(clock.contains(QStringLiteral("clock \u2212")) && clock.contains(QStringLiteral("#d22")), qPrintable(clock));
        QVERIFY2(w.clockStatusLabel()->toolTip().contains(QStringLiteral("camera 0: offset \u2212")),
                 qPrintable(w.clockStatusLabel()->toolTip()));
    }
};

QTEST_MAIN(TestMainWindowSources)
#include "tst_mainwindowsources.moc"
