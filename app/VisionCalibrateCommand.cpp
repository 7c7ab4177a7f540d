#include "VisionCalibrateCommand.h"

#include "sim/camera/AutoCalibrationTrial.h"
#include "vision/AutoColorCalibrator.h"
#include "vision/CalibrationFile.h"
#include "vision/FrameSourceFactory.h"
#include "vision/ThresholdsFile.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <utility>

namespace ssl::app {

using namespace ssl::vision;

namespace {

constexpr int kDefaultFrames = 30;
constexpr int kDefaultEvaluationFrames = 100;
constexpr int kMaxFrames = 100000;
constexpr int kMaxGrabFailures = 50; // a source that keeps failing is given up

// thresholds.json → thresholds.cam1.json (one file per camera of the sim rig).
QString perCamera(const QString &path, int cameraId)
{
    const QFileInfo fi(path);
    const QString suffix = fi.suffix().isEmpty() ? QStringLiteral("json") : fi.suffix();
    const QString base = fi.suffix().isEmpty() ? path : path.left(path.size() - suffix.size() - 1);
    return QStringLiteral("%1.cam%2.%3").arg(base).arg(cameraId).arg(suffix);
}

bool toBgr(const Frame &f, cv::Mat &bgr)
{
    switch (f.format) {
    case ImageFormat::Bgr: bgr = f.image; return f.image.type() == CV_8UC3;
    case ImageFormat::Yuyv: cv::cvtColor(f.image, bgr, cv::COLOR_YUV2BGR_YUYV); return true;
    case ImageFormat::BayerBg: cv::cvtColor(f.image, bgr, cv::COLOR_BayerBG2BGR); return true;
    }
    return false;
}

} // namespace

int VisionCalibrateCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Automatic colour calibration: from a few frames of a running camera, with no clicks, find the carpet\n"
        "and the marker colours (robot patterns confirmed by their geometry), and write a colour thresholds\n"
        "file (the format of resources/vision/thresholds.json; use it with `vision --thresholds` or the camera\n"
        "panel). SRC is a camera index, a device, a video file, an image folder or pattern (then --calib is\n"
        "required: blob sizes and pattern distances come from it), or \"sim\": the synthetic camera's two\n"
        "cameras (exact calibration; one file per camera, NAME.camN.json), after which vision runs with the\n"
        "new thresholds on --evaluate other frames and its accuracy against the ground truth is printed."));
    p.addHelpOption();
    p.addOptions({
        {"source", "Frame source (see above).", "SRC"},
        {"calib", "Camera calibration file (required unless --source sim).", "FILE"},
        {"pattern", "Robot pattern on the tops: ssl (default; 4 dots) or thesis (centre + front patch).", "P", "ssl"},
        {"output", "Thresholds file to write.", "FILE"},
        {"frames", "Frames to calibrate from (default 30).", "N"},
        {"every", "Use every Nth frame of the source (default 1; a video: spread the frames out).", "N"},
        {"json", "Print the report as JSON."},
        {"seed", "sim: camera seed (white balance, colour cast, carpet texture, paint; default 1).", "N"},
        {"carpet", "sim: carpet variant 0-4 (default 1).", "N"},
        {"realism", "sim: hard (default), typical, accuracy or none.", "KIND", "hard"},
        {"evaluate", "sim: frames to measure vision on afterwards (default 100; 0: none).", "N"},
        {"seed-ball", "When the automatic pass is unsure: the ball is at pixel X,Y of the first frame used (repeatable).",
         "X,Y"},
        {"seed-robot", "Likewise a robot (its centre dot) at pixel X,Y of the first frame used (repeatable).", "X,Y"},
    });
    const QString me = QStringLiteral("ssl-station vision-calibrate: ");
    if (!p.parse(args)) {
        err << me << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &m) {
        err << me << m << "\n";
        return 2;
    };
    auto failure = [&](const QString &m) {
        err << me << m << "\n";
        return 1;
    };
    if (!p.isSet("source"))
        return usage(QStringLiteral("--source is required (sim, a camera index, a device, a video file or an image folder)"));
    if (!p.isSet("output"))
        return usage(QStringLiteral("--output FILE is required (where the thresholds go)"));
    const QString source = p.value("source"), output = p.value("output");
    const bool sim = source == QLatin1String("sim");
    PatternScheme scheme = PatternScheme::SslStandard;
    if (p.value("pattern") == QLatin1String("thesis"))
        scheme = PatternScheme::Thesis;
    else if (p.value("pattern") != QLatin1String("ssl"))
        return usage(QStringLiteral("--pattern must be ssl or thesis, not \"%1\"").arg(p.value("pattern")));
    bool ok = true;
    auto intOption = [&](const char *name, int def, int lo, int hi, int &v) {
        v = def;
        if (!p.isSet(QLatin1String(name)))
            return true;
        v = p.value(QLatin1String(name)).toInt(&ok);
        return ok && v >= lo && v <= hi;
    };
    int frames = 0, every = 0, seed = 0, carpet = 0, evaluate = 0;
    if (!intOption("frames", kDefaultFrames, 1, kMaxFrames, frames))
        return usage(QStringLiteral("--frames must be an integer 1-%1").arg(kMaxFrames));
    if (!intOption("every", 1, 1, kMaxFrames, every))
        return usage(QStringLiteral("--every must be a positive integer"));
    if (!intOption("seed", 1, 0, 1 << 30, seed))
        return usage(QStringLiteral("--seed must be a non-negative integer"));
    if (!intOption("carpet", 1, 0, sim::CameraRealism::kCarpetVariants - 1, carpet))
        return usage(QStringLiteral("--carpet must be 0-%1").arg(sim::CameraRealism::kCarpetVariants - 1));
    if (!intOption("evaluate", kDefaultEvaluationFrames, 0, kMaxFrames, evaluate))
        return usage(QStringLiteral("--evaluate must be an integer 0-%1").arg(kMaxFrames));
    const QString realism = p.value("realism");
    if (realism != QLatin1String("hard") && realism != QLatin1String("typical") && realism != QLatin1String("accuracy")
        && realism != QLatin1String("none"))
        return usage(QStringLiteral("--realism must be hard, typical, accuracy or none"));
    if (!sim) {
        for (const char *o : {"seed", "carpet", "realism", "evaluate"})
            if (p.isSet(QLatin1String(o)))
                return usage(QStringLiteral("--%1 only applies to --source sim").arg(QLatin1String(o)));
        if (!p.isSet("calib"))
            return usage(QStringLiteral("--calib FILE is required for a real source (blob sizes and pattern distances need it)"));
    } else if (p.isSet("calib")) {
        return usage(QStringLiteral("--calib does not apply to --source sim (its exact camera model is used)"));
    }
    const bool json = p.isSet("json");
    // One-click seeds (AutoColorCalibrator::addSeed), in image pixels of the first frame used.
    struct SeedClick
    {
        AutoColorCalibrator::SeedRole role;
        Eigen::Vector2d pixel;
        QString text;
    };
    std::vector<SeedClick> seeds;
    for (const auto &[option, role] : {std::make_pair("seed-ball", AutoColorCalibrator::SeedRole::Ball),
                                       std::make_pair("seed-robot", AutoColorCalibrator::SeedRole::Robot)}) {
        for (const QString &v : p.values(QLatin1String(option))) {
            const QStringList xy = v.split(QLatin1Char(','));
            bool okX = false, okY = false;
            const double x = xy.size() == 2 ? xy[0].trimmed().toDouble(&okX) : 0.0;
            const double y = xy.size() == 2 ? xy[1].trimmed().toDouble(&okY) : 0.0;
            if (!okX || !okY || !std::isfinite(x) || !std::isfinite(y) || x < 0.0 || y < 0.0)
                return usage(QStringLiteral("--%1 must be X,Y in image pixels (e.g. 412,230), not \"%2\"")
                                 .arg(QLatin1String(option), v));
            seeds.push_back({role, Eigen::Vector2d(x, y), QStringLiteral("--%1 %2").arg(QLatin1String(option), v)});
        }
    }
    if (sim && !seeds.empty())
        return usage(QStringLiteral("--seed-ball/--seed-robot apply to a camera or recording (pixels of its first frame), "
                                    "not to --source sim"));

    struct Result
    {
        int camera = 0;
        QString path;
        AutoCalibrationReport report;
    };
    std::vector<Result> results;
    QJsonObject evaluation;
    if (sim) {
        sim::AutoCalibrationTrial::Options o;
        o.scheme = scheme;
        if (realism == QLatin1String("hard")) {
            o.realism = sim::CameraRealism::hard(std::uint64_t(seed), carpet);
        } else if (realism == QLatin1String("typical")) {
            o.realism = sim::CameraRealism::typical(std::uint64_t(seed));
        } else if (realism == QLatin1String("accuracy")) {
            o.realism.lightingGradient = o.realism.sensorNoise = sim::RealismKnob::on();
        }
        o.realism.seed = std::uint64_t(seed);
        o.realism.carpetVariant = carpet;
        o.calibrationFrames = frames;
        o.calibrationSceneSeed = std::uint64_t(seed) + 1;
        o.evaluationSceneSeed = std::uint64_t(seed) + 2;
        o.evaluationFrames = evaluate;
        const sim::AutoCalibrationTrial::Outcome r = sim::AutoCalibrationTrial::run(o);
        for (const auto &c : r.cameras)
            results.push_back({c.cameraId, perCamera(output, c.cameraId), c.report});
        if (r.calibrated && evaluate > 0) {
            const auto &a = r.accuracy;
            evaluation = QJsonObject{{"frames", evaluate},
                                     {"robot_frames", static_cast<qint64>(a.robotFrames)},
                                     {"id_accuracy", a.idAccuracy},
                                     {"position_err_mm_median", a.robotPositionMedian_mm},
                                     {"position_err_mm_p99", a.robotPositionP99_mm},
                                     {"orientation_err_deg_median", a.orientationMedian_deg},
                                     {"orientation_err_deg_p99", a.orientationP99_deg},
                                     {"ball_frames", static_cast<qint64>(a.ballFrames)},
                                     {"balls_found", static_cast<qint64>(a.ballsFound)},
                                     {"phantoms", static_cast<qint64>(a.phantoms)},
                                     {"total_ms_median", r.totalMedian_ms},
                                     {"blobs_per_frame", r.blobsPerFrame}};
        }
    } else {
        const CalibrationLoad c = CalibrationFile::load(p.value("calib"));
        if (!c.calibration)
            return failure(c.error);
        AutoColorCalibrator::Options co;
        co.scheme = scheme;
        co.config.blueScheme = co.config.yellowScheme = scheme;
        const auto &intr = c.calibration->intrinsics();
        for (const SeedClick &sc : seeds)
            if (sc.pixel.x() >= intr.width_px || sc.pixel.y() >= intr.height_px)
                return usage(QStringLiteral("%1 is outside the %2x%3 image of %4")
                                 .arg(sc.text)
                                 .arg(intr.width_px)
                                 .arg(intr.height_px)
                                 .arg(p.value("calib")));
        AutoColorCalibrator cal(*c.calibration, co);
        std::unique_ptr<FrameSource> src = FrameSourceFactory::create(source, c.calibration->cameraId());
        QString error;
        if (!src || !src->open(error))
            return failure(error.isEmpty() ? QStringLiteral("cannot open \"%1\"").arg(source) : error);
        int seen = 0, failures = 0;
        while (cal.frames() < frames) {
            Frame f;
            const FrameSource::Grab g = src->grab(f, error);
            if (g == FrameSource::Grab::End)
                break;
            if (g != FrameSource::Grab::Frame) {
                if (++failures > kMaxGrabFailures)
                    return failure(error.isEmpty() ? QStringLiteral("%1 gives no frames").arg(source) : error);
                continue;
            }
            if (seen++ % every)
                continue;
            cv::Mat bgr;
            if (!toBgr(f, bgr) || !cal.addFrame(bgr, &error))
                return failure(QStringLiteral("%1, frame %2: %3").arg(source).arg(seen).arg(error));
            if (cal.frames() == 1)
                for (const SeedClick &sc : seeds)
                    if (!cal.addSeed(sc.role, sc.pixel, &error))
                        return failure(QStringLiteral("%1: %2 (first frame of %3)").arg(sc.text, error, source));
        }
        src->close();
        results.push_back({c.calibration->cameraId(), output, cal.calibrate()});
    }

    bool allOk = true;
    QJsonArray cams;
    for (Result &r : results) {
        QString written;
        if (r.report.thresholds) {
            const QString e = ThresholdsFile::save(*r.report.thresholds, r.path);
            if (!e.isEmpty()) {
                r.report.thresholds.reset();
                r.report.error = e;
            } else {
                written = r.path;
            }
        }
        allOk = allOk && !written.isEmpty();
        QJsonObject o = r.report.toJson();
        o.insert(QStringLiteral("camera"), r.camera);
        if (!written.isEmpty())
            o.insert(QStringLiteral("output"), written);
        cams.append(o);
        if (!json) {
            out << "camera " << r.camera << ": ";
            if (written.isEmpty())
                out << "no thresholds: " << r.report.error << "\n";
            else
                out << "wrote " << written << "\n" << r.report.summaryText();
        }
        if (written.isEmpty())
            err << me << "camera " << r.camera << ": " << r.report.error << "\n";
    }
    if (json) {
        QJsonObject root{{"source", source}, {"cameras", cams}};
        if (!evaluation.isEmpty())
            root.insert(QStringLiteral("evaluation"), evaluation);
        out << QJsonDocument(root).toJson(QJsonDocument::Compact) << "\n";
    } else if (!evaluation.isEmpty()) {
        out << QStringLiteral("vision with these thresholds on %1 other frames: id %2 % of %3 robot-frames, position "
                              "median %4 mm (p99 %5), orientation median %6° (p99 %7°), balls %8/%9, phantoms %10\n")
                   .arg(evaluate)
                   .arg(100.0 * evaluation["id_accuracy"].toDouble(), 0, 'f', 3)
                   .arg(evaluation["robot_frames"].toInt())
                   .arg(evaluation["position_err_mm_median"].toDouble(), 0, 'f', 2)
                   .arg(evaluation["position_err_mm_p99"].toDouble(), 0, 'f', 2)
                   .arg(evaluation["orientation_err_deg_median"].toDouble(), 0, 'f', 2)
                   .arg(evaluation["orientation_err_deg_p99"].toDouble(), 0, 'f', 2)
                   .arg(evaluation["balls_found"].toInt())
                   .arg(evaluation["ball_frames"].toInt())
                   .arg(evaluation["phantoms"].toInt());
    }
    return allOk ? 0 : 1;
}

} // namespace ssl::app
