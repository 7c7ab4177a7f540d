#include "VisionCommand.h"

#include "net/SslVisionPublisher.h"
#include "net/UdpEndpoint.h"
#include "sim/ScenarioFile.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SyntheticCamera.h"
#include "sim/camera/AccuracyEvaluator.h"
#include "vision/CalibrationFile.h"
#include "vision/FrameSourceFactory.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticFrameSource.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionConfigFile.h"
#include "vision/VisionRunner.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QNetworkInterface>
#include <QRegularExpression>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <map>
#include <thread>

namespace ssl::app {

using namespace ssl::vision;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr int kDefaultSimFrames = 100;
constexpr int kDefaultGeometryEvery = 60; // frames: once a second at the cameras' 60 Hz
constexpr int kMaxCameraId = 15;          // what SslVisionReceiver accepts
constexpr int kMaxOnlineEvery_frames = 100000; // as the vision config file allows
constexpr std::int64_t kMaxStatsCameraFrames = 1'000'000; // ~2.3 h of two cameras at 60 Hz

// Unix time [s]: what SSL-Vision puts into t_capture / t_sent.
double unixNow_s()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

// Lock-free atomic: safe to set in a signal handler and to read from any thread.
std::atomic<bool> g_visionInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
// The first Ctrl-C asks the loop to stop after its frame; a second one (the
// loop is stuck in a camera grab that does not return) ends the process the
// default way.
extern "C" void onVisionInterrupt(int signal)
{
    if (g_visionInterrupted.exchange(true)) {
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

// Ctrl-C / SIGTERM end a publishing service cleanly (summary printed); the
// previous handlers come back on every way out of run().
class InterruptGuard
{
public:
    explicit InterruptGuard(bool install)
        : m_installed(install)
    {
        g_visionInterrupted = false;
        if (m_installed) {
            m_previousInt = std::signal(SIGINT, onVisionInterrupt);
            m_previousTerm = std::signal(SIGTERM, onVisionInterrupt);
        }
    }
    ~InterruptGuard()
    {
        if (m_installed) {
            std::signal(SIGINT, m_previousInt);
            std::signal(SIGTERM, m_previousTerm);
        }
    }
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

private:
    bool m_installed;
    void (*m_previousInt)(int) = nullptr;
    void (*m_previousTerm)(int) = nullptr;
};

QJsonObject frameJson(const VisionResult &r, const ColorThresholds &t)
{
    QJsonArray balls, robots;
    for (const BallDetection &b : r.detections.balls)
        balls.append(QJsonObject{{"x_m", b.position_m.x()},
                                 {"y_m", b.position_m.y()},
                                 {"confidence", b.confidence},
                                 {"area_px", b.area_px},
                                 {"pixel", QJsonArray{b.pixel.x(), b.pixel.y()}}});
    for (const RobotDetection &d : r.detections.robots)
        robots.append(QJsonObject{{"team", teamName(d.robot.team)},
                                  {"id", d.robot.id},
                                  {"x_m", d.position_m.x()},
                                  {"y_m", d.position_m.y()},
                                  {"orientation_deg", d.orientation_rad * kRadToDeg},
                                  {"confidence", d.confidence},
                                  {"pixel", QJsonArray{d.pixel.x(), d.pixel.y()}}});
    QJsonObject blobs;
    for (const ColorClass &c : t.classes)
        blobs.insert(c.name, 0);
    for (const Blob &b : r.blobs) {
        const QString &n = t.classes[std::size_t(b.classIndex)].name;
        blobs.insert(n, blobs.value(n).toInt() + 1);
    }
    const StageTimings &s = r.timings;
    return QJsonObject{{"frame", static_cast<qint64>(r.detections.frameNumber)},
                       {"camera", r.detections.cameraId},
                       {"capture_time_s", r.detections.captureTime_s},
                       {"timings_ms", QJsonObject{{"convert", s.convert_ms},
                                                  {"segment", s.segment_ms},
                                                  {"regions", s.regions_ms},
                                                  {"identify", s.identify_ms},
                                                  {"total", s.total_ms}}},
                       {"blobs", blobs},
                       {"balls", balls},
                       {"robots", robots}};
}

bool parseScheme(const QString &s, PatternScheme &out)
{
    if (s == QLatin1String("ssl"))
        out = PatternScheme::SslStandard;
    else if (s == QLatin1String("thesis"))
        out = PatternScheme::Thesis;
    else
        return false;
    return true;
}

} // namespace

int VisionCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Run the vision pipeline (thesis ch. 4) headless. SRC is \"sim\" (the synthetic camera: the thesis's\n"
        "two cameras over the field, noise + lighting gradient + lens distortion, ground truth), a camera\n"
        "index (0), a device path (/dev/video0), a video file, an image folder or an image pattern\n"
        "(img_%04d.png). Prints one JSON line per camera frame and a summary line (with --json).\n"
        "With --publish ADDR:PORT the detections go out as SSL-Vision (SSL_WrapperPacket datagrams, one per\n"
        "camera frame, geometry at start and every --geometry-every frames) to a unicast address or a\n"
        "multicast group (league: 224.5.23.2:10006); sim then runs in real time and until Ctrl-C unless\n"
        "--frames is given."));
    p.addHelpOption();
    p.addOptions({
        {"source", "Frame source (see above).", "SRC"},
        {"thresholds", "Colour thresholds file (default: the built-in resources/vision/thresholds.json).", "FILE"},
        {"calib", "Camera calibration file (required for field positions from a real source; with sim it\n"
                  "replaces the exact model of the camera with its camera_id).", "FILE"},
        {"frames", "Frames to process (sim: default 100; others: until the end).", "N"},
        {"scenario", "sim: scenario name or file; its robots and field are shown (first frame in its poses,\n"
                     "then placed at random). Default: 12 robots + ball on a Division B field.", "NAME|FILE"},
        {"seed", "sim: random seed of the placements and the camera noise (default 1).", "N"},
        {"resolution", "sim: camera resolution WxH (default 780x580).", "WxH", "780x580"},
        {"format", "sim: pixel format bgr, yuyv or bayer (default bgr).", "FMT", "bgr"},
        {"realism", "sim: accuracy (noise + lighting gradient; default), typical (every knob) or none.", "KIND", "accuracy"},
        {"config", "Vision config file: patterns per team, heights, limits (default: the built-in\n"
                   "resources/vision/vision.json).", "FILE"},
        {"blue-pattern", "Blue team's pattern: ssl or thesis (overrides the config).", "P"},
        {"yellow-pattern", "Yellow team's pattern: ssl or thesis (overrides the config).", "P"},
        {"json", "Print JSON (one object per frame, then the summary) instead of a text summary."},
        {"field", "Field sent as geometry with --publish: division-b (default), division-a or thesis\n"
                  "(sim: also the simulated field; a --scenario brings its own).", "NAME"},
        {"publish", "Send the detections as SSL-Vision to ADDR:PORT[@IFACE] (unicast or multicast).", "ADDR:PORT"},
        {"publish-ttl", "Multicast TTL of the published datagrams, 0-255 (default 1: the field's subnet).", "N"},
        {"publish-interface", "Network interface multicast is sent from (default: the system's).", "NAME"},
        {"camera-id", "SSL camera id in the published packets (default: the source's; sim's two cameras\n"
                      "get N and N+1).", "N"},
        {"geometry-every", "Send the geometry again every N frames (default 60, about once a second;\n"
                           "0: only at start).", "N"},
        {"rate", "Frames per second to pace the source at (default: sim with --publish 60, else as fast as\n"
                 "possible; 0: as fast as possible).", "HZ"},
        {"quiet", "No per-frame JSON lines (with --json only the summary): for running as a service."},
        {"online-update", "Slow online colour update every N frames (1-100000; overrides the config): the\n"
                          "classes and the overall brightness follow daylight, never onto the carpet.", "N"},
        {"auto-exposure", "Steer the camera's exposure so the carpet stays as bright as when the thresholds\n"
                          "were set and the markers below 255 (overrides the config; sim or a camera that\n"
                          "lets OpenCV set CAP_PROP_EXPOSURE or CAP_PROP_GAIN; measured every --online-update\n"
                          "N frames, default 30)."},
    });
    const QString me = QStringLiteral("ssl-station vision: ");
    if (!p.parse(args)) {
        err << me << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << me << message << "\n";
        return 2;
    };
    auto failure = [&](const QString &message) {
        err << me << message << "\n";
        return 1;
    };
    if (!p.isSet("source"))
        return usage(QStringLiteral("--source is required (sim, a camera index, a device, a video file or an image folder)"));
    const QString source = p.value("source");
    const bool sim = source == QLatin1String("sim");
    bool ok = true;
    long long frameLimit = sim ? kDefaultSimFrames : -1;
    if (p.isSet("frames")) {
        frameLimit = p.value("frames").toLongLong(&ok);
        if (!ok || frameLimit < 1 || frameLimit > 100'000'000)
            return usage(QStringLiteral("--frames must be a positive integer"));
    }
    std::uint64_t seed = 1;
    if (p.isSet("seed")) {
        const qlonglong s = p.value("seed").toLongLong(&ok);
        if (!ok || s < 0)
            return usage(QStringLiteral("--seed must be a non-negative integer"));
        seed = static_cast<std::uint64_t>(s);
    }
    const VisionConfigLoad cfg = VisionConfigFile::load(p.isSet("config") ? p.value("config") : VisionConfigFile::defaultPath());
    if (!cfg.config)
        return failure(cfg.error);
    VisionConfig config = *cfg.config;
    if ((p.isSet("blue-pattern") && !parseScheme(p.value("blue-pattern"), config.blueScheme)) ||
        (p.isSet("yellow-pattern") && !parseScheme(p.value("yellow-pattern"), config.yellowScheme)))
        return usage(QStringLiteral("--blue-pattern / --yellow-pattern must be ssl or thesis"));
    if (p.isSet("online-update")) {
        const int every = p.value("online-update").toInt(&ok);
        if (!ok || every < 1 || every > kMaxOnlineEvery_frames)
            return usage(QStringLiteral("--online-update must be a number of frames 1-%1, not \"%2\"")
                             .arg(kMaxOnlineEvery_frames)
                             .arg(p.value("online-update")));
        config.onlineColorUpdate = true;
        config.onlineUpdateEvery_frames = every;
        // Offline (not publishing): rebuild tables on this thread, so a run is repeatable.
        config.onlineUpdateBlocking = !p.isSet("publish");
    }
    if (p.isSet("auto-exposure"))
        config.autoExposure = true;
    const auto res = QRegularExpression(QStringLiteral(R"(^(\d{1,5})x(\d{1,5})$)")).match(p.value("resolution"));
    if (!res.hasMatch())
        return usage(QStringLiteral("--resolution must look like 780x580"));
    sim::PixelFormat format = sim::PixelFormat::Bgr;
    const QString fmt = p.value("format");
    if (fmt == QLatin1String("yuyv"))
        format = sim::PixelFormat::Yuyv;
    else if (fmt == QLatin1String("bayer"))
        format = sim::PixelFormat::BayerBg;
    else if (fmt != QLatin1String("bgr"))
        return usage(QStringLiteral("--format must be bgr, yuyv or bayer"));
    const QString realism = p.value("realism");
    if (realism != QLatin1String("accuracy") && realism != QLatin1String("typical") && realism != QLatin1String("none"))
        return usage(QStringLiteral("--realism must be accuracy, typical or none"));
    if (!sim) {
        for (const char *o : {"scenario", "seed"})
            if (p.isSet(QLatin1String(o)))
                return usage(QStringLiteral("--%1 only applies to --source sim").arg(QLatin1String(o)));
    }
    FieldGeometry field = FieldGeometry::divisionB();
    if (p.isSet("field")) {
        if (p.isSet("scenario"))
            return usage(QStringLiteral("--field and --scenario both set the field: give one"));
        field = FieldGeometry::byName(p.value("field"), &ok);
        if (!ok)
            return usage(QStringLiteral("--field must be division-b, division-a or thesis, not \"%1\"").arg(p.value("field")));
    }

    // Publishing as SSL-Vision.
    const bool publish = p.isSet("publish");
    for (const char *o : {"publish-ttl", "publish-interface", "camera-id", "geometry-every"})
        if (!publish && p.isSet(QLatin1String(o)))
            return usage(QStringLiteral("--%1 needs --publish").arg(QLatin1String(o)));
    net::SslVisionPublisher::Options po;
    if (publish) {
        QString error;
        if (!net::UdpEndpoint::parse(p.value("publish"), po.target, &error))
            return usage(QStringLiteral("--publish %1").arg(error));
        if (po.target.address == QHostAddress(QHostAddress::AnyIPv4) || po.target.address == QHostAddress(QHostAddress::Any))
            return usage(QStringLiteral("--publish \"%1\": give the address to send to").arg(p.value("publish")));
        if (p.isSet("publish-interface")) {
            if (!po.target.interfaceName.isEmpty())
                return usage(QStringLiteral("--publish-interface and ADDR:PORT@IFACE both name the interface: give one"));
            po.target.interfaceName = p.value("publish-interface");
        }
        if (!po.target.interfaceName.isEmpty()) {
            if (!QNetworkInterface::interfaceFromName(po.target.interfaceName).isValid())
                return usage(QStringLiteral("--publish-interface: no network interface \"%1\"").arg(po.target.interfaceName));
            if (!po.target.isMulticast())
                err << me << "note: the interface applies to multicast only; " << po.target.address.toString()
                    << " is unicast (the routing table picks the interface)\n";
        }
        if (p.isSet("publish-ttl")) {
            const int ttl = p.value("publish-ttl").toInt(&ok);
            if (!ok || ttl < 0 || ttl > 255)
                return usage(QStringLiteral("--publish-ttl must be an integer 0-255, not \"%1\"").arg(p.value("publish-ttl")));
            po.multicastTtl = ttl;
        }
    }
    int cameraIdBase = -1; // -1: the source's ids
    if (p.isSet("camera-id")) {
        cameraIdBase = p.value("camera-id").toInt(&ok);
        if (!ok || cameraIdBase < 0 || cameraIdBase > kMaxCameraId)
            return usage(QStringLiteral("--camera-id must be an integer 0-%1, not \"%2\"").arg(kMaxCameraId).arg(p.value("camera-id")));
    }
    int geometryEvery = kDefaultGeometryEvery;
    if (p.isSet("geometry-every")) {
        geometryEvery = p.value("geometry-every").toInt(&ok);
        if (!ok || geometryEvery < 0)
            return usage(QStringLiteral("--geometry-every must be a non-negative integer"));
    }
    double rate_hz = sim && publish ? sim::CameraRig::kDefaultFrameRate_hz : 0.0;
    if (p.isSet("rate")) {
        rate_hz = p.value("rate").toDouble(&ok);
        if (!ok || !(rate_hz >= 0.0) || rate_hz > 10'000.0)
            return usage(QStringLiteral("--rate must be a number of frames per second, 0-10000"));
    }
    // Publishing sim without --frames: a service, until interrupted.
    if (sim && publish && !p.isSet("frames"))
        frameLimit = -1;
    const bool quiet = p.isSet("quiet");

    const ThresholdsLoad th = ThresholdsFile::load(p.isSet("thresholds") ? p.value("thresholds") : ThresholdsFile::defaultPath());
    if (!th.thresholds)
        return failure(th.error);
    std::optional<CameraCalibration> calibFile;
    if (p.isSet("calib")) {
        const CalibrationLoad c = CalibrationFile::load(p.value("calib"));
        if (!c.calibration)
            return failure(c.error);
        calibFile = c.calibration;
    }
    const bool json = p.isSet("json");

    // Per camera: a pipeline and where its frames come from, run by the one
    // vision path (VisionRunner), grabbing on this thread, one frame per camera and step.
    VisionRunner::Options runnerOptions;
    runnerOptions.maxFramesPerStep = 1;
    runnerOptions.parallel = false; // per-frame timings of one camera at a time
    VisionRunner runner(*th.thresholds, config, runnerOptions);
    std::vector<sim::SyntheticFrameSource *> synthetic; // sim: the cameras, for their ground truth
    std::optional<sim::SyntheticScene> scene;
    std::optional<sim::Scenario> scenario;
    // sim: the world of each frame (the first in the scenario's poses, then
    // placed at random), the same for every camera: made once per frame.
    std::optional<std::pair<std::uint64_t, sim::WorldTruth>> worldCache;
    const sim::SyntheticFrameSource::WorldProvider world = [&](std::uint64_t n) {
        if (!worldCache || worldCache->first != n) {
            sim::WorldTruth w;
            if (n == 0 && scenario) {
                w.time_s = 0.0;
                for (const auto &r : scenario->robots) {
                    sim::RobotTruth t;
                    t.robot = r.id;
                    t.position_m = r.position_m;
                    t.orientation_rad = r.orientation_rad;
                    w.robots.push_back(t);
                }
                if (scenario->ball) {
                    sim::BallTruth b;
                    b.position_m = {scenario->ball->x(), scenario->ball->y(), b.radius_m};
                    w.ball = b;
                }
            } else {
                w = scene->next(double(n) / sim::CameraRig::kDefaultFrameRate_hz);
            }
            worldCache.emplace(n, std::move(w));
        }
        return worldCache->second;
    };
    int width = 0, height = 0;
    if (sim) {
        std::vector<RobotId> ids = sim::SyntheticScene::twelveRobots();
        bool ball = true;
        if (p.isSet("scenario")) {
            QString path = p.value("scenario");
            if (!path.contains(QLatin1Char('/')) && !path.endsWith(QLatin1String(".json")))
                path = sim::ScenarioFile::builtInPath(path);
            const sim::ScenarioLoad load = sim::ScenarioFile::load(path);
            if (!load.scenario)
                return failure(load.error);
            scenario = load.scenario;
            field = scenario->field;
            ids.clear();
            for (const auto &r : scenario->robots)
                ids.push_back(r.id);
            ball = scenario->ball.has_value();
        }
        width = res.captured(1).toInt();
        height = res.captured(2).toInt();
        sim::CameraRig::Options ro;
        ro.width_px = width;
        ro.height_px = height;
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.format = format;
        so.blueScheme = config.blueScheme;
        so.yellowScheme = config.yellowScheme;
        if (realism == QLatin1String("typical"))
            so.realism = sim::CameraRealism::typical(seed);
        else if (realism == QLatin1String("accuracy")) {
            so.realism.lightingGradient = sim::RealismKnob::on();
            so.realism.sensorNoise = sim::RealismKnob::on();
        }
        so.realism.seed = seed;
        try {
            const sim::CameraRig rig = sim::CameraRig::thesisPair(field, ro);
            for (const auto &c : rig.cameras()) {
                CameraCalibration calib = sim::SimCameraBridge::calibrationOf(c.id, c.model);
                if (calibFile && calibFile->cameraId() == c.id)
                    calib = *calibFile;
                auto camera = std::make_unique<sim::SyntheticFrameSource>(sim::SyntheticCamera(c.id, c.model, so), world);
                synthetic.push_back(camera.get());
                runner.addCamera(c.id, std::move(camera), calib, VisionRunner::Capture::Inline);
            }
        } catch (const std::exception &e) {
            return usage(QString::fromUtf8(e.what()));
        }
        scene.emplace(field, ids, ball, seed);
    } else {
        const CameraCalibration calib = calibFile ? *calibFile : CameraCalibration{};
        QString error;
        if (!runner.addCamera(calib.cameraId(), FrameSourceFactory::create(source), calib, VisionRunner::Capture::Inline,
                              {}, &error))
            return failure(error);
        if (!calibFile)
            err << me << "no --calib: blobs are found but not mapped to the field (no detections)\n";
    }
    const std::vector<int> cameraIds = runner.cameraIds();

    // Every camera's published id must be a valid SSL id, not only the first.
    if (cameraIdBase >= 0 && cameraIdBase + runner.cameraCount() - 1 > kMaxCameraId)
        return usage(QStringLiteral("--camera-id %1: this source has %2 cameras, so ids %1-%3, above %4")
                         .arg(cameraIdBase)
                         .arg(runner.cameraCount())
                         .arg(cameraIdBase + runner.cameraCount() - 1)
                         .arg(kMaxCameraId));

    // Build the look-up tables now, not inside the first frame's timing.
    runner.warmUp(sim ? sim::SimCameraBridge::formatOf(format) : ImageFormat::Bgr);
    sim::AccuracyEvaluator::Options eo;
    if (sim) {
        eo.width_px = width;
        eo.height_px = height;
        // Robots whose whole top (0.09 m) is in the image: 0.1 m in pixels at the image centre.
        const double footprint =
            runner.pipeline(cameraIds.front())->calibration().pixelFootprint_m2({0.5 * width, 0.5 * height}, config.robotHeight_m);
        eo.margin_px = footprint > 0.0 ? 0.1 / std::sqrt(footprint) : 0.0;
    }
    sim::AccuracyEvaluator accuracy(eo);

    std::optional<net::SslVisionPublisher> publisher;
    std::uint64_t detectionPackets = 0, geometryPackets = 0;
    QString lastPublishError;
    auto sendGeometry = [&] {
        QString error;
        if (publisher->publishGeometry(field, &error)) {
            ++geometryPackets;
        } else {
            if (lastPublishError.isEmpty())
                err << me << error << "\n"; // the first failure; the rest are counted
            lastPublishError = error;
        }
    };
    if (publish) {
        publisher.emplace(po);
        sendGeometry();
    }
    const InterruptGuard interrupts(publish && frameLimit < 0);
    const auto paceStart = std::chrono::steady_clock::now();
    std::vector<double> total, segment, regions, identify;
    std::map<int, OnlineUpdateStatus> online; // per camera, the last frame's (--online-update)
    std::map<int, ExposureStatus> exposure;   // per camera, the last frame's (--auto-exposure)
    std::int64_t cameraFrames = 0, robots = 0, balls = 0, mergedRobots = 0, mergedBalls = 0, badFrames = 0;
    long long frame = 0;
    QString lastError;
    for (; (frameLimit < 0 || frame < frameLimit) && !g_visionInterrupted; ++frame) {
        if (rate_hz > 0.0)
            std::this_thread::sleep_until(paceStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(double(frame) / rate_hz)));
        if (publish && geometryEvery > 0 && frame > 0 && frame % geometryEvery == 0)
            sendGeometry();
        VisionRunner::Step step = runner.step();
        for (const VisionRunner::Event &e : step.events) {
            if (e.kind == VisionRunner::Event::Kind::ProcessError)
                return failure(QStringLiteral("%1: %2").arg(source, e.message));
            if (e.kind == VisionRunner::Event::Kind::ExposureRefused) {
                err << me << "auto exposure: " << e.message << "\n"; // it goes on with the exposure the camera has
                continue;
            }
            if (e.kind != VisionRunner::Event::Kind::GrabError)
                continue;
            err << me << e.message << "\n";
            lastError = e.message;
            ++badFrames;
            if (e.live)
                return failure(e.message);
        }
        for (VisionRunner::CameraResult &cr : step.cameras) {
            const std::size_t ci =
                std::size_t(std::find(cameraIds.begin(), cameraIds.end(), cr.cameraId) - cameraIds.begin());
            VisionResult &r = cr.result;
            ++cameraFrames;
            if (r.online.enabled)
                online[cr.cameraId] = r.online;
            if (r.exposure.enabled)
                exposure[cr.cameraId] = r.exposure;
            // A service runs for hours: timings and accuracy are kept for the
            // first kMaxStatsCameraFrames only, so memory stays bounded.
            if (cameraFrames <= kMaxStatsCameraFrames) {
                total.push_back(r.timings.total_ms);
                segment.push_back(r.timings.segment_ms);
                regions.push_back(r.timings.regions_ms);
                identify.push_back(r.timings.identify_ms);
                if (sim)
                    accuracy.add(r.detections, synthetic[ci]->lastTruth());
            }
            robots += std::int64_t(r.detections.robots.size());
            balls += std::int64_t(r.detections.balls.size());
            if (cameraIdBase >= 0)
                r.detections.cameraId = cameraIdBase + int(ci);
            if (json && !quiet)
                out << QJsonDocument(frameJson(r, *th.thresholds)).toJson(QJsonDocument::Compact) << "\n";
            if (publisher) {
                // SSL-Vision's timestamps are Unix seconds (t_capture: when the
                // image was in hand); ours (sim: virtual time) stay in the JSON.
                DetectionFrame wire = r.detections;
                wire.captureTime_s = cr.grabbedUnix_s;
                wire.sentTime_s = unixNow_s();
                QString error;
                if (publisher->publish(wire, &error)) {
                    ++detectionPackets;
                } else {
                    if (lastPublishError.isEmpty())
                        err << me << error << "\n";
                    lastPublishError = error;
                }
            }
        }
        const bool ended = step.ended;
        if (ended)
            break;
        const DetectionFrame &merged = step.merged;
        mergedRobots += std::int64_t(merged.robots.size());
        mergedBalls += std::int64_t(merged.balls.size());
    }
    auto q = [](const std::vector<double> &v, double quant) { return sim::AccuracyEvaluator::quantile(v, quant); };
    QJsonArray onlineJson;
    for (const auto &[id, st] : online) {
        QJsonObject classes;
        for (const auto &c : st.classes)
            classes.insert(c.name, QJsonObject{{"offset", QJsonArray{c.offset[0], c.offset[1], c.offset[2]}},
                                               {"samples", c.samples},
                                               {"carpet_share", c.carpetShare}});
        onlineJson.append(QJsonObject{{"camera", id},
                                      {"updates", st.updates},
                                      {"gain", st.gain},
                                      {"box_moves", st.boxMoves},
                                      {"refused", st.refused},
                                      {"shrunk", st.shrunk},
                                      {"max_offset", st.maxOffset()},
                                      {"mean_ms_per_frame", st.meanPerFrame_ms},
                                      {"rebuild_ms", st.rebuild_ms},
                                      {"classes", classes}});
    }
    const double n = cameraFrames ? double(cameraFrames) : 1.0;
    const double nf = frame ? double(frame) : 1.0;
    QJsonObject summary{{"source", source},
                        {"frames", frame},
                        {"camera_frames", static_cast<qint64>(cameraFrames)},
                        {"unreadable_frames", static_cast<qint64>(badFrames)},
                        {"timings_ms", QJsonObject{{"total_median", q(total, 0.5)},
                                                   {"total_p99", q(total, 0.99)},
                                                   {"segment_median", q(segment, 0.5)},
                                                   {"regions_median", q(regions, 0.5)},
                                                   {"identify_median", q(identify, 0.5)}}},
                        {"robots_per_camera_frame", double(robots) / n},
                        {"balls_per_camera_frame", double(balls) / n},
                        {"merged_robots_per_frame", double(mergedRobots) / nf},
                        {"merged_balls_per_frame", double(mergedBalls) / nf}};
    if (sim) {
        const sim::AccuracyEvaluator::Summary s = accuracy.summary();
        summary.insert(QStringLiteral("accuracy"),
                       QJsonObject{{"position_err_mm_median", s.positionMedian_mm},
                                   {"position_err_mm_p99", s.positionP99_mm},
                                   {"orientation_err_deg_median", s.orientationMedian_deg},
                                   {"orientation_err_deg_p99", s.orientationP99_deg},
                                   {"id_accuracy", s.idAccuracy},
                                   {"phantoms", static_cast<qint64>(s.phantoms)},
                                   {"robot_frames", static_cast<qint64>(s.robotFrames)},
                                   {"ball_frames", static_cast<qint64>(s.ballFrames)},
                                   {"balls_found", static_cast<qint64>(s.ballsFound)}});
    }
    if (config.onlineColorUpdate)
        summary.insert(QStringLiteral("online_update"), onlineJson);
    if (config.autoExposure) {
        QJsonArray exposureJson;
        for (const auto &[id, st] : exposure)
            exposureJson.append(QJsonObject{{"camera", id},
                                            {"exposure", st.exposure},
                                            {"updates", st.updates},
                                            {"moves", st.moves},
                                            {"headroom_moves", st.headroomMoves},
                                            {"at_limit", st.atLimit},
                                            {"carpet_luma", st.carpetY},
                                            {"reference_carpet_luma", st.referenceCarpetY},
                                            {"supported", st.supported},
                                            {"message", st.message}});
        summary.insert(QStringLiteral("auto_exposure"), exposureJson);
    }
    if (!lastError.isEmpty())
        summary.insert(QStringLiteral("last_error"), lastError);
    if (publisher) {
        QJsonObject pub{{"target", po.target.toString()},
                        {"packets_sent", static_cast<qint64>(publisher->sent())},
                        {"packets_failed", static_cast<qint64>(publisher->failed())},
                        {"detection_packets", static_cast<qint64>(detectionPackets)},
                        {"geometry_packets", static_cast<qint64>(geometryPackets)}};
        if (!lastPublishError.isEmpty())
            pub.insert(QStringLiteral("last_error"), lastPublishError);
        summary.insert(QStringLiteral("published"), pub);
    }
    if (json) {
        out << QJsonDocument(QJsonObject{{"summary", summary}}).toJson(QJsonDocument::Compact) << "\n";
    } else {
        out << "Vision on " << source << ": " << frame << " frames (" << cameraFrames << " camera frames), "
            << QString::number(q(total, 0.5), 'f', 3) << " ms median per camera frame (p99 "
            << QString::number(q(total, 0.99), 'f', 3) << " ms)\n";
        out << QStringLiteral("  %1 robots and %2 balls per camera frame\n")
                   .arg(double(robots) / n, 0, 'f', 2)
                   .arg(double(balls) / n, 0, 'f', 2);
        if (sim) {
            const QJsonObject a = summary.value(QStringLiteral("accuracy")).toObject();
            out << QStringLiteral("  position error median %1 mm, p99 %2 mm; orientation median %3°, p99 %4°; id %5 %; phantoms %6\n")
                       .arg(a["position_err_mm_median"].toDouble(), 0, 'f', 2)
                       .arg(a["position_err_mm_p99"].toDouble(), 0, 'f', 2)
                       .arg(a["orientation_err_deg_median"].toDouble(), 0, 'f', 2)
                       .arg(a["orientation_err_deg_p99"].toDouble(), 0, 'f', 2)
                       .arg(100.0 * a["id_accuracy"].toDouble(), 0, 'f', 3)
                       .arg(a["phantoms"].toInt());
        }
        for (const auto &[id, st] : exposure)
            out << QStringLiteral("  camera %1 auto exposure: %2 (%3 updates, %4 moves, carpet %5 for %6)%7\n")
                       .arg(id)
                       .arg(st.exposure, 0, 'f', 3)
                       .arg(st.updates)
                       .arg(st.moves)
                       .arg(st.carpetY, 0, 'f', 1)
                       .arg(st.referenceCarpetY, 0, 'f', 1)
                       .arg(st.supported ? QString() : QStringLiteral(": ") + st.message);
        for (const auto &[id, st] : online)
            out << QStringLiteral("  camera %1 online colour update: %2 updates, gain %3, classes moved up to %4 levels, "
                                  "%5 steps refused (carpet), %6 ms per frame\n")
                       .arg(id)
                       .arg(st.updates)
                       .arg(st.gain, 0, 'f', 3)
                       .arg(st.maxOffset())
                       .arg(st.refused)
                       .arg(st.meanPerFrame_ms, 0, 'f', 4);
        if (publisher)
            out << QStringLiteral("  published to %1: %2 packets sent (%3 detection, %4 geometry), %5 failed\n")
                       .arg(po.target.toString())
                       .arg(publisher->sent())
                       .arg(detectionPackets)
                       .arg(geometryPackets)
                       .arg(publisher->failed());
    }
    // Nothing got out at all: the service did not do its job.
    if (publisher && publisher->sent() == 0 && publisher->failed() > 0)
        return 1;
    return 0;
}

} // namespace ssl::app
