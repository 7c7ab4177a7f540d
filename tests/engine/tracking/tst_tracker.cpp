// The tracker on synthetic detections with known motion and noise.
#include "tracking/Tracker.h"
#include "tracking/TrackerConfigFile.h"

#include <QtTest>

#include <random>

using namespace ssl;
using namespace ssl::tracking;

namespace {
DetectionFrame frame(double t, int camera, std::vector<RobotDetection> robots, std::vector<BallDetection> balls = {})
{
    DetectionFrame f;
    f.captureTime_s = t;
    f.cameraId = camera;
    f.robots = std::move(robots);
    f.balls = std::move(balls);
    return f;
}
RobotDetection robot(RobotId id, Eigen::Vector2d p, double theta)
{
    RobotDetection d;
    d.robot = id;
    d.position_m = p;
    d.orientation_rad = theta;
    return d;
}
BallDetection ball(Eigen::Vector2d p)
{
    BallDetection b;
    b.position_m = p;
    return b;
}
} // namespace

class TestTracker : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void estimatesVelocityAndBeatsRawNoise()
    {
        Tracker tracker;
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 0.003);
        const RobotId id{Team::Blue, 4};
        const Eigen::Vector2d v(1.2, -0.5);
        double raw2 = 0, tracked2 = 0;
        int n = 0;
        Eigen::Vector2d meanVelocity = Eigen::Vector2d::Zero();
        double meanOmega = 0.0;
        for (int k = 0; k < 300; ++k) {
            const double t = k / 60.0;
            const Eigen::Vector2d truth = Eigen::Vector2d(-1, 1) + v * t;
            const Eigen::Vector2d meas = truth + Eigen::Vector2d(noise(rng), noise(rng));
            tracker.update({frame(t, 0, {robot(id, meas, 0.3 + 0.5 * t)})});
            if (k > 60) {
                raw2 += (meas - truth).squaredNorm();
                tracked2 += (tracker.world(t).robot(id)->position_m - truth).squaredNorm();
                meanVelocity += tracker.world(t).robot(id)->velocity_mps;
                meanOmega += tracker.world(t).robot(id)->angularVelocity_radps;
                ++n;
            }
        }
        // Unbiased: the estimates average to the true velocities (one
        // estimate alone is ±0.1 m/s with 3 mm noise at 60 Hz and this
        // process noise — the price of following a 10 m/s² manoeuvre).
        meanVelocity /= n;
        meanOmega /= n;
        QVERIFY2((meanVelocity - v).norm() < 0.02, qPrintable(QString::number((meanVelocity - v).norm())));
        QVERIFY(std::abs(meanOmega - 0.5) < 0.02);
        // q T³ / σ² ≈ 1 here: the steady-state position gain is ~0.7, so the
        // error shrinks to about √0.7 ≈ 0.84 of the raw noise.
        QVERIFY2(std::sqrt(tracked2 / n) < 0.9 * std::sqrt(raw2 / n), qPrintable(QString::number(std::sqrt(tracked2 / raw2))));
        // Predicting 150 ms ahead lands on the straight-line future.
        const Eigen::Vector2d future = Eigen::Vector2d(-1, 1) + v * (299 / 60.0 + 0.15);
        QVERIFY((tracker.world(299 / 60.0 + 0.15).robot(id)->position_m - future).norm() < 0.02);
    }

    void orientationWrapsAcrossPi()
    {
        Tracker tracker;
        const RobotId id{Team::Yellow, 1};
        for (int k = 0; k < 120; ++k) {
            const double t = k / 60.0;
            const double theta = std::remainder(3.0 + 1.0 * t, 2 * M_PI); // crosses +π at t ≈ 0.14 s
            tracker.update({frame(t, 0, {robot(id, {0, 0}, theta)})});
        }
        const auto *r = tracker.world(119 / 60.0).robot(id);
        QVERIFY(std::abs(r->angularVelocity_radps - 1.0) < 0.05);
        QVERIFY(std::abs(std::remainder(r->orientation_rad - (3.0 + 119 / 60.0), 2 * M_PI)) < 0.02);
    }

    void twoCamerasInTheOverlapAreFused()
    {
        Tracker one, two;
        std::mt19937 rng(5);
        std::normal_distribution<double> noise(0.0, 0.004);
        const RobotId id{Team::Blue, 0};
        double e1 = 0, e2 = 0;
        for (int k = 0; k < 200; ++k) {
            const double t = k / 60.0;
            const Eigen::Vector2d a(noise(rng), noise(rng)), b(noise(rng), noise(rng));
            one.update({frame(t, 0, {robot(id, a, 0)})});
            two.update({frame(t, 1, {robot(id, b, 0)}), frame(t, 0, {robot(id, a, 0)})});
            if (k > 50) {
                e1 += one.world(t).robot(id)->position_m.squaredNorm();
                e2 += two.world(t).robot(id)->position_m.squaredNorm();
            }
        }
        QVERIFY(e2 < 0.8 * e1); // twice the measurements: smaller error
    }

    void coastsThenDropsThenReacquiresElsewhere()
    {
        TrackerConfig c;
        c.robotTimeout_s = 0.3;
        Tracker tracker(c);
        const RobotId id{Team::Blue, 2};
        for (int k = 0; k < 30; ++k)
            tracker.update({frame(k / 60.0, 0, {robot(id, {k / 60.0, 0}, 0)})});
        const double last = 29 / 60.0;
        tracker.update({frame(last + 0.1, 0, {})});
        tracker.expire(last + 0.1);
        const auto *coast = tracker.world(last + 0.1).robot(id);
        QVERIFY(coast && !coast->visible);
        QVERIFY(std::abs(coast->position_m.x() - (last + 0.1)) < 0.02); // still moving at 1 m/s
        QVERIFY(coast->positionStd_m > tracker.world(last).robot(id)->positionStd_m);
        tracker.expire(last + 0.31);
        QVERIFY(!tracker.world(last + 0.31).robot(id));
        QCOMPARE(tracker.stats().robotTracksDropped, std::uint64_t(1));
        // A robot seen far from its track several frames in a row: new track there.
        Tracker t2;
        for (int k = 0; k < 10; ++k)
            t2.update({frame(k / 60.0, 0, {robot(id, {0, 0}, 0)})});
        t2.update({frame(11 / 60.0, 0, {robot(id, {2, 2}, 0)})});
        QVERIFY(t2.world(11 / 60.0).robot(id)->position_m.norm() < 0.05); // one outlier: ignored
        t2.update({frame(12 / 60.0, 0, {robot(id, {2, 2}, 0)})});
        t2.update({frame(13 / 60.0, 0, {robot(id, {2, 2}, 0)})});
        QVERIFY((t2.world(13 / 60.0).robot(id)->position_m - Eigen::Vector2d(2, 2)).norm() < 0.01);
        QCOMPARE(t2.stats().robotTrackResets, std::uint64_t(1));
    }

    void ballNeedsConfirmationAndPicksTheRealOne()
    {
        Tracker tracker;
        // A real ball rolling, plus a one-frame phantom far away.
        for (int k = 0; k < 10; ++k) {
            std::vector<BallDetection> balls{ball({0.5 * k / 60.0, 0})};
            if (k == 4)
                balls.push_back(ball({3, 3}));
            tracker.update({frame(k / 60.0, 0, {}, balls)});
            if (k < 2)
                QVERIFY(!tracker.world(k / 60.0).ball); // not confirmed yet
        }
        const auto w = tracker.world(9 / 60.0);
        QVERIFY(w.ball);
        QVERIFY(w.ball->position_m.norm() < 0.2);
        QCOMPARE(tracker.stats().ballTracksCreated, std::uint64_t(2));
    }

    void configFileIsStrict()
    {
        QString error;
        auto c = TrackerConfigFile::parse(R"({"robot_position_noise_m": 0.004, "ball_timeout_s": 0.8})", &error);
        QVERIFY(c);
        QCOMPARE(c->robotPositionNoise_m, 0.004);
        QCOMPARE(c->ballTimeout_s, 0.8);
        QCOMPARE(c->robotTimeout_s, TrackerConfig{}.robotTimeout_s);
        QVERIFY(!TrackerConfigFile::parse(R"({"robot_position_noise": 0.004})", &error));
        QVERIFY2(error.contains("robot_position_noise"), qPrintable(error));
        QVERIFY(!TrackerConfigFile::parse(R"({"robot_timeout_s": -1})", &error));
        QVERIFY2(error.contains("robot_timeout_s"), qPrintable(error));
        QVERIFY(!TrackerConfigFile::parse("{", &error));
        // Round trip.
        TrackerConfig d;
        d.ballGate_m = 0.7;
        d.outliersToReset = 5;
        auto back = TrackerConfigFile::parse(TrackerConfigFile::serialize(d), &error);
        QVERIFY(back && back->ballGate_m == 0.7 && back->outliersToReset == 5);
    }
};

QTEST_GUILESS_MAIN(TestTracker)
#include "tst_tracker.moc"
