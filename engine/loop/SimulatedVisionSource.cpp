#include "loop/SimulatedVisionSource.h"

#include "sim/SimulationSession.h"
#include "sim/camera/SessionFrameSource.h"
#include "sim/camera/SimCameraBridge.h"
#include "vision/VisionLog.h"

#include <stdexcept>

namespace ssl::loop {

namespace {
// The session renders a frame per camera per simulated frame; at a high
// simulation speed several wait at once, and every one reaches the tracker.
constexpr int kMaxFramesPerStep = 64;
} // namespace

SimulatedVisionSource::SimulatedVisionSource(std::shared_ptr<sim::SimulationSession> session,
                                             const vision::ColorThresholds &thresholds, const vision::VisionConfig &config)
    : m_session(std::move(session))
{
    vision::VisionRunner::Options options;
    options.maxFramesPerStep = kMaxFramesPerStep;
    m_runner = std::make_unique<vision::VisionRunner>(thresholds, config, options);
    const sim::CameraRig *rig = m_session->rig();
    if (!rig)
        throw std::invalid_argument("the simulation produces no camera frames (Output::Detections)");
    auto sources = sim::SessionFrameSource::forEveryCamera(m_session);
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const auto &c = rig->cameras()[i];
        m_runner->addCamera(c.id, std::move(sources[i]), sim::SimCameraBridge::calibrationOf(c.id, c.model),
                            vision::VisionRunner::Capture::Inline);
    }
    // The look-up table now, not inside the first frame's latency.
    m_runner->warmUp(sim::SimCameraBridge::formatOf(m_session->cameraFormat()));
}

void SimulatedVisionSource::setThresholds(const vision::ColorThresholds &thresholds)
{
    m_runner->setThresholds(thresholds, true);
}

bool SimulatedVisionSource::setCalibration(int cameraId, const vision::CameraCalibration &calibration)
{
    return m_runner->setCalibration(cameraId, calibration);
}

std::vector<DetectionFrame> SimulatedVisionSource::takeDetections()
{
    vision::VisionRunner::Step step = m_runner->step();
    for (const vision::VisionRunner::Event &e : step.events)
        qCWarning(vision::lcVision) << "simulated camera" << e.cameraId << ":" << e.message;
    std::vector<DetectionFrame> out;
    out.reserve(step.cameras.size());
    for (vision::VisionRunner::CameraResult &c : step.cameras)
        out.push_back(std::move(c.result.detections));
    if (!out.empty())
        m_lastVision_us = step.wall_us;
    return out;
}

vision::VisionSnapshot SimulatedVisionSource::snapshot(int cameraId, double scale) const
{
    if (std::optional<vision::VisionSnapshot> s = m_runner->snapshot(cameraId, scale))
        return *s;
    vision::VisionSnapshot empty;
    empty.cameraId = cameraId;
    if (std::optional<vision::CaptureWorker::Status> st = m_runner->status(cameraId))
        empty.status = *st;
    return empty;
}

} // namespace ssl::loop
