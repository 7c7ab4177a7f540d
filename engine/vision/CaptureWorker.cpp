#include "vision/CaptureWorker.h"

#include "vision/VisionLog.h"

#include <algorithm>
#include <chrono>

namespace ssl::vision {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kFpsSmoothing = 0.1;
// A polled source without a new frame is asked again after this long.
constexpr double kPollInterval_s = 0.002;
} // namespace

CaptureWorker::CaptureWorker(std::unique_ptr<FrameSource> source, const Options &options)
    : m_source(std::move(source)), m_name(m_source->name()), m_live(m_source->isLive()), m_options(options)
{
}

CaptureWorker::~CaptureWorker()
{
    stop();
}

void CaptureWorker::start()
{
    if (m_thread.joinable())
        return;
    m_stop = false;
    m_thread = std::thread([this] { run(); });
}

void CaptureWorker::stop()
{
    m_stop = true;
    m_cv.notify_all();
    if (m_thread.joinable())
        m_thread.join();
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_status.state != Status::State::Ended)
        m_status.state = Status::State::Stopped;
}

std::optional<Frame> CaptureWorker::takeLatest()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    std::optional<Frame> out;
    out.swap(m_slot);
    m_cv.notify_all();
    return out;
}

std::optional<Frame> CaptureWorker::waitLatest(double timeout_s)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                  [&] { return m_slot.has_value() || m_status.state == Status::State::Ended || m_stop; });
    std::optional<Frame> out;
    out.swap(m_slot);
    m_cv.notify_all();
    return out;
}

CaptureWorker::Status CaptureWorker::status() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_status;
}

void CaptureWorker::requestExposure(double factor)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_exposureRequest = factor;
}

void CaptureWorker::requestWhiteBalance(double blue, double red)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_balanceRequest = std::make_pair(blue, red);
}

void CaptureWorker::setError(const QString &message, Status::State state)
{
    qCWarning(lcVision).noquote() << message;
    std::lock_guard<std::mutex> lock(m_mutex);
    m_status.lastError = message;
    m_status.state = state;
    ++m_status.errors;
}

bool CaptureWorker::sleepFor(double seconds)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_cv.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return m_stop.load(); });
    return !m_stop;
}

void CaptureWorker::run()
{
    double backoff = m_options.initialRetry_s;
    bool open = false, hadError = false;
    Clock::time_point last{};
    while (!m_stop) {
        QString error;
        if (!open) {
            open = m_source->open(error);
            if (!open) {
                setError(error, Status::State::Retrying);
                {
                    std::lock_guard<std::mutex> lock(m_mutex);
                    m_status.nextRetry_s = backoff;
                }
                if (!sleepFor(backoff))
                    break;
                backoff = std::min(m_options.maxRetry_s, 2.0 * backoff);
                continue;
            }
            std::lock_guard<std::mutex> lock(m_mutex);
            if (hadError)
                ++m_status.reconnects;
            m_status.state = Status::State::Running;
        }
        std::optional<double> exposure;
        std::optional<std::pair<double, double>> balance;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            exposure.swap(m_exposureRequest);
            balance.swap(m_balanceRequest);
        }
        if (balance) {
            QString why;
            const bool ok = m_source->setWhiteBalance(balance->first, balance->second, why);
            std::lock_guard<std::mutex> lock(m_mutex);
            m_status.balanceError = ok ? QString() : why;
        }
        if (exposure) {
            QString why;
            const bool ok = m_source->setExposure(*exposure, why);
            std::lock_guard<std::mutex> lock(m_mutex);
            m_status.exposureError = ok ? QString() : why;
        }
        Frame frame;
        const FrameSource::Grab g = m_source->grab(frame, error);
        if (g == FrameSource::Grab::End) {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_status.state = Status::State::Ended;
            m_cv.notify_all();
            break;
        }
        if (g == FrameSource::Grab::NoFrame) {
            if (!sleepFor(kPollInterval_s))
                break;
            continue;
        }
        if (g == FrameSource::Grab::Error) {
            hadError = true;
            if (m_live) {
                // The camera went away: close, wait, reopen.
                setError(error, Status::State::Retrying);
                m_source->close();
                open = false;
                {
                    std::lock_guard<std::mutex> lock(m_mutex);
                    m_status.nextRetry_s = backoff;
                }
                if (!sleepFor(backoff))
                    break;
                backoff = std::min(m_options.maxRetry_s, 2.0 * backoff);
            } else {
                setError(error, Status::State::Running); // one bad file: skip it
            }
            continue;
        }
        backoff = m_options.initialRetry_s;
        const auto now = Clock::now();
        std::unique_lock<std::mutex> lock(m_mutex);
        if (!m_live) // a file: wait until the consumer took the previous frame
            m_cv.wait(lock, [&] { return !m_slot.has_value() || m_stop.load(); });
        if (m_stop)
            break;
        if (m_slot)
            ++m_status.dropped;
        m_slot = std::move(frame);
        ++m_status.frames;
        m_status.state = Status::State::Running;
        if (last != Clock::time_point{}) {
            const double dt = std::chrono::duration<double>(now - last).count();
            if (dt > 0.0)
                m_status.fps = m_status.fps > 0.0 ? (1.0 - kFpsSmoothing) * m_status.fps + kFpsSmoothing / dt : 1.0 / dt;
        }
        last = now;
        m_cv.notify_all();
    }
    m_source->close();
}

} // namespace ssl::vision
