#include "CliRun.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using ssl::app::CommandLine;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("sim"), args);
}
} // namespace

class TestSimCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void drivesAndReports()
    {
        const Run r = run({"--drive", "blue0:1,0,0", "--duration", "1.5", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["scenario"].toString(), QString("thesis-testbed"));
        QVERIFY(std::abs(o["sim_time_s"].toDouble() - 1.5) < 1e-9);
        QCOMPARE(o["detection_frames"].toInt(), 90); // 60 Hz
        QVERIFY(o["telemetry_reports"].toInt() > 100);
        const QJsonArray robots = o["robots"].toArray();
        QCOMPARE(robots.size(), 2);
        // Blue 0 starts at x = −1 m; at 1 m/s, after the ~0.11 s traction-limited start,
        // it covers 1.5 − ~0.06 m.
        const double x = robots[0].toObject()["x_m"].toDouble();
        QVERIFY2(x > -1.0 + 1.35 && x < -1.0 + 1.5, qPrintable(QString::number(x)));
        QVERIFY(std::abs(robots[1].toObject()["x_m"].toDouble() + 1.0) < 1e-9); // not driven
        QVERIFY(run({"--duration", "0.2"}).out.contains("detection frames"));
    }

    void writesCameraFrames()
    {
        QTemporaryDir dir;
        const Run r = run({"--output", "camera", "--duration", "0.05", "--frames", dir.path(), "--format", "yuyv", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["camera_frames"].toInt(), 6); // two cameras × frames at 0, 1/60, 2/60 s
        const QStringList files = QDir(dir.path()).entryList({"*.png"});
        QCOMPARE(files.size(), 6);
        const cv::Mat image = cv::imread(QDir(dir.path()).filePath(files.first()).toStdString());
        QCOMPARE(image.cols, 780);
        QCOMPARE(image.rows, 580);
    }

    void badInput()
    {
        Run r = run({"--drive", "red0:1,0,0"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--drive"));
        r = run({"--drive", "blue7:1,0,0"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("no blue robot 7"));
        r = run({"--scenario", "/nonexistent/s.json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("cannot open"));
        r = run({"--scenario", "no-such-scenario"});
        QCOMPARE(r.code, 1);
        r = run({"--frames", "/tmp/x"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--output camera"));
        r = run({"--duration", "-1"});
        QCOMPARE(r.code, 2);
        r = run({"--resolution", "big"});
        QCOMPARE(r.code, 2);
        r = run({"--output", "radar"});
        QCOMPARE(r.code, 2);
    }
};

QTEST_GUILESS_MAIN(TestSimCommand)
#include "tst_simcommand.moc"
