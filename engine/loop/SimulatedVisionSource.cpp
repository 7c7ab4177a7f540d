#include "loop/SimulatedVisionSource.h"

#include "sim/SimulationSession.h"
#include "sim/camera/PixelFormatConverter.h"
#include "sim/camera/SimCameraBridge.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <future>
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
                                                          sim::SimCameraBridge::calibrationOf(c.id, c.model), config);
        // The look-up table now, not inside the first frame's latency.
        p->warmUp(sim::SimCameraBridge::formatOf(m_session->cameraFormat()));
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
    const std::vector<sim::CameraFrame> frames = m_session->takeCameraFrames();
    // Each camera's pipeline is independent: all but the last frame run on
    // worker threads, so two cameras cost about one on two cores.
    std::vector<std::pair<size_t, const sim::CameraFrame *>> jobs;
    for (const sim::CameraFrame &f : frames)
        for (size_t i = 0; i < m_pipelines.size(); ++i)
            if (m_pipelines[i]->cameraId() == f.cameraId)
                jobs.emplace_back(i, &f);
    std::vector<vision::VisionResult> results(jobs.size());
    std::vector<std::future<void>> running;
    for (size_t j = 0; j + 1 < jobs.size(); ++j)
        running.push_back(std::async(std::launch::async, [&, j] {
            results[j] = sim::SimCameraBridge::process(*m_pipelines[jobs[j].first], *jobs[j].second);
        }));
    if (!jobs.empty())
        results.back() = sim::SimCameraBridge::process(*m_pipelines[jobs.back().first], *jobs.back().second);
    for (auto &r : running)
        r.get();
    for (size_t j = 0; j < jobs.size(); ++j) {
        const size_t i = jobs[j].first;
        const sim::CameraFrame &f = *jobs[j].second;
        out.push_back(results[j].detections);
        std::lock_guard<std::mutex> lock(m_latestMutex);
        m_latest[i].image = f.image; // shared pixels; the camera renders a new Mat per frame
        m_latest[i].result = std::move(results[j]);
        m_latest[i].scale = 1.0;
        m_latest[i].status.state = vision::CaptureWorker::Status::State::Running;
        ++m_latest[i].status.frames;
        m_latest[i].status.fps = m_session->frameRate();
        m_formats[i] = f.format;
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
