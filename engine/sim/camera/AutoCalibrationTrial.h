#pragma once

#include "core/FieldGeometry.h"
#include "core/RobotPattern.h"
#include "core/Team.h"
#include "sim/camera/AccuracyEvaluator.h"
#include "sim/camera/CameraFrame.h"
#include "sim/camera/CameraRealism.h"
#include "vision/AutoCalibrationReport.h"
#include "vision/VisionResult.h"
#include "vision/VisionConfig.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace ssl::sim {

// Automatic colour calibration tried on the synthetic camera (issue 17), the
// way a user would: per camera of the thesis pair, AutoColorCalibrator sees
// `calibrationFrames` frames of one scene and makes thresholds; then vision
// runs with those thresholds on `evaluationFrames` frames of another scene
// (other placements, other noise) of the same cameras and is measured
// against the ground truth. The renderer's colours are never given to it.
class AutoCalibrationTrial
{
public:
    struct Options
    {
        FieldGeometry field = FieldGeometry::divisionB();
        int width_px = 780, height_px = 580;
        PatternScheme scheme = PatternScheme::SslStandard; // both teams
        CameraRealism realism = CameraRealism::hard();
        std::vector<RobotId> robots; // empty: SyntheticScene::twelveRobots() (SSL) or blue 0 + yellow 0 (thesis)
        bool ball = true;
        int calibrationFrames = 30;
        std::uint64_t calibrationSceneSeed = 1;
        int evaluationFrames = 100;
        std::uint64_t evaluationSceneSeed = 2;
        // Time stamps of the evaluation frames: start + f × interval (seconds;
        // what CameraRealism::daylight follows). Default: the cameras' 60 Hz from 0.
        double evaluationStart_s = 0.0;
        double evaluationInterval_s = 0.0; // ≤ 0: 1 / CameraRig::kDefaultFrameRate_hz
        // VisionConfig::onlineColorUpdate of the evaluation (blocking rebuilds: deterministic).
        bool onlineColorUpdate = false;
        int onlineUpdateEvery_frames = 30;
        // VisionConfig::autoExposure of the evaluation: each camera's exposure is
        // set to what its pipeline asks for after every frame (the next frame has it).
        bool autoExposure = false;
        bool refineThesisPatches = true; // VisionConfig::refineThesisPatches of the evaluation
        bool brightnessModel = true;     // AutoColorCalibrator::Options::brightnessModel
        // Called for every evaluation frame (diagnostics: where and why ids are
        // missed) with the thresholds that frame was processed with (the
        // calibrated ones, moved by the online update when it is on).
        std::function<void(const CameraFrame &, const vision::VisionResult &, const vision::ColorThresholds &)> onFrame;
    };
    struct CameraOutcome
    {
        int cameraId = 0;
        vision::AutoCalibrationReport report;
        vision::OnlineUpdateStatus online; // after the last evaluation frame
        vision::ExposureStatus exposure;   // after the last evaluation frame
        double minExposure = 1.0, maxExposure = 1.0; // the range the camera was set to
    };
    struct Outcome
    {
        std::vector<CameraOutcome> cameras;
        bool calibrated = false;             // every camera got thresholds
        AccuracyEvaluator::Summary accuracy; // evaluation frames, all cameras
        double segmentMedian_ms = 0.0, totalMedian_ms = 0.0;
        double blobsPerFrame = 0.0, droppedPerFrame = 0.0;
        double onlineMedian_ms = 0.0, onlineMax_ms = 0.0; // the online update's cost per frame (all frames)
    };

    static vision::VisionConfig visionConfig(PatternScheme scheme);
    static Outcome run(const Options &options);
};

} // namespace ssl::sim
