#include "vision/SimCameraBridge.h"

namespace ssl::vision {

ImageFormat SimCameraBridge::formatOf(sim::PixelFormat format)
{
    switch (format) {
    case sim::PixelFormat::Bgr: return ImageFormat::Bgr;
    case sim::PixelFormat::Yuyv: return ImageFormat::Yuyv;
    case sim::PixelFormat::BayerBg: return ImageFormat::BayerBg;
    }
    return ImageFormat::Bgr;
}

CameraCalibration SimCameraBridge::calibrationOf(int cameraId, const sim::CameraModel &model)
{
    const sim::CameraIntrinsics &s = model.intrinsics();
    CameraCalibration::Intrinsics k;
    k.width_px = s.width_px;
    k.height_px = s.height_px;
    k.fx = s.fx_px, k.fy = s.fy_px, k.cx = s.cx_px, k.cy = s.cy_px;
    k.k1 = s.k1, k.k2 = s.k2, k.p1 = s.p1, k.p2 = s.p2, k.k3 = s.k3;
    return CameraCalibration(cameraId, k, model.rvec(), model.tvec());
}

VisionResult SimCameraBridge::process(VisionPipeline &pipeline, const sim::CameraFrame &frame)
{
    return pipeline.process(frame.image, formatOf(frame.format), static_cast<std::uint32_t>(frame.frameNumber),
                            frame.captureTime_s);
}

} // namespace ssl::vision
