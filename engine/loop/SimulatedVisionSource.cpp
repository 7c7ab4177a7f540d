#include "loop/SimulatedVisionSource.h"

#include "sim/SimulationSession.h"
#include "sim/camera/PixelFormatConverter.h"
#include "vision/SimCameraBridge.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <stdexcept>

namespace ssl::loop {

SimulatedVisionSource::SimulatedVisionSource(std::shared_ptr<sim::SimulationSession> session,
                                             const vision::ColorThresholds &thresholds, const vision::VisionConfig &config)
    : m_session(std::move(session))
    , m_thresholds(thresholds)
{
    const sim::CameraRig *rig = m_session->rig();
    if (!rig)
        throw std::invalid_argument("the simulation produces no camera frames (Output::Detections)");
    for (const auto &c : rig->cameras()) {
        auto p = std::make_unique<vision::VisionPipeline>(c.id, thresholds,
                                                          vision::SimCameraBridge::calibrationOf(c.id, c.model), config);
        // The look-up table now, not inside the first frame's latency.
        p->warmUp(vision::SimCameraBridge::formatOf(m_session->cameraFormat()));
        m_pipelines.push_back(std::move(p));
        vision::VisionSnapshot s;
        s.cameraId = c.id;
        m_latest.push_back(s);
        m_formats.push_back(m_session->cameraFormat());
    }
}

void SimulatedVisionSource::setThresholds(const vision::ColorThresholds &thresholds)
{
    m_thresholds = thresholds;
    for (auto &p : m_pipelines)
        p->setThresholdsInBackground(thresholds);
}

std::vector<DetectionFrame> SimulatedVisionSource::takeDetections()
{
    std::vector<DetectionFrame> out;
    const auto start = std::chrono::steady_clock::now();
    for (const sim::CameraFrame &f : m_session->takeCameraFrames()) {
        for (size_t i = 0; i < m_pipelines.size(); ++i) {
            if (m_pipelines[i]->cameraId() != f.cameraId)
                continue;
            vision::VisionResult r = vision::SimCameraBridge::process(*m_pipelines[i], f);
            out.push_back(r.detections);
            std::lock_guard<std::mutex> lock(m_latestMutex);
            m_latest[i].image = f.image; // shared pixels; the camera renders a new Mat per frame
            m_latest[i].result = std::move(r);
            m_latest[i].scale = 1.0;
            m_latest[i].status.state = vision::CaptureWorker::Status::State::Running;
            ++m_latest[i].status.frames;
            m_latest[i].status.fps = m_session->frameRate();
            m_formats[i] = f.format;
        }
    }
    if (!out.empty())
        m_lastVision_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    return out;
}

std::vector<int> SimulatedVisionSource::cameraIds() const
{
    std::vector<int> ids;
    for (const auto &p : m_pipelines)
        ids.push_back(p->cameraId());
    return ids;
}

vision::VisionSnapshot SimulatedVisionSource::snapshot(int cameraId, double scale) const
{
    std::lock_guard<std::mutex> lock(m_latestMutex);
    for (size_t i = 0; i < m_latest.size(); ++i) {
        if (m_latest[i].cameraId != cameraId)
            continue;
        vision::VisionSnapshot s = m_latest[i];
        if (!s.image.empty()) {
            cv::Mat bgr = sim::PixelFormatConverter::toBgr(s.image, m_formats[i]);
            if (scale > 0.0 && scale < 1.0) {
                cv::resize(bgr, s.image, cv::Size(), scale, scale, cv::INTER_AREA);
                s.scale = scale;
            } else {
                s.image = bgr;
            }
        }
        return s;
    }
    return {};
}

} // namespace ssl::loop
