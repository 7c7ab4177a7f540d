#pragma once

#include "vision/FrameSource.h"

#include <QString>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace ssl::vision {

// Runs a frame source on its own thread so capture never blocks the caller
// (the engine loop): the newest frame waits in a one-frame slot, and
// takeLatest() only swaps it out. A live source overwrites an unread frame
// (counted as dropped); a file or folder waits until its frame was taken, so
// none is lost. A source that fails or disappears is reported, closed and
// reopened with exponential back-off (initialRetry_s doubling up to
// maxRetry_s) until stop().
class CaptureWorker
{
public:
    struct Options
    {
        double initialRetry_s = 0.1;
        double maxRetry_s = 5.0;
    };
    struct Status
    {
        enum class State { Starting, Running, Retrying, Ended, Stopped };
        State state = State::Starting;
        QString lastError;
        std::uint64_t frames = 0;     // delivered into the slot
        std::uint64_t dropped = 0;    // overwritten before anyone took them
        std::uint64_t errors = 0;
        std::uint64_t reconnects = 0; // successful reopenings after an error
        double fps = 0.0;             // capture rate (smoothed)
        double nextRetry_s = 0.0;     // current back-off
        QString exposureError;        // the source refused an exposure (FrameSource::setExposure)
        QString balanceError;         // … or a white balance (FrameSource::setWhiteBalance)
    };

    CaptureWorker(std::unique_ptr<FrameSource> source, const Options &options);
    explicit CaptureWorker(std::unique_ptr<FrameSource> source) : CaptureWorker(std::move(source), Options{}) {}
    ~CaptureWorker();
    CaptureWorker(const CaptureWorker &) = delete;
    CaptureWorker &operator=(const CaptureWorker &) = delete;

    void start();
    void stop(); // joins the thread; idempotent
    // The newest frame not taken yet, without waiting.
    std::optional<Frame> takeLatest();
    // Waits up to timeout_s for a frame (tests and the CLI).
    std::optional<Frame> waitLatest(double timeout_s);
    Status status() const;
    // Asks the source (on the capture thread, before its next grab) for this exposure factor.
    void requestExposure(double factor);
    void requestWhiteBalance(double blue, double red);
    QString sourceName() const { return m_name; }

private:
    void run();
    void setError(const QString &message, Status::State state);
    // Sleeps up to seconds unless stopped; false when stopped.
    bool sleepFor(double seconds);

    std::unique_ptr<FrameSource> m_source;
    QString m_name;
    bool m_live;
    Options m_options;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    mutable std::mutex m_mutex;
    std::condition_variable m_cv;
    std::optional<Frame> m_slot;
    std::optional<double> m_exposureRequest;
    std::optional<std::pair<double, double>> m_balanceRequest;
    Status m_status;
};

} // namespace ssl::vision
