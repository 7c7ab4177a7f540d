#include "CliRun.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QFile>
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
    return runCommand(QStringLiteral("vision"), args);
}

std::vector<QJsonObject> lines(const QString &text)
{
    std::vector<QJsonObject> out;
    for (const QString &l : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        out.push_back(QJsonDocument::fromJson(l.toUtf8()).object());
    return out;
}
} // namespace

class TestVisionCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void simFramesAndAccuracy()
    {
        const Run r = run({"--source", "sim", "--frames", "20", "--seed", "3", "--json"});
        QCOMPARE(r.code, 0);
        const auto objects = lines(r.out);
        QCOMPARE(int(objects.size()), 2 * 20 + 1); // two cameras per frame, then the summary
        const QJsonObject first = objects.front();
        QCOMPARE(first["frame"].toInt(), 0);
        QVERIFY(first["timings_ms"].toObject().contains("segment"));
        QVERIFY(first["timings_ms"].toObject()["total"].toDouble() > 0.0);
        QVERIFY(first.contains("robots") && first.contains("balls") && first["blobs"].toObject().contains("orange"));
        const QJsonObject summary = objects.back()["summary"].toObject();
        QCOMPARE(summary["frames"].toInt(), 20);
        QCOMPARE(summary["camera_frames"].toInt(), 40);
        const QJsonObject a = summary["accuracy"].toObject();
        for (const char *k : {"position_err_mm_median", "position_err_mm_p99", "orientation_err_deg_median",
                              "orientation_err_deg_p99", "id_accuracy", "phantoms"})
            QVERIFY2(a.contains(QLatin1String(k)), k);
        // 12 robots + ball; the issue's targets hold on these frames.
        QVERIFY(a["robot_frames"].toInt() > 150);
        QVERIFY(a["position_err_mm_median"].toDouble() <= 3.0);
        QVERIFY(a["id_accuracy"].toDouble() >= 0.99);
        QCOMPARE(a["phantoms"].toInt(), 0);
        // Robots of one frame carry team, id, pose and pixel.
        const QJsonObject robot = first["robots"].toArray().first().toObject();
        for (const char *k : {"team", "id", "x_m", "y_m", "orientation_deg", "confidence", "pixel"})
            QVERIFY2(robot.contains(QLatin1String(k)), k);
        const Run text = run({"--source", "sim", "--frames", "2"});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("position error median"));
    }

    void videoFileAndFolder()
    {
        QTemporaryDir dir;
        // A blue and an orange patch on a green carpet.
        cv::Mat img(120, 160, CV_8UC3, cv::Scalar(45, 115, 35));
        cv::circle(img, {40, 60}, 6, cv::Scalar(225, 110, 25), cv::FILLED);
        cv::circle(img, {110, 60}, 5, cv::Scalar(15, 110, 250), cv::FILLED);
        const QString video = dir.filePath("clip.avi");
        {
            cv::VideoWriter w(video.toStdString(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0,
                              img.size());
            QVERIFY(w.isOpened());
            for (int k = 0; k < 5; ++k)
                w.write(img);
        }
        Run r = run({"--source", video, "--json"});
        QCOMPARE(r.code, 0);
        auto objects = lines(r.out);
        QCOMPARE(int(objects.size()), 5 + 1);
        QCOMPARE(objects[0]["blobs"].toObject()["blue"].toInt(), 1);
        QCOMPARE(objects[0]["blobs"].toObject()["orange"].toInt(), 1);
        QVERIFY(r.err.contains("no --calib"));
        QCOMPARE(objects.back()["summary"].toObject()["camera_frames"].toInt(), 5);
        QVERIFY(!objects.back()["summary"].toObject().contains("accuracy"));

        QVERIFY(QDir(dir.path()).mkdir("frames"));
        for (int k = 0; k < 3; ++k)
            QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("frames/%1.png").arg(k)).toStdString(), img));
        r = run({"--source", dir.filePath("frames"), "--frames", "2", "--json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(int(lines(r.out).size()), 2 + 1);
    }

    void onlineUpdateInTheSummary()
    {
        // 20 frames per camera, an update every 5th: 4 updates per camera (by hand).
        const Run r = run({"--source", "sim", "--frames", "20", "--seed", "3", "--online-update", "5", "--json", "--quiet"});
        QCOMPARE(r.code, 0);
        const QJsonObject summary = lines(r.out).back()["summary"].toObject();
        const QJsonArray online = summary["online_update"].toArray();
        QCOMPARE(online.size(), 2);
        for (const QJsonValue &v : online) {
            const QJsonObject c = v.toObject();
            QCOMPARE(c["updates"].toInt(), 4);
            QVERIFY(c["gain"].toDouble() > 0.9 && c["gain"].toDouble() < 1.1); // no daylight: the light stays
            QVERIFY(c["classes"].toObject().contains("blue"));
        }
        QVERIFY(summary["accuracy"].toObject()["id_accuracy"].toDouble() >= 0.99);
        QVERIFY(!run({"--source", "sim", "--frames", "2", "--json", "--quiet"}).out.contains("online_update"));
    }

    void autoExposureInTheSummary()
    {
        // 20 frames per camera measured every 5th (the online update's interval):
        // 4 measures, the first the reference; the sim's light does not change,
        // so the exposure stays at 1 (inside the dead band).
        const Run r = run({"--source", "sim", "--frames", "20", "--seed", "3", "--online-update", "5", "--auto-exposure",
                           "--json", "--quiet"});
        QCOMPARE(r.code, 0);
        const QJsonObject summary = lines(r.out).back()["summary"].toObject();
        const QJsonArray exposure = summary["auto_exposure"].toArray();
        QCOMPARE(exposure.size(), 2);
        for (const QJsonValue &v : exposure) {
            const QJsonObject c = v.toObject();
            QCOMPARE(c["updates"].toInt(), 4);
            QCOMPARE(c["moves"].toInt(), 0);
            QCOMPARE(c["exposure"].toDouble(), 1.0);
            QVERIFY(c["supported"].toBool());
            QVERIFY(c["reference_carpet_luma"].toDouble() > 0.0);
        }
        QVERIFY(!run({"--source", "sim", "--frames", "2", "--json", "--quiet"}).out.contains("auto_exposure"));
    }

    void errors()
    {
        QTemporaryDir dir;
        Run r = run({});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--source is required"));
        QCOMPARE(run({"--source", "sim", "--frames", "0"}).code, 2);
        QCOMPARE(run({"--source", "sim", "--format", "rgb"}).code, 2);
        QCOMPARE(run({"--source", "sim", "--blue-pattern", "x"}).code, 2);
        QCOMPARE(run({"--bogus"}).code, 2);
        r = run({"--source", "sim", "--online-update", "0"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--online-update must be a number of frames 1-100000, not \"0\""), qPrintable(r.err));
        QCOMPARE(run({"--source", "sim", "--online-update", "often"}).code, 2);
        r = run({"--source", dir.filePath("missing.avi")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("missing.avi: no such file"));
        QFile bad(dir.filePath("t.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "ssl-station colour thresholds", "version": 1, "classes": [{"name": "x"}]})");
        bad.close();
        r = run({"--source", "sim", "--thresholds", bad.fileName()});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("t.json: classes[0] (x)"), qPrintable(r.err));
        r = run({"--source", "sim", "--calib", dir.filePath("nocalib.json")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("nocalib.json: cannot open"));
        r = run({"--source", "sim", "--config", dir.filePath("nocfg.json")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("nocfg.json: cannot open"));
        r = run({"--source", "sim", "--scenario", "no-such-scenario"});
        QCOMPARE(r.code, 1);
        QVERIFY(run({"--help"}).out.contains("--thresholds"));
    }
};

QTEST_MAIN(TestVisionCommand)
#include "tst_visioncommand.moc"
