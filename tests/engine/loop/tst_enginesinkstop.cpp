// Every sink stops the robots: when the source goes silent (once, 0.25 s
// after the last frame; the next frame drives again), on HALT, when the
// engine lets a sink go (another sink, or none) and when the engine ends.
// A scripted source and a recording sink on an injected clock: the expected
// commands follow from the script, nothing depends on the wall clock.
#include "loop/Engine.h"

#include <QtTest>

#include <memory>

using namespace ssl;
using namespace ssl::loop;

namespace {

const RobotId kBlue0{Team::Blue, 0};

struct ScriptedSource : DetectionSource
{
    std::vector<DetectionFrame> pending;
    QString sourceName() const override { return QStringLiteral("script"); }
    std::vector<DetectionFrame> takeDetections() override { return std::exchange(pending, {}); }
    void frameAt(double t)
    {
        DetectionFrame f;
        f.captureTime_s = f.sentTime_s = t;
        RobotDetection r;
        r.robot = kBlue0;
        f.robots.push_back(r);
        pending.push_back(f);
    }
};

struct RecordingSink : CommandSink
{
    std::vector<std::vector<RobotCommand>> sent;
    QString sinkName() const override { return QStringLiteral("recorder"); }
    void sendCommands(const std::vector<RobotCommand> &commands) override { sent.push_back(commands); }
    std::vector<RobotTelemetry> takeTelemetry() override { return {}; }

    bool lastIsStopOfBlue0() const
    {
        if (sent.empty() || sent.back().size() != 1)
            return false;
        const RobotCommand &c = sent.back().front();
        return c.robot == kBlue0 && c.halt && c.vx_mps == 0.0 && c.vy_mps == 0.0 && c.omega_radps == 0.0;
    }
    bool lastDrives() const
    {
        return !sent.empty() && sent.back().size() == 1 && !sent.back().front().halt &&
               std::hypot(sent.back().front().vx_mps, sent.back().front().vy_mps) > 0.0;
    }
};

struct Rig
{
    double t = 100.0;
    std::shared_ptr<ScriptedSource> source = std::make_shared<ScriptedSource>();
    std::shared_ptr<RecordingSink> sink = std::make_shared<RecordingSink>();
    std::unique_ptr<Engine> engine = std::make_unique<Engine>();

    Rig()
    {
        engine->setClock([this] { return t; });
        engine->setSource(source);
        engine->setSink(sink);
        engine->setIntent(GoToIntent{kBlue0, {Eigen::Vector2d(1.0, 0.0), std::nullopt}});
    }
    // Frames every 1/60 s for `seconds`, one cycle each.
    void drive(double seconds)
    {
        const double end = t + seconds;
        while (t < end) {
            source->frameAt(t);
            engine->cycle();
            t += 1.0 / 60.0;
        }
    }
    void silence(double seconds)
    {
        const double end = t + seconds;
        while (t < end) {
            engine->cycle();
            t += 0.01;
        }
    }
};

} // namespace

class TestEngineSinkStop : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void lostSourceStopsOnceThenDrivesAgain()
    {
        Rig rig;
        rig.drive(0.5);
        QVERIFY(rig.sink->lastDrives());
        const size_t before = rig.sink->sent.size();
        rig.silence(0.2); // < 0.25 s: nothing sent
        QCOMPARE(rig.sink->sent.size(), before);
        rig.silence(0.2); // past 0.25 s: one stop
        QCOMPARE(rig.sink->sent.size(), before + 1);
        QVERIFY(rig.sink->lastIsStopOfBlue0());
        rig.silence(2.0); // still silent: not repeated
        QCOMPARE(rig.sink->sent.size(), before + 1);
        rig.drive(0.1); // the source is back
        QVERIFY(rig.sink->lastDrives());
    }

    void haltStopsAtOnce()
    {
        Rig rig;
        rig.drive(0.3);
        QVERIFY(rig.sink->lastDrives());
        rig.engine->setIntent(HaltIntent{});
        QVERIFY(rig.sink->lastIsStopOfBlue0());
        rig.drive(0.1);
        QVERIFY(rig.sink->lastIsStopOfBlue0()); // every cycle while halted
    }

    void aSinkLetGoStopsWhatItDrove()
    {
        Rig rig;
        rig.drive(0.3);
        auto other = std::make_shared<RecordingSink>();
        rig.engine->setSink(other);
        QVERIFY(rig.sink->lastIsStopOfBlue0());
        QVERIFY(other->sent.empty());
        rig.drive(0.1);
        QVERIFY(other->lastDrives());
        rig.engine->setSink(nullptr); // "none"
        QVERIFY(other->lastIsStopOfBlue0());
    }

    void engineEndStops()
    {
        Rig rig;
        rig.drive(0.3);
        QVERIFY(rig.sink->lastDrives());
        rig.engine.reset(); // run exits, the window closes
        QVERIFY(rig.sink->lastIsStopOfBlue0());
    }
};

QTEST_GUILESS_MAIN(TestEngineSinkStop)
#include "tst_enginesinkstop.moc"
