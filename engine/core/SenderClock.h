#pragma once

#include <QString>

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>

namespace ssl {

// Where a sender's clock stands against ours, from (sender stamp, our receive
// time) pairs — one per datagram, e.g. SSL-Vision's t_sent and the moment the
// station read the packet. Never assume a sender's clock is ours: real
// SSL-Vision stamps Unix time, grSim seconds since it started, a log replays
// old times, and a camera machine's clock can be seconds off or run fast.
//
// Model: d = received − stamp = (our clock − sender clock) + one-way delay.
//  - Level: the minimum of d over a sliding window (window_s) is the delay
//    floor; jitter only ever adds to d, so the minimum is robust to it. The
//    floor's own delay (sub-millisecond on a LAN) cannot be told apart from an
//    offset and counts as zero: a stamp converted to our clock is "when that
//    fastest packet would have arrived".
//  - Drift: a least-squares line through the minima of bin_s bins over the
//    last fitSpan_s, applied once the bins span minDriftSpan_s.
//  - Jumps: a sample more than jumpThreshold_s away from the prediction is
//    suspect; it is converted by its own receive time (as if the delay were
//    zero) and does not move the estimate. Suspects that agree with each
//    other (within jumpAgreement_s) for jumpConfirm_s of sender time are a
//    jump — a log restarting, grSim restarting, a clock being stepped — and
//    the estimate re-locks on them (counted in jumps). A burst after a
//    network stall does not agree with itself and is not taken for a jump.
//  - An offset above absurdOffset_s is flagged (a simulator counting from its
//    start, a machine without a set clock), not refused.
// Plain value type; not thread-safe; no Qt.
class SenderClock
{
public:
    struct Params
    {
        double window_s = 2.0;
        double bin_s = 0.5;
        double fitSpan_s = 30.0;
        double minDriftSpan_s = 10.0;
        double maxDrift_ppm = 1000.0; // a fit beyond this is not applied (clamped)
        double jumpThreshold_s = 0.5;
        double jumpAgreement_s = 0.1;
        double jumpConfirm_s = 0.25;
        double absurdOffset_s = 6.0 * 3600.0;
    };

    struct Status
    {
        bool locked = false;
        double offset_s = 0.0;  // sender clock − our clock (incl. the delay floor, which counts as zero)
        double drift_ppm = 0.0; // how much faster the sender's clock runs than ours
        bool driftKnown = false; // the minima span minDriftSpan_s (before: drift 0, not applied)
        double jitter_s = 0.0;  // standard deviation of the delay above the floor, over the window
        std::uint64_t samples = 0;
        std::uint64_t jumps = 0;   // re-locks after a jump
        std::uint64_t suspects = 0; // samples not used (off the prediction by more than the threshold)
        bool absurd = false;       // |offset| > absurdOffset_s
    };

    // What observe() made of one sample.
    enum class Sample { Locked, Used, Suspect, Jump };

    SenderClock() : SenderClock(Params{}) {}
    explicit SenderClock(const Params &params) : m_params(params) {}

    // One (sender stamp, our receive time) pair, in seconds of each clock.
    Sample observe(double stamp_s, double received_s);
    // A stamp of the sender's clock in ours (for a stamp near the last
    // sample, e.g. a frame's capture time next to its sent time). Before the
    // first sample: unchanged.
    double toLocal(double stamp_s) const;
    // The last sample's stamp in our clock: toLocal(), except for a suspect,
    // which is taken at its receive time.
    double lastToLocal(double stamp_s) const;

    Status status() const;
    const Params &params() const { return m_params; }
    void reset();

    // "+1.2 ms", "−3.50 s", "−56.1 years": an offset for people.
    static QString formatOffset(double seconds);

private:
    struct Point
    {
        double stamp_s;
        double d_s;
        double received_s;
    };
    struct Bin
    {
        double startReceived_s;
        Point min;
    };

    void lock(const Point &p);
    void add(const Point &p);
    double predicted(double stamp_s) const; // d at a stamp
    void refit();

    Params m_params;
    bool m_locked = false;
    double m_stampRef_s = 0.0; // x origin of the drift line (precision)
    double m_slope = 0.0;      // d per second of stamp (= −drift)
    bool m_slopeKnown = false;
    double m_floor_s = 0.0;    // minimum over the window of d − slope·(stamp − ref)
    double m_jitter_s = 0.0;
    std::deque<Point> m_window;
    std::deque<Bin> m_bins;
    std::deque<Point> m_suspects;
    bool m_lastSuspect = false;
    double m_lastReceived_s = 0.0;
    double m_lastStamp_s = 0.0;
    std::uint64_t m_samples = 0, m_jumps = 0, m_suspectCount = 0;
};

} // namespace ssl
