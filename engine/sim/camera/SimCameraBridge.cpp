#include "sim/camera/SimCameraBridge.h"

namespace ssl::sim {

vision::ImageFormat SimCameraBridge::formatOf(PixelFormat format)
{
    switch (format) {
    case PixelFormat::Bgr: return vision::ImageFormat::Bgr;
    case PixelFormat::Yuyv: return vision::ImageFormat::Yuyv;
    case PixelFormat::BayerBg: return vision::ImageFormat::BayerBg;
    }
    return vision::ImageFormat::Bgr;
}

vision::CameraCalibration SimCameraBridge::calibrationOf(int cameraId, const CameraModel &model)
{
    const CameraIntrinsics &s = model.intrinsics();
    vision::CameraCalibration::Intrinsics k;
    k.width_px = s.width_px;
    k.height_px = s.height_px;
    k.fx = s.fx_px, k.fy = s.fy_px, k.cx = s.cx_px, k.cy = s.cy_px;
    k.k1 = s.k1, k.k2 = s.k2, k.p1 = s.p1, k.p2 = s.p2, k.k3 = s.k3;
    return vision::CameraCalibration(cameraId, k, model.rvec(), model.tvec());
}

vision::VisionResult SimCameraBridge::process(vision::VisionPipeline &pipeline, const CameraFrame &frame)
{
    return pipeline.process(frame.image, formatOf(frame.format), static_cast<std::uint32_t>(frame.frameNumber),
                            frame.captureTime_s, frame.exposure, {{frame.balanceBlue, frame.balanceRed}});
}

} // namespace ssl::sim
