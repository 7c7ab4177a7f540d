#include "vision/VisionRunner.h"

#include "vision/CameraMerger.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <future>

namespace ssl::vision {

namespace {
constexpr double kFpsSmoothing = 0.1; // as CaptureWorker's
constexpr double kMinSnapshotScale = 0.05;

double unixNow_s()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
} // namespace

struct VisionRunner::Camera
{
    std::unique_ptr<VisionPipeline> pipeline;
    Capture capture = Capture::Threaded;
    std::unique_ptr<FrameSource> source;   // inline
    std::unique_ptr<CaptureWorker> worker; // threaded
    CaptureWorker::Status inlineStatus;    // inline; under m_latestMutex
    std::optional<double> lastCapture_s;   // inline: for the rate
    // The last processed frame, under m_latestMutex.
    std::optional<VisionResult> last;
    Frame lastFrame;
    // Auto exposure: the factor last asked of the source (it starts at its own, 1), and whether it refused.
    double exposure = 1.0;
    bool exposureRefused = false;
    std::array<double, 2> balance{{1.0, 1.0}};
    bool balanceRefused = false;
};

VisionRunner::VisionRunner(const ColorThresholds &thresholds, const VisionConfig &config)
    : VisionRunner(thresholds, config, Options{})
{
}

VisionRunner::VisionRunner(const ColorThresholds &thresholds, const VisionConfig &config, const Options &options)
    : m_thresholds(thresholds), m_config(config), m_options(options)
{
    m_options.maxFramesPerStep = std::max(1, m_options.maxFramesPerStep);
}

VisionRunner::~VisionRunner()
{
    stop();
}

void VisionRunner::stop()
{
    for (auto &c : m_cameras)
        if (c->worker)
            c->worker->stop();
}

bool VisionRunner::addCamera(int cameraId, std::unique_ptr<FrameSource> source, const CameraCalibration &calibration,
                             Capture capture, const CaptureWorker::Options &captureOptions, QString *error)
{
    return addCamera(VisionPipeline(cameraId, m_thresholds, calibration, m_config), std::move(source), capture,
                     captureOptions, error);
}

bool VisionRunner::addCamera(VisionPipeline pipeline, std::unique_ptr<FrameSource> source, Capture capture,
                             const CaptureWorker::Options &captureOptions, QString *error)
{
    auto c = std::make_unique<Camera>();
    c->capture = capture;
    if (capture == Capture::Inline) {
        QString why;
        if (!source->open(why)) {
            if (error)
                *error = why;
            return false;
        }
        c->source = std::move(source);
    } else {
        c->worker = std::make_unique<CaptureWorker>(std::move(source), captureOptions);
        c->worker->start();
    }
    c->pipeline = std::make_unique<VisionPipeline>(std::move(pipeline));
    m_cameras.push_back(std::move(c));
    return true;
}

std::vector<int> VisionRunner::cameraIds() const
{
    std::vector<int> ids;
    for (const auto &c : m_cameras)
        ids.push_back(c->pipeline->cameraId());
    return ids;
}

void VisionRunner::warmUp(ImageFormat format)
{
    for (auto &c : m_cameras)
        c->pipeline->warmUp(format);
}

VisionRunner::Step VisionRunner::step()
{
    Step out;
    const auto start = std::chrono::steady_clock::now();
    struct Grabbed
    {
        Frame frame;
        double grabbedUnix_s = 0.0;
        std::optional<VisionResult> result;
        QString error;
    };
    std::vector<std::vector<Grabbed>> grabbed(m_cameras.size());
    for (std::size_t i = 0; i < m_cameras.size(); ++i) {
        Camera &c = *m_cameras[i];
        const int id = c.pipeline->cameraId();
        if (c.worker) {
            if (std::optional<Frame> f = c.worker->takeLatest())
                grabbed[i].push_back({std::move(*f), unixNow_s(), std::nullopt, {}});
            continue;
        }
        for (int k = 0; k < m_options.maxFramesPerStep; ++k) {
            Frame f;
            QString error;
            const FrameSource::Grab g = c.source->grab(f, error);
            if (g == FrameSource::Grab::NoFrame)
                break;
            std::lock_guard<std::mutex> lock(m_latestMutex);
            CaptureWorker::Status &s = c.inlineStatus;
            if (g == FrameSource::Grab::End) {
                s.state = CaptureWorker::Status::State::Ended;
                out.events.push_back({id, Event::Kind::End, {}, c.source->isLive()});
                out.ended = true;
                break;
            }
            if (g == FrameSource::Grab::Error) {
                ++s.errors;
                s.lastError = error;
                out.events.push_back({id, Event::Kind::GrabError, error, c.source->isLive()});
                break;
            }
            ++s.frames;
            s.state = CaptureWorker::Status::State::Running;
            if (c.lastCapture_s && f.captureTime_s > *c.lastCapture_s) {
                const double rate = 1.0 / (f.captureTime_s - *c.lastCapture_s);
                s.fps = s.fps > 0.0 ? (1.0 - kFpsSmoothing) * s.fps + kFpsSmoothing * rate : rate;
            }
            c.lastCapture_s = f.captureTime_s;
            grabbed[i].push_back({std::move(f), unixNow_s(), std::nullopt, {}});
        }
    }

    // One task per camera (its pipeline is not thread-safe), all but the
    // last on worker threads: two cameras cost about one on two cores.
    auto processCamera = [this, &grabbed](std::size_t i) {
        VisionPipeline &p = *m_cameras[i]->pipeline;
        for (Grabbed &g : grabbed[i]) {
            try {
                g.result = p.process(g.frame.image, g.frame.format, static_cast<std::uint32_t>(g.frame.frameNumber),
                                     g.frame.captureTime_s, g.frame.exposure, {{g.frame.balanceBlue, g.frame.balanceRed}});
            } catch (const std::exception &e) {
                g.error = QString::fromUtf8(e.what());
            }
        }
    };
    std::vector<std::size_t> busy;
    for (std::size_t i = 0; i < grabbed.size(); ++i)
        if (!grabbed[i].empty())
            busy.push_back(i);
    std::vector<std::future<void>> running;
    for (std::size_t j = 0; j < busy.size(); ++j) {
        if (m_options.parallel && j + 1 < busy.size())
            running.push_back(std::async(std::launch::async, processCamera, busy[j]));
        else
            processCamera(busy[j]);
    }
    for (auto &r : running)
        r.get();

    // Frame-major results; each camera keeps its last good frame for the panel.
    std::size_t most = 0;
    for (const auto &g : grabbed)
        most = std::max(most, g.size());
    std::vector<DetectionFrame> all;
    for (std::size_t k = 0; k < most; ++k) {
        for (std::size_t i = 0; i < grabbed.size(); ++i) {
            if (k >= grabbed[i].size())
                continue;
            Grabbed &g = grabbed[i][k];
            const int id = m_cameras[i]->pipeline->cameraId();
            if (!g.result) {
                out.events.push_back({id, Event::Kind::ProcessError, g.error,
                                      m_cameras[i]->source ? m_cameras[i]->source->isLive() : true});
                continue;
            }
            all.push_back(g.result->detections);
            out.cameras.push_back({id, g.frame, *g.result, g.grabbedUnix_s});
        }
    }
    // Auto exposure: what the pipeline asks for goes to the camera for its next frames
    // (back to its own when switched off); a source that cannot is told once.
    for (std::size_t i = 0; i < m_cameras.size(); ++i) {
        Camera &c = *m_cameras[i];
        if (c.worker && !c.exposureRefused) {
            const QString why = c.worker->status().exposureError;
            if (!why.isEmpty()) {
                c.exposureRefused = true;
                c.pipeline->setExposureUnsupported(why);
                out.events.push_back({c.pipeline->cameraId(), Event::Kind::ExposureRefused, why, true});
            }
        }
        const ExposureStatus &st = c.pipeline->exposureStatus();
        const std::array<double, 2> balance = st.enabled ? st.balance : std::array<double, 2>{{1.0, 1.0}};
        if (balance != c.balance && !c.balanceRefused) {
            c.balance = balance;
            QString why;
            if (c.worker) {
                c.worker->requestWhiteBalance(balance[0], balance[1]);
            } else if (!c.source->setWhiteBalance(balance[0], balance[1], why)) {
                c.balanceRefused = true;
                c.pipeline->setBalanceUnsupported(why);
                out.events.push_back({c.pipeline->cameraId(), Event::Kind::ExposureRefused, why, c.source->isLive()});
            }
        }
        if (c.worker && !c.balanceRefused) {
            const QString why = c.worker->status().balanceError;
            if (!why.isEmpty()) {
                c.balanceRefused = true;
                c.pipeline->setBalanceUnsupported(why);
                out.events.push_back({c.pipeline->cameraId(), Event::Kind::ExposureRefused, why, true});
            }
        }
        const double wanted = st.enabled ? st.exposure : 1.0;
        if (wanted == c.exposure || c.exposureRefused)
            continue;
        c.exposure = wanted;
        if (c.worker) {
            c.worker->requestExposure(wanted);
            continue;
        }
        QString why;
        if (!c.source->setExposure(wanted, why)) {
            c.exposureRefused = true;
            c.pipeline->setExposureUnsupported(why);
            out.events.push_back({c.pipeline->cameraId(), Event::Kind::ExposureRefused, why, c.source->isLive()});
        }
    }
    {
        std::lock_guard<std::mutex> lock(m_latestMutex);
        for (std::size_t i = 0; i < grabbed.size(); ++i) {
            for (auto it = grabbed[i].rbegin(); it != grabbed[i].rend(); ++it) {
                if (!it->result)
                    continue;
                m_cameras[i]->last = std::move(*it->result);
                m_cameras[i]->lastFrame = std::move(it->frame);
                break;
            }
        }
    }
    if (!out.cameras.empty()) {
        out.merged = CameraMerger::merge(all);
        out.wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    }
    return out;
}

void VisionRunner::setThresholds(const ColorThresholds &thresholds, bool inBackground)
{
    for (auto &c : m_cameras) {
        if (inBackground)
            c->pipeline->setThresholdsInBackground(thresholds);
        else
            c->pipeline->setThresholds(thresholds);
    }
    m_thresholds = thresholds;
}

void VisionRunner::setConfig(const VisionConfig &config)
{
    if (config.autoExposure != m_config.autoExposure)
        for (auto &c : m_cameras)
            c->exposureRefused = c->balanceRefused = false; // switched again: ask again (and say again if it cannot)
    m_config = config;
    for (auto &c : m_cameras)
        c->pipeline->setConfig(config);
}

bool VisionRunner::setCalibration(int cameraId, const CameraCalibration &calibration)
{
    Camera *c = find(cameraId);
    if (!c)
        return false;
    CameraCalibration k = calibration;
    k.setCameraId(cameraId);
    c->pipeline->setCalibration(k);
    return true;
}

const VisionPipeline *VisionRunner::pipeline(int cameraId) const
{
    const Camera *c = find(cameraId);
    return c ? c->pipeline.get() : nullptr;
}

FrameSource *VisionRunner::source(int cameraId)
{
    Camera *c = find(cameraId);
    return c ? c->source.get() : nullptr;
}

std::optional<CaptureWorker::Status> VisionRunner::status(int cameraId) const
{
    const Camera *c = find(cameraId);
    if (!c)
        return std::nullopt;
    if (c->worker)
        return c->worker->status();
    std::lock_guard<std::mutex> lock(m_latestMutex);
    return c->inlineStatus;
}

const VisionResult *VisionRunner::lastResult(int cameraId) const
{
    const Camera *c = find(cameraId);
    return c && c->last ? &*c->last : nullptr;
}

std::optional<VisionSnapshot> VisionRunner::snapshot(int cameraId, double scale) const
{
    const Camera *c = find(cameraId);
    if (!c)
        return std::nullopt;
    VisionSnapshot s;
    s.cameraId = cameraId;
    Frame frame;
    {
        std::lock_guard<std::mutex> lock(m_latestMutex);
        if (!c->last || c->lastFrame.image.empty())
            return std::nullopt;
        s.result = *c->last;
        frame = c->lastFrame; // shared pixels: nobody writes into a frame once captured
        if (!c->worker)
            s.status = c->inlineStatus;
    }
    if (c->worker)
        s.status = c->worker->status();
    cv::Mat bgr;
    switch (frame.format) {
    case ImageFormat::Bgr: bgr = frame.image; break;
    case ImageFormat::Yuyv: cv::cvtColor(frame.image, bgr, cv::COLOR_YUV2BGR_YUYV); break;
    case ImageFormat::BayerBg: cv::cvtColor(frame.image, bgr, cv::COLOR_BayerBG2BGR); break;
    }
    s.scale = scale > 0.0 ? std::clamp(scale, kMinSnapshotScale, 1.0) : 1.0;
    if (s.scale < 1.0)
        cv::resize(bgr, s.image, cv::Size(), s.scale, s.scale, cv::INTER_AREA);
    else
        s.image = bgr.clone(); // the published image is the panel's own
    return s;
}

VisionRunner::Camera *VisionRunner::find(int cameraId)
{
    for (auto &c : m_cameras)
        if (c->pipeline->cameraId() == cameraId)
            return c.get();
    return nullptr;
}

const VisionRunner::Camera *VisionRunner::find(int cameraId) const
{
    for (const auto &c : m_cameras)
        if (c->pipeline->cameraId() == cameraId)
            return c.get();
    return nullptr;
}

} // namespace ssl::vision
