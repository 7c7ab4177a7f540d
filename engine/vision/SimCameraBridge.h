#pragma once

#include "sim/camera/CameraFrame.h"
#include "sim/camera/CameraModel.h"
#include "vision/CameraCalibration.h"
#include "vision/ImageFormat.h"
#include "vision/VisionPipeline.h"

namespace ssl::vision {

// Vision on the simulator's synthetic camera (engine/sim/camera), from the
// outside: its pixel formats, its exact camera model as a calibration, and
// one call to process a sim::CameraFrame (what the engine wires the
// simulator's camera output to).
class SimCameraBridge
{
public:
    static ImageFormat formatOf(sim::PixelFormat format);
    // The synthetic camera's own model as a calibration (intrinsics,
    // distortion and pose are the same OpenCV model).
    static CameraCalibration calibrationOf(int cameraId, const sim::CameraModel &model);
    static VisionResult process(VisionPipeline &pipeline, const sim::CameraFrame &frame);
};

} // namespace ssl::vision
