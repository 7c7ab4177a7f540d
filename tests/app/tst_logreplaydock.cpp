// The log player dock driving a replay in the running engine (offscreen):
// opening a log: source shows the dock; pause holds the engine's picture;
// seeking, stepping and jumping to a referee event reach the engine thread
// (its tracker starts afresh after a jump); going back to the simulator
// hides the dock again.
#include "EngineController.h"
#include "MainWindow.h"
#include "widgets/log/LogPlayerPanel.h"
#include "net/LogPlayer.h"
#include "net/MatchLogWriter.h"

#include <QComboBox>
#include <QDockWidget>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <map>
#include <set>

using namespace ssl;
using ssl::app::MainWindow;

namespace {
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000; // an arbitrary match start [ns]
constexpr int kFrames = 600;                            // 10 s at 60 Hz
const RobotId kRobot{Team::Blue, 3};

// Frame k is received 1 ms after k/60 s (so a seek to k/60 s makes it the
// next frame out) and shows blue 3 at x = −1 + 0.2·(k/60) m, y = 0.3 m; the ball lies at
// (1, −1). Referee at 10 Hz: HALT before 2 s, STOP until 5 s, then FORCE_START.
double robotX(int k) { return -1.0 + 0.2 * k / 60.0; }

QString writeLog(const QString &path)
{
    net::MatchLogWriter w;
    if (!w.open(path))
        return {};
    for (int k = 0; k < kFrames; ++k) {
        DetectionFrame f;
        f.frameNumber = static_cast<std::uint32_t>(k);
        f.captureTime_s = 1.7e9 + k / 60.0;
        f.sentTime_s = f.captureTime_s + 0.004;
        RobotDetection r;
        r.robot = kRobot;
        r.position_m = {robotX(k), 0.3};
        f.robots.push_back(r);
        BallDetection b;
        b.position_m = {1.0, -1.0};
        f.balls.push_back(b);
        const FieldGeometry g = FieldGeometry::divisionB();
        const std::int64_t t = kT0 + static_cast<std::int64_t>(k) * 1'000'000'000 / 60 + 1'000'000;
        if (!w.writeVision(t, &f, k == 0 ? &g : nullptr))
            return {};
    }
    for (int i = 0; i < 100; ++i) {
        net::RefereeState s;
        s.command = i < 20   ? net::RefereeState::Command::Halt
                    : i < 50 ? net::RefereeState::Command::Stop
                             : net::RefereeState::Command::ForceStart;
        s.commandCounter = i < 20 ? 1u : i < 50 ? 2u : 3u;
        s.packetTime_s = 1.7e9 + i / 10.0;
        if (!w.writeReferee(kT0 + i * 100'000'000LL, s))
            return {};
    }
    w.close();
    return path;
}

// Every frame number the engine's snapshots showed (idle snapshots between
// frames carry none, so the latest one alone would miss a single step).
struct FramesSeen
{
    std::set<std::uint32_t> numbers;
    bool used(std::uint32_t frame) const { return numbers.count(frame) > 0; }
};

std::optional<double> trackedX(const loop::WorldSnapshotPtr &s)
{
    if (!s)
        return std::nullopt;
    for (const auto &r : s->robots)
        if (r.robot == kRobot && r.tracked)
            return r.tracked->position_m.x();
    return std::nullopt;
}
} // namespace

