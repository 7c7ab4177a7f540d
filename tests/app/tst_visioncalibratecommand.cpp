// `ssl-station vision-calibrate` (issue 17): usage errors, the synthetic
// camera (one thresholds file per camera, the report, vision measured with
// the new thresholds on other frames), an image folder with a calibration
// file (the path a real camera's recording takes) and a folder with no
// robots (no file, a reason).
#include "CliRun.h"

#include "../common/HardThesisCamera.h"

#include "vision/CalibrationFile.h"
#include "vision/ThresholdsFile.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;

namespace {
CliRun run(const QStringList &args) { return runCommand(QStringLiteral("vision-calibrate"), args); }
} // namespace

class TestVisionCalibrateCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void usageErrors()
    {
        QCOMPARE(run({"--output", "x.json"}).code, 2);
        QCOMPARE(run({"--source", "sim"}).code, 2);
        const CliRun p = run({"--source", "sim", "--output", "x.json", "--pattern", "dots"});
        QCOMPARE(p.code, 2);
        QVERIFY(p.err.contains("--pattern"));
        const CliRun c = run({"--source", "/nonexistent", "--output", "x.json"});
        QCOMPARE(c.code, 2);
        QVERIFY(c.err.contains("--calib"));
        QCOMPARE(run({"--source", "sim", "--output", "x.json", "--carpet", "9"}).code, 2);
        QCOMPARE(run({"--source", "sim", "--output", "x.json", "--calib", "c.json"}).code, 2);
        QCOMPARE(run({"--source", "0", "--output", "x.json", "--calib", "c.json", "--seed", "3"}).code, 2);
    }

    void simWritesOneFilePerCameraAndMeasures()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("auto.json");
        const CliRun r = run({"--source", "sim", "--output", out, "--frames", "20", "--evaluate", "40", "--seed", "606",
                              "--carpet", "3", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject root = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray cams = root["cameras"].toArray();
        QCOMPARE(cams.size(), 2);
        for (int i = 0; i < 2; ++i) {
            const QJsonObject c = cams[i].toObject();
            QCOMPARE(c["camera"].toInt(), i);
            const QString file = dir.filePath(QStringLiteral("auto.cam%1.json").arg(i));
            QCOMPARE(c["output"].toString(), file);
            const vision::ThresholdsLoad load = vision::ThresholdsFile::load(file);
            QVERIFY2(load.thresholds, qPrintable(load.error));
            for (const QString &name : {QStringLiteral("orange"), QStringLiteral("blue"), QStringLiteral("yellow"),
                                        QStringLiteral("pink"), QStringLiteral("green")})
                QVERIFY2(load.thresholds->find(name), qPrintable(name));
            const QJsonArray classes = c["classes"].toArray();
            QCOMPARE(classes.size(), 5);
            for (const auto &v : classes) {
                const QJsonObject k = v.toObject();
                for (const char *key : {"pixels", "spread_ycrcb", "carpet_separation", "nearest_class",
                                        "nearest_separation", "region_pixels", "box"})
                    QVERIFY2(k.contains(QLatin1String(key)), key);
            }
        }
        const QJsonObject e = root["evaluation"].toObject();
        // The command's plumbing: a working calibration, measured and reported (the
        // issue's accuracy targets are checked in tests/engine/vision/tst_autocolorcalibrator;
        // on this setting 20 frames gave 95 % ids).
        QVERIFY(e["robot_frames"].toInt() > 200);
        QVERIFY(e["id_accuracy"].toDouble() > 0.9);
        QVERIFY(e["position_err_mm_median"].toDouble() <= 1.0);
        // The text form says what it wrote.
        const CliRun t = run({"--source", "sim", "--output", out, "--frames", "10", "--evaluate", "0", "--seed", "607"});
        QCOMPARE(t.code, 0);
        QVERIFY(t.out.contains("wrote"));
    }

    void imageFolderWithCalibration()
    {
        QTemporaryDir dir;
        testing::HardThesisCamera hard(608, 4, 609, 1);
        QVERIFY(QDir(dir.path()).mkdir("frames") && QDir(dir.path()).mkdir("empty"));
        for (int f = 0; f < 12; ++f) {
            const std::string name = dir.filePath(QStringLiteral("frames/f%1.png").arg(f, 3, 10, QLatin1Char('0'))).toStdString();
            QVERIFY(cv::imwrite(name, hard.next(std::uint64_t(f)).image));
            if (f < 3)
                QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("empty/f%1.png").arg(f)).toStdString(),
                                    hard.empty(std::uint64_t(f)).image));
        }
        const QString calib = dir.filePath("cam1.json");
        QVERIFY(vision::CalibrationFile::save(hard.calibration(), calib).isEmpty());
        const QString out = dir.filePath("t.json");
        const CliRun r = run({"--source", dir.filePath("frames"), "--calib", calib, "--output", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("wrote " + out));
        QVERIFY(vision::ThresholdsFile::load(out).thresholds);

        const QString none = dir.filePath("none.json");
        const CliRun e = run({"--source", dir.filePath("empty"), "--calib", calib, "--output", none});
        QCOMPARE(e.code, 1);
        QVERIFY(e.err.contains("pattern"));
        QVERIFY(!QFile::exists(none));
    }

    void seedClicks()
    {
        // Frames in which a robot dribbles the ball (never taken as the ball by
        // the automatic pass): --seed-ball at the ball's pixel in the first frame.
        QTemporaryDir dir;
        testing::HardThesisCamera hard(41, 2, 42, 1);
        QVERIFY(QDir(dir.path()).mkdir("frames"));
        Eigen::Vector2d ball(-1, -1);
        for (int f = 0; f < 12; ++f) {
            const sim::CameraFrame frame = hard.nextDribbling(std::uint64_t(f));
            if (f == 0)
                for (const sim::ObjectTruth &t : frame.truth)
                    if (t.kind == sim::ObjectTruth::Kind::Ball && !t.occluded)
                        ball = t.pixel;
            const std::string name = dir.filePath(QStringLiteral("frames/f%1.png").arg(f, 3, 10, QLatin1Char('0'))).toStdString();
            QVERIFY(cv::imwrite(name, frame.image));
        }
        QVERIFY(ball.x() >= 0.0);
        const QString calib = dir.filePath("cam1.json");
        QVERIFY(vision::CalibrationFile::save(hard.calibration(), calib).isEmpty());
        const QString out = dir.filePath("t.json"), frames = dir.filePath("frames");
        const QString at = QStringLiteral("%1,%2").arg(ball.x(), 0, 'f', 0).arg(ball.y(), 0, 'f', 0);
        const CliRun r = run({"--source", frames, "--calib", calib, "--output", out, "--seed-ball", at, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject cam = QJsonDocument::fromJson(r.out.toUtf8()).object()["cameras"].toArray()[0].toObject();
        QCOMPARE(cam["seeds"].toInt(), 1);
        const vision::ThresholdsLoad load = vision::ThresholdsFile::load(out);
        QVERIFY(load.thresholds && load.thresholds->find(QStringLiteral("orange")));
        // Bad input: clear messages, no file.
        const QString none = dir.filePath("none.json");
        for (const QString &bad : {QStringLiteral("12"), QStringLiteral("a,b"), QStringLiteral("-3,4")}) {
            const CliRun e = run({"--source", frames, "--calib", calib, "--output", none, "--seed-ball", bad});
            QCOMPARE(e.code, 2);
            QVERIFY2(e.err.contains("--seed-ball") && e.err.contains("X,Y"), qPrintable(e.err));
        }
        const CliRun o = run({"--source", frames, "--calib", calib, "--output", none, "--seed-robot", "900,20"});
        QCOMPARE(o.code, 2);
        QVERIFY2(o.err.contains("outside the 780x580"), qPrintable(o.err));
        QCOMPARE(run({"--source", "sim", "--output", none, "--seed-ball", "10,10"}).code, 2);
        QVERIFY(!QFile::exists(none));
    }
};

QTEST_MAIN(TestVisionCalibrateCommand)
#include "tst_visioncalibratecommand.moc"
