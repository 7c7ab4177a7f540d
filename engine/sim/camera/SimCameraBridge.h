#pragma once

#include "sim/camera/CameraFrame.h"
#include "sim/camera/CameraModel.h"
#include "vision/CameraCalibration.h"
#include "vision/ImageFormat.h"
#include "vision/VisionPipeline.h"

namespace ssl::sim {

// Vision on the simulator's synthetic camera (engine/sim/camera), from the
// outside: its pixel formats, its exact camera model as a calibration, and
// one call to process a CameraFrame (what the engine wires the
// simulator's camera output to).
class SimCameraBridge
{
public:
    static vision::ImageFormat formatOf(PixelFormat format);
    // The synthetic camera's own model as a calibration (intrinsics,
    // distortion and pose are the same OpenCV model).
    static vision::CameraCalibration calibrationOf(int cameraId, const CameraModel &model);
    static vision::VisionResult process(vision::VisionPipeline &pipeline, const CameraFrame &frame);
};

} // namespace ssl::sim
