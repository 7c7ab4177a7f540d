// `ssl-station calibrate` on chessboard photos rendered through a known
// camera (tests/common/SyntheticChessboard.h): the recovered focal lengths,
// principal point and k1 against the camera's, the calibration file it
// writes, and the command-line errors.
#include "CliRun.h"
#include "vision/CalibrationFile.h"

#include "../common/SyntheticChessboard.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using ssl::app::CommandLine;
using ssl::testing::SyntheticChessboard;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("calibrate"), args);
}

// The true camera: 640 × 480, square-ish pixels, principal point off centre,
// barrel distortion (k1 = -0.18, k2 = 0.03; k3 = 0 as the default fit assumes).
const cv::Size kImage(640, 480);
const cv::Matx33d kK(610.0, 0.0, 331.0, 0.0, 605.0, 236.0, 0.0, 0.0, 1.0);
const cv::Vec<double, 5> kD(-0.18, 0.03, 0.0, 0.0, 0.0);
const cv::Size kBoard(9, 6);
constexpr double kSquare_m = 0.03;

// 12 views: tilted ±25° both ways, shifted towards the image's corners
// (where the distortion is), 0.5–0.65 m away.
std::vector<std::pair<cv::Vec3d, cv::Vec3d>> poses()
{
    struct P
    {
        double ax, ay, az, x, y, z;
    };
    const P list[] = {
        {0, 0, 0, 0.0, 0.0, 0.55},        {25, 0, 5, 0.08, 0.05, 0.55},    {-25, 0, -5, -0.08, -0.05, 0.55},
        {0, 25, 10, -0.08, 0.05, 0.58},   {0, -25, -10, 0.08, -0.05, 0.58}, {20, 20, 0, 0.10, 0.07, 0.62},
        {-20, -20, 0, -0.10, -0.07, 0.62}, {20, -20, 15, -0.10, 0.07, 0.62}, {-20, 20, -15, 0.10, -0.07, 0.62},
        {10, -15, 30, 0.0, 0.08, 0.5},    {-15, 10, -20, 0.0, -0.05, 0.55},  {0, 30, 0, 0.0, 0.0, 0.65},
    };
    std::vector<std::pair<cv::Vec3d, cv::Vec3d>> out;
    for (const P &p : list) {
        cv::Vec3d r, t;
        SyntheticChessboard::pose(p.ax, p.ay, p.az, {p.x, p.y, p.z}, kBoard, kSquare_m, r, t);
        out.emplace_back(r, t);
    }
    return out;
}

void writeViews(const QString &dir, int count, unsigned seed = 1)
{
    const SyntheticChessboard camera(kImage, kK, kD, kBoard, kSquare_m);
    const auto views = poses();
    for (int i = 0; i < count; ++i) {
        const auto &[r, t] = views[std::size_t(i)];
        QVERIFY(cv::imwrite(QDir(dir).filePath(QStringLiteral("view_%1.png").arg(i)).toStdString(),
                            camera.render(r, t, seed + unsigned(i))));
    }
}
} // namespace

class TestCalibrateCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void recoversTheKnownCamera()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        writeViews(dir.path(), 12);
        // A blank image: the board is not in it, and it is reported.
        QVERIFY(cv::imwrite(QDir(dir.path()).filePath("zz_blank.png").toStdString(),
                            cv::Mat(kImage, CV_8U, cv::Scalar(128))));
        const QString file = QDir(dir.path()).filePath("cam3.json");
        const Run r = run({"--images", dir.path(), "--board", "9x6", "--square-mm", "30", "--camera-id", "3",
                           "--output", file, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["images_total"].toInt(), 13);
        QVERIFY2(o["views"].toInt() >= 11, qPrintable(r.out)); // every rendered view (12), give or take one
        QCOMPARE(o["not_found"].toArray().last().toString(), QDir(dir.path()).filePath("zz_blank.png"));
        const QJsonObject in = o["intrinsics"].toObject(), d = o["distortion"].toObject();
        const double fx = in["fx_px"].toDouble(), fy = in["fy_px"].toDouble(), cx = in["cx_px"].toDouble(),
                     cy = in["cy_px"].toDouble(), k1 = d["k1"].toDouble();
        qInfo("rms %.4f px; fx %+.3f fy %+.3f cx %+.3f cy %+.3f px; k1 %+.5f (errors against the true camera)",
              o["rms_px"].toDouble(), fx - kK(0, 0), fy - kK(1, 1), cx - kK(0, 2), cy - kK(1, 2), k1 - kD[0]);
        // Tolerances: cornerSubPix on these anti-aliased renders is good to
        // ~0.1 px (the RMS bound below checks it). A corner at normalised
        // radius r moves by r·Δf for a focal error Δf; with r ≈ 0.3 on
        // average over hundreds of corners, Δf = 3 px (0.5 %) would move
        // corners by ~1 px, ten times the corner noise — so 3 px is a loose
        // but meaningful bound. The principal point is the least determined
        // parameter (it trades against the board poses): 4 px. k1: a
        // 0.01 error moves a corner at the image corner (r ≈ 0.65) by
        // 0.01 · 0.65³ · 610 ≈ 1.7 px, again ≫ 0.1 px.
        QVERIFY(o["rms_px"].toDouble() < 0.15);
        QVERIFY(std::abs(fx - kK(0, 0)) < 3.0);
        QVERIFY(std::abs(fy - kK(1, 1)) < 3.0);
        QVERIFY(std::abs(cx - kK(0, 2)) < 4.0);
        QVERIFY(std::abs(cy - kK(1, 2)) < 4.0);
        QVERIFY(std::abs(k1 - kD[0]) < 0.01);
        QCOMPARE(d["k3"].toDouble(), 0.0); // fixed without --fit-k3
        // Per-image errors: one per view found, each of the order of the RMS.
        int withError = 0;
        for (const auto &v : o["images"].toArray()) {
            const QJsonObject i = v.toObject();
            if (i.contains("error_px")) {
                ++withError;
                QVERIFY(i["error_px"].toDouble() > 0.0 && i["error_px"].toDouble() < 0.3);
            }
        }
        QCOMPARE(withError, o["views"].toInt());

        // The file: these intrinsics, no extrinsics.
        const auto load = ssl::vision::CalibrationFile::load(file);
        QVERIFY2(load.calibration, qPrintable(load.error));
        QCOMPARE(load.calibration->cameraId(), 3);
        QVERIFY(load.calibration->hasIntrinsics());
        QVERIFY(!load.calibration->hasExtrinsics());
        QCOMPARE(load.calibration->intrinsics().width_px, 640);
        QCOMPARE(load.calibration->intrinsics().fx, fx);

        // Text output names what matters.
        const Run text = run({"--images", QDir(dir.path()).filePath("view_*.png"), "--board", "9x6", "--square-mm",
                              "30", "--output", QDir(dir.path()).filePath("text.json")});
        QVERIFY2(text.code == 0, qPrintable(text.err));
        QVERIFY(text.out.contains("RMS reprojection error"));
        QVERIFY(text.out.contains("view_11.png"));
        QVERIFY(text.out.contains("extrinsics unset"));
        QVERIFY(!text.out.contains("zz_blank")); // the pattern left it out
    }

    void errors()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString out = QDir(dir.path()).filePath("c.json");
        // No images in the folder.
        Run r = run({"--images", dir.path(), "--board", "9x6", "--square-mm", "30", "--output", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no images"), qPrintable(r.err));
        r = run({"--images", QDir(dir.path()).filePath("missing"), "--board", "9x6", "--square-mm", "30"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no such folder"), qPrintable(r.err));
        // Bad boards and squares.
        for (const char *b : {"9", "9x", "1x6", "9x6x2", "ax6", "0x0"}) {
            r = run({"--images", dir.path(), "--board", b, "--square-mm", "30"});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("--board"), qPrintable(r.err));
        }
        for (const char *s : {"0", "-5", "abc"}) {
            r = run({"--images", dir.path(), "--board", "9x6", QStringLiteral("--square-mm=%1").arg(QLatin1String(s))});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("--square-mm"), qPrintable(r.err));
        }
        r = run({"--board", "9x6", "--square-mm", "30"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--images is required"));
        // The board in only 2 of 3 images (and a file that is no image).
        writeViews(dir.path(), 2);
        QVERIFY(cv::imwrite(QDir(dir.path()).filePath("view_blank.png").toStdString(),
                            cv::Mat(kImage, CV_8U, cv::Scalar(200))));
        r = run({"--images", dir.path(), "--board", "9x6", "--square-mm", "30", "--output", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("found in 2 of 3 images") && r.err.contains("at least 3"), qPrintable(r.err));
        QVERIFY2(r.err.contains("view_blank.png"), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
        // A board bigger than the one in the photos: found nowhere.
        r = run({"--images", dir.path(), "--board", "12x9", "--square-mm", "30", "--output", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("found in 0 of 3"), qPrintable(r.err));
    }
};

QTEST_MAIN(TestCalibrateCommand)
#include "tst_calibratecommand.moc"
