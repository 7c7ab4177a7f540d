#include "vision/VisionDetectionSource.h"

#include "vision/VisionLog.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace ssl::vision {

VisionDetectionSource::~VisionDetectionSource()
{
    for (Camera &c : m_cameras)
        c.capture->stop();
}

void VisionDetectionSource::addCamera(std::unique_ptr<FrameSource> source, VisionPipeline pipeline,
                                      const CaptureWorker::Options &options)
{
    Camera c;
    c.capture = std::make_unique<CaptureWorker>(std::move(source), options);
    c.pipeline = std::make_unique<VisionPipeline>(std::move(pipeline));
    c.capture->start();
    m_cameras.push_back(std::move(c));
}

std::vector<DetectionFrame> VisionDetectionSource::takeDetections()
{
    std::vector<DetectionFrame> out;
    for (Camera &c : m_cameras) {
        std::optional<Frame> f = c.capture->takeLatest();
        if (!f)
            continue;
        try {
            VisionResult r = c.pipeline->process(f->image, f->format, static_cast<std::uint32_t>(f->frameNumber),
                                                 f->captureTime_s);
            out.push_back(r.detections);
            c.last = std::move(r);
            c.lastImage = f->image;
            c.lastFormat = f->format;
        } catch (const std::exception &e) {
            qCWarning(lcVision) << "camera" << c.pipeline->cameraId() << ": frame skipped:" << e.what();
        }
    }
    return out;
}

void VisionDetectionSource::setThresholds(const ColorThresholds &thresholds)
{
    for (Camera &c : m_cameras)
        c.pipeline->setThresholdsInBackground(thresholds); // no stall in the engine loop
}

void VisionDetectionSource::setConfig(const VisionConfig &config)
{
    for (Camera &c : m_cameras)
        c.pipeline->setConfig(config);
}

bool VisionDetectionSource::setCalibration(int cameraId, const CameraCalibration &calibration)
{
    Camera *c = find(cameraId);
    if (!c)
        return false;
    c->pipeline->setCalibration(calibration);
    return true;
}

const VisionResult *VisionDetectionSource::lastResult(int cameraId) const
{
    const Camera *c = find(cameraId);
    return c && c->last ? &*c->last : nullptr;
}

std::optional<CaptureWorker::Status> VisionDetectionSource::status(int cameraId) const
{
    const Camera *c = find(cameraId);
    if (!c)
        return std::nullopt;
    return c->capture->status();
}

const cv::Mat *VisionDetectionSource::lastImage(int cameraId, ImageFormat *format) const
{
    const Camera *c = find(cameraId);
    if (!c || c->lastImage.empty())
        return nullptr;
    if (format)
        *format = c->lastFormat;
    return &c->lastImage;
}

std::vector<int> VisionDetectionSource::cameraIds() const
{
    std::vector<int> ids;
    for (const Camera &c : m_cameras)
        ids.push_back(c.pipeline->cameraId());
    return ids;
}

std::optional<VisionSnapshot> VisionDetectionSource::snapshot(int cameraId, double scale) const
{
    const Camera *c = find(cameraId);
    if (!c || !c->last || c->lastImage.empty())
        return std::nullopt;
    VisionSnapshot s;
    s.cameraId = cameraId;
    s.result = *c->last;
    s.status = c->capture->status();
    cv::Mat bgr;
    switch (c->lastFormat) {
    case ImageFormat::Bgr: bgr = c->lastImage; break;
    case ImageFormat::Yuyv: cv::cvtColor(c->lastImage, bgr, cv::COLOR_YUV2BGR_YUYV); break;
    case ImageFormat::BayerBg: cv::cvtColor(c->lastImage, bgr, cv::COLOR_BayerBG2BGR); break;
    }
    s.scale = std::clamp(scale, 0.05, 1.0);
    if (s.scale < 1.0)
        cv::resize(bgr, s.image, cv::Size(), s.scale, s.scale, cv::INTER_AREA);
    else
        s.image = bgr.clone(); // the capture thread's buffer is not ours to share
    return s;
}

VisionDetectionSource::Camera *VisionDetectionSource::find(int cameraId)
{
    for (Camera &c : m_cameras)
        if (c.pipeline->cameraId() == cameraId)
            return &c;
    return nullptr;
}

const VisionDetectionSource::Camera *VisionDetectionSource::find(int cameraId) const
{
    for (const Camera &c : m_cameras)
        if (c.pipeline->cameraId() == cameraId)
            return &c;
    return nullptr;
}

} // namespace ssl::vision
