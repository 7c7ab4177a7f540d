#include "sim/camera/AutoCalibrationTrial.h"

#include "sim/SyntheticScene.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/AutoColorCalibrator.h"
#include "vision/VisionPipeline.h"

#include <algorithm>
#include <cmath>

namespace ssl::sim {

namespace {
// Robots whose whole top (0.09 m) is in the image: 0.1 m of margin, in pixels at the image centre.
constexpr double kVisibleMargin_m = 0.1;
} // namespace

vision::VisionConfig AutoCalibrationTrial::visionConfig(PatternScheme scheme)
{
    vision::VisionConfig c;
    c.blueScheme = c.yellowScheme = scheme;
    return c;
}

AutoCalibrationTrial::Outcome AutoCalibrationTrial::run(const Options &o)
{
    Outcome out;
    CameraRig::Options ro;
    ro.width_px = o.width_px;
    ro.height_px = o.height_px;
    const CameraRig rig = CameraRig::thesisPair(o.field, ro);
    SyntheticCamera::Options so;
    so.field = o.field;
    so.blueScheme = so.yellowScheme = o.scheme;
    so.realism = o.realism;
    std::vector<SyntheticCamera> cams = SyntheticCamera::fromRig(rig, so);
    std::vector<RobotId> robots = o.robots;
    if (robots.empty())
        robots = o.scheme == PatternScheme::SslStandard ? SyntheticScene::twelveRobots()
                                                        : std::vector<RobotId>{{Team::Blue, 0}, {Team::Yellow, 0}};
    vision::VisionConfig config = visionConfig(o.scheme);
    config.refineThesisPatches = o.refineThesisPatches;
    vision::VisionConfig evalConfig = config;
    evalConfig.onlineColorUpdate = o.onlineColorUpdate;
    evalConfig.onlineUpdateEvery_frames = o.onlineUpdateEvery_frames;
    evalConfig.onlineUpdateBlocking = true;
    evalConfig.autoExposure = o.autoExposure;

    std::vector<vision::AutoColorCalibrator> calibrators;
    for (const SyntheticCamera &c : cams) {
        vision::AutoColorCalibrator::Options co;
        co.scheme = o.scheme;
        co.config = config;
        co.brightnessModel = o.brightnessModel;
        calibrators.emplace_back(SimCameraBridge::calibrationOf(c.cameraId(), c.model()), co);
    }
    SyntheticScene calibScene(o.field, robots, o.ball, o.calibrationSceneSeed);
    for (int f = 0; f < o.calibrationFrames; ++f) {
        const WorldTruth w = calibScene.next(f / CameraRig::kDefaultFrameRate_hz);
        for (std::size_t i = 0; i < cams.size(); ++i)
            calibrators[i].addFrame(cams[i].render(w, std::uint64_t(f)).image);
    }
    out.calibrated = true;
    std::vector<vision::VisionPipeline> pipelines;
    for (std::size_t i = 0; i < cams.size(); ++i) {
        CameraOutcome co;
        co.cameraId = cams[i].cameraId();
        co.report = calibrators[i].calibrate();
        if (co.report.thresholds)
            pipelines.emplace_back(co.cameraId, *co.report.thresholds,
                                   SimCameraBridge::calibrationOf(co.cameraId, cams[i].model()), evalConfig);
        else
            out.calibrated = false;
        out.cameras.push_back(std::move(co));
    }
    if (!out.calibrated)
        return out;

    AccuracyEvaluator::Options eo;
    eo.width_px = o.width_px;
    eo.height_px = o.height_px;
    const double foot = pipelines.front().calibration().pixelFootprint_m2({0.5 * o.width_px, 0.5 * o.height_px},
                                                                          config.robotHeight_m);
    eo.margin_px = foot > 0.0 ? kVisibleMargin_m / std::sqrt(foot) : 0.0;
    AccuracyEvaluator eval(eo);
    SyntheticScene evalScene(o.field, robots, o.ball, o.evaluationSceneSeed);
    std::vector<double> segment, total, online;
    const double interval = o.evaluationInterval_s > 0.0 ? o.evaluationInterval_s : 1.0 / CameraRig::kDefaultFrameRate_hz;
    double blobs = 0, dropped = 0;
    // Frame numbers continue after the calibration's: other sensor noise too.
    const auto first = std::uint64_t(o.calibrationFrames) + 1000;
    for (int f = 0; f < o.evaluationFrames; ++f) {
        const WorldTruth w = evalScene.next(o.evaluationStart_s + f * interval);
        for (std::size_t i = 0; i < cams.size(); ++i) {
            const CameraFrame frame = cams[i].render(w, first + std::uint64_t(f));
            const vision::VisionResult r = SimCameraBridge::process(pipelines[i], frame);
            eval.add(r.detections, frame.truth);
            if (o.onFrame)
                o.onFrame(frame, r, pipelines[i].thresholds());
            if (o.autoExposure) {
                cams[i].setExposure(r.exposure.exposure);
                cams[i].setWhiteBalance(r.exposure.balance[0], r.exposure.balance[1]);
                out.cameras[i].minExposure = std::min(out.cameras[i].minExposure, cams[i].exposure());
                out.cameras[i].maxExposure = std::max(out.cameras[i].maxExposure, cams[i].exposure());
            }
            if (o.onlineColorUpdate)
                online.push_back(r.online.frame_ms);
            segment.push_back(r.timings.segment_ms);
            total.push_back(r.timings.total_ms);
            blobs += r.work.blobs;
            dropped += r.work.droppedByCap;
        }
    }
    out.accuracy = eval.summary();
    for (std::size_t i = 0; i < cams.size(); ++i)
        out.cameras[i].online = pipelines[i].onlineStatus(), out.cameras[i].exposure = pipelines[i].exposureStatus();
    out.onlineMedian_ms = AccuracyEvaluator::quantile(online, 0.5);
    out.onlineMax_ms = online.empty() ? 0.0 : *std::max_element(online.begin(), online.end());
    out.segmentMedian_ms = AccuracyEvaluator::quantile(segment, 0.5);
    out.totalMedian_ms = AccuracyEvaluator::quantile(total, 0.5);
    const double n = std::max<double>(1.0, double(total.size()));
    out.blobsPerFrame = blobs / n;
    out.droppedPerFrame = dropped / n;
    return out;
}

} // namespace ssl::sim
