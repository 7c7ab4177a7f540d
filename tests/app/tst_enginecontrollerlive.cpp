// EngineController on live ports (loopback only): a bad source spec keeps
// the running simulation; an SSL-Vision source on 127.0.0.1 with a grSim sink
// and the referee; HALT from the game controller reaches the snapshot.
#include "EngineController.h"
#include "../common/LoopbackPort.h"

#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"
#include "sim/ScenarioFile.h"

#include <QUdpSocket>
#include <QtTest>

#include <chrono>

using namespace ssl;
using ssl::app::EngineController;

namespace {
double unixNow()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
} // namespace

class TestEngineControllerLive : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void switchesSourcesSinksAndReferee()
    {
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
        QVERIFY2(load.scenario, qPrintable(load.error));
        EngineController c;
        c.startSimulation(*load.scenario);
        QTRY_VERIFY_WITH_TIMEOUT(c.latest() && c.latest()->simulated, 5000);

        // Bad specs: a message, and the simulation keeps running.
        QString error;
        QVERIFY(!c.startLive(QStringLiteral("webcam"), QStringLiteral("none"), {}, {}, &error));
        QVERIFY(error.contains(QStringLiteral("unknown source")));
        QVERIFY(!c.startLive(QStringLiteral("camera:0"), QStringLiteral("none"), {}, {}, &error));
        QVERIFY(error.contains(QStringLiteral("calibration")));
        QVERIFY(c.running());
        QCOMPARE(c.sourceSpec(), QStringLiteral("sim"));
        QVERIFY(!c.setSinkSpec(QStringLiteral("grsim:x"), &error));
        QCOMPARE(c.sinkSpec(), QStringLiteral("simulator"));
        const auto cycle = c.latest()->cycle;
        QTRY_VERIFY_WITH_TIMEOUT(c.latest()->cycle > cycle + 5, 5000);

        // SSL-Vision on 127.0.0.1 with a grSim sink on 127.0.0.1.
        const quint16 visionPort = freeLoopbackPort();
        QUdpSocket grsim;
        QVERIFY(grsim.bind(QHostAddress(QHostAddress::LocalHost), 0));
        const QString vision = QStringLiteral("ssl-vision:127.0.0.1:%1").arg(visionPort);
        QVERIFY2(c.startLive(vision, QStringLiteral("grsim:127.0.0.1:%1").arg(grsim.localPort()), {}, {}, &error),
                 qPrintable(error));
        QCOMPARE(c.sourceSpec(), vision);
        QVERIFY(!c.setSinkSpec(QStringLiteral("simulator"), &error)); // no simulator any more
        QVERIFY(error.contains(QStringLiteral("simulator")));
        const quint16 refereePort = freeLoopbackPort();
        QVERIFY2(c.setReferee(true, QStringLiteral("127.0.0.1:%1").arg(refereePort), &error), qPrintable(error));

        net::SslVisionPublisher::Options po;
        po.target = {QHostAddress(QHostAddress::LocalHost), visionPort, {}};
        net::SslVisionPublisher pub(po);
        c.setIntent(loop::GoToIntent{{Team::Blue, 1}, {{1.0, 0.0}, std::nullopt}});
        std::uint32_t n = 0;
        auto publish = [&] {
            DetectionFrame f;
            f.frameNumber = ++n;
            f.captureTime_s = f.sentTime_s = unixNow();
            RobotDetection r;
            r.robot = {Team::Blue, 1};
            f.robots.push_back(r);
            pub.publish(f);
            return c.latest() && !c.latest()->simulated && c.latest()->framesUsed > 0;
        };
        QTRY_VERIFY_WITH_TIMEOUT(publish(), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(grsim.hasPendingDatagrams(), 5000);
        QCOMPARE(c.latest()->mode, loop::GameMode::Running);

        net::RefereeState halt;
        halt.command = net::RefereeState::Command::Halt;
        halt.commandCounter = 3;
        halt.packetTime_s = unixNow();
        QUdpSocket gc;
        QVERIFY(gc.writeDatagram(net::RefereeConversion::serialize(halt), QHostAddress(QHostAddress::LocalHost), refereePort) > 0);
        QTRY_VERIFY_WITH_TIMEOUT((publish(), c.latest()->mode == loop::GameMode::Halted && c.latest()->referee), 5000);
        QCOMPARE(c.latest()->referee->command, net::RefereeState::Command::Halt);
        QVERIFY(c.setReferee(false));
        c.shutdown();
        QVERIFY(!c.running());
    }
};

QTEST_GUILESS_MAIN(TestEngineControllerLive)
#include "tst_enginecontrollerlive.moc"