class TestLogReplayDock : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void dockDrivesTheEngine()
    {
        QTemporaryDir dir;
        const QString log = writeLog(dir.filePath(QStringLiteral("match.log")));
        QVERIFY(!log.isEmpty());

        MainWindow w;
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->simulated, 5000);
        QVERIFY(w.logPlayerDock()->isHidden());
        QVERIFY(!w.logPlayer()->player());

        FramesSeen seen;
        std::map<std::uint32_t, loop::WorldSnapshotPtr> byFrame;
        connect(w.engine(), &app::EngineController::snapshotUpdated, this, [&](const loop::WorldSnapshotPtr &s) {
            for (const DetectionFrame &f : s->detections) {
                seen.numbers.insert(f.frameNumber);
                byFrame[f.frameNumber] = s;
            }
        });
        QString error;
        QVERIFY2(w.startLiveSource(QStringLiteral("log:") + log, {}, &error), qPrintable(error));
        QVERIFY(!w.logPlayerDock()->isHidden());
        net::LogPlayer *player = w.logPlayer()->player();
        QVERIFY(player);
        QCOMPARE(player, w.engine()->logPlayer().get());
        QCOMPARE(player->visionFrames(), size_t(kFrames));
        QCOMPARE(w.logPlayer()->eventList()->count(), 3); // HALT, STOP, FORCE_START
        QVERIFY(std::abs(player->duration_s() - (599.0 / 60.0 + 0.001)) < 1e-6); // the last frame
        QCOMPARE(w.logPlayer()->timeline()->maximum(), 9984);

        // It plays on its own: the engine follows the log and the panel its position.
        QTRY_VERIFY_WITH_TIMEOUT(trackedX(w.engine()->latest()).has_value(), 5000);
        QVERIFY(player->playing());
        QTRY_VERIFY_WITH_TIMEOUT(w.logPlayer()->timeText() != QStringLiteral("0:00.0 / 0:10.0"), 5000);

        // Pause: the position and the engine's picture stand still.
        w.logPlayer()->playButton()->click();
        QVERIFY(!player->playing());
        const double held = player->position_s();
        QTest::qWait(300);
        QCOMPARE(player->position_s(), held);

        // Seek to 7.5 s on the timeline, then one step: frame 450 (7.5 s)
        // reaches the engine, whose tracker starts afresh there.
        w.logPlayer()->timeline()->setValue(7500);
        QCOMPARE(player->position_s(), 7.5);
        w.logPlayer()->stepForwardButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(seen.used(450), 5000);
        QVERIFY(!seen.used(451)); // paused: one step is one frame
        {
            const auto s = byFrame[450];
            QVERIFY(trackedX(s).has_value());
            QVERIFY2(std::abs(*trackedX(s) - robotX(450)) < 0.01, qPrintable(QString::number(*trackedX(s))));
            QVERIFY(s->referee);
            QCOMPARE(s->referee->command, net::RefereeState::Command::ForceStart);
            QCOMPARE(s->mode, loop::GameMode::Running);
        }
        QVERIFY(w.logPlayer()->timeText().startsWith(QStringLiteral("0:07.5")));

        // Back in time: the referee event list jumps to STOP at 2.0 s; a step
        // hands out frame 120, and the engine is in STOP with the robot there
        // (a tracker that kept its 7.5 s track would have refused the old frame).
        w.logPlayer()->eventList()->setCurrentRow(1);
        QVERIFY(std::abs(player->position_s() - 2.0) < 1e-6);
        w.logPlayer()->stepForwardButton()->click();
        seen.numbers.clear();
        QTRY_VERIFY_WITH_TIMEOUT(seen.used(120), 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->latest()->mode, loop::GameMode::Stopped, 5000);
        {
            const auto s = byFrame[120];
            QVERIFY(std::abs(*trackedX(s) - robotX(120)) < 0.01);
            QCOMPARE(s->referee->command, net::RefereeState::Command::Stop);
        }
        QVERIFY(w.logPlayer()->refereeText().contains(QStringLiteral("STOP")));
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            w.grab().save(qEnvironmentVariable("SSL_SCREENSHOT_DIR") + QStringLiteral("/station-log-replay.png"));

        // Step back: the frame before the one shown (119).
        w.logPlayer()->stepBackButton()->click();
        seen.numbers.clear();
        QTRY_VERIFY_WITH_TIMEOUT(seen.used(119), 5000);

        // Speed reaches the player the engine advances; playing resumes.
        w.logPlayer()->speedBox()->setCurrentIndex(w.logPlayer()->speedBox()->findData(4.0));
        QCOMPARE(player->speed(), 4.0);
        w.logPlayer()->playButton()->click();
        QVERIFY(player->playing());
        QTRY_VERIFY_WITH_TIMEOUT(player->position_s() > 2.5, 5000);

        // Back to the simulator: no log, no dock.
        w.selectSource(ssl::app::MainWindow::SourceKind::SimDetections);
        QCOMPARE(w.engine()->sourceSpec(), QStringLiteral("sim"));
        QVERIFY(!w.engine()->logPlayer());
        QVERIFY(!w.logPlayer()->player());
        QVERIFY(w.logPlayerDock()->isHidden());
    }
};

QTEST_MAIN(TestLogReplayDock)
#include "tst_logreplaydock.moc"
