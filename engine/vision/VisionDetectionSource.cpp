#include "vision/VisionDetectionSource.h"

#include "vision/VisionLog.h"

namespace ssl::vision {

VisionDetectionSource::VisionDetectionSource()
    : m_runner(std::make_unique<VisionRunner>(ColorThresholds{}, VisionConfig{}))
{
}

VisionDetectionSource::~VisionDetectionSource()
{
    m_runner->stop();
}

void VisionDetectionSource::addCamera(std::unique_ptr<FrameSource> source, VisionPipeline pipeline,
                                      const CaptureWorker::Options &options)
{
    m_runner->addCamera(std::move(pipeline), std::move(source), VisionRunner::Capture::Threaded, options);
}

std::vector<DetectionFrame> VisionDetectionSource::takeDetections()
{
    VisionRunner::Step step = m_runner->step();
    for (const VisionRunner::Event &e : step.events)
        if (e.kind == VisionRunner::Event::Kind::ProcessError)
            qCWarning(lcVision) << "camera" << e.cameraId << ": frame skipped:" << e.message;
        else if (e.kind == VisionRunner::Event::Kind::ExposureRefused)
            qCWarning(lcVision).noquote() << "auto exposure:" << e.message;
    std::vector<DetectionFrame> out;
    out.reserve(step.cameras.size());
    for (VisionRunner::CameraResult &c : step.cameras)
        out.push_back(std::move(c.result.detections));
    return out;
}

void VisionDetectionSource::setThresholds(const ColorThresholds &thresholds)
{
    m_runner->setThresholds(thresholds, true); // no stall in the engine loop
}

void VisionDetectionSource::setConfig(const VisionConfig &config)
{
    m_runner->setConfig(config);
}

bool VisionDetectionSource::setCalibration(int cameraId, const CameraCalibration &calibration)
{
    return m_runner->setCalibration(cameraId, calibration);
}

} // namespace ssl::vision
