// ssl-station run: the headless match loop, its JSON report and its errors.
#include "CliRun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

using ssl::app::CommandLine;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("run"), args);
}
} // namespace

class TestRunCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void twoRobotsReachTheirGoals()
    {
        const Run r = run({"--goto", "blue0:1,-1,90;blue1:0.5,1.2", "--duration", "4", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray robots = o["robots"].toArray();
        QCOMPARE(robots.size(), 2);
        for (const auto &v : robots) {
            const QJsonObject robot = v.toObject();
            QVERIFY(robot["error_m"].toDouble() < 0.02);
            QVERIFY(robot["time_to_reach_s"].isDouble());
            QVERIFY(robot["time_to_reach_s"].toDouble() < 3.0);
            // At least the straight-line distance was driven, not wildly more.
            const double straight = std::hypot(robot["goal"].toArray()[0].toDouble() - (-1.0),
                                               robot["goal"].toArray()[1].toDouble() - (robot["id"].toInt() == 0 ? -0.5 : 0.5));
            QVERIFY(robot["path_length_m"].toDouble() >= straight - 0.02);
            QVERIFY(robot["path_length_m"].toDouble() < 1.3 * straight);
            QVERIFY(robot["max_speed_mps"].toDouble() <= 2.05);
        }
        QVERIFY(std::abs(robots[0].toObject()["heading_error_deg"].toDouble()) < 2.0);
        QCOMPARE(o["collisions"].toObject()["robot_robot"].toDouble(), 0.0);
        QVERIFY(o["latency_ms"].toObject()["p99"].toDouble() > 0.0);
        const QJsonObject tracking = o["tracking"].toObject();
        // Scenario vision noise is σ = 2 mm per axis: raw RMSE ≈ 2√2 = 2.8 mm.
        QVERIFY(std::abs(tracking["raw_rmse_mm"].toDouble() - 2.83) < 0.3);
        QVERIFY(tracking["tracked_rmse_mm"].toDouble() < tracking["raw_rmse_mm"].toDouble());
        QVERIFY(tracking["predicted_150ms_rmse_mm"].toDouble() > tracking["predicted_at_horizon_rmse_mm"].toDouble());
    }

    void thesisLatencyIsMeasuredAndPredictedAcross()
    {
        const Run r = run({"--goto", "blue0:1,-0.5", "--duration", "5", "--vision-latency-ms", "150", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(std::abs(o["latency_ms"].toObject()["p50"].toDouble() - 150.0) < 2.0);
        QVERIFY(o["tracking"].toObject()["horizon_ms"].toDouble() > 150.0);
        QVERIFY(o["robots"].toArray()[0].toObject()["error_m"].toDouble() < 0.03);
    }

    void throughTheCamerasAndVision()
    {
        const Run r = run({"--source", "sim-frames", "--goto", "blue0:0.5,-1,45", "--duration", "3", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["source"].toString(), QStringLiteral("sim-frames"));
        const QJsonObject robot = o["robots"].toArray()[0].toObject();
        QVERIFY(robot["error_m"].toDouble() < 0.02);
        QVERIFY(robot["heading_error_deg"].toDouble() < 2.0);
        // Two cameras at 60 Hz for 3 s, both seeing robots.
        QVERIFY(o["frames"].toObject()["used"].toDouble() > 300);
    }

    void badInputIsRefusedClearly()
    {
        Run r = run({"--goto", "blue0:1"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--goto"));
        r = run({"--goto", "blue7:1,1"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("no blue robot 7"));
        r = run({"--duration", "-1"});
        QCOMPARE(r.code, 2);
        r = run({"--source", "camera:0"});
        QCOMPARE(r.code, 2);
        r = run({"--scenario", "/nonexistent/file.json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("/nonexistent/file.json"));
    }
};

QTEST_GUILESS_MAIN(TestRunCommand)
#include "tst_runcommand.moc"
