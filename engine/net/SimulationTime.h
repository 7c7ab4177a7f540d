#pragma once

#include "core/SenderClock.h"

#include <cstdint>
#include <deque>

namespace ssl::net {

// Whether a vision sender's stamps are a simulation's time rather than a
// clock. grSim steps 1/60 s of simulation per 17 ms timer tick (its time
// runs 2 % slow) and slower still on a loaded machine (measured against a
// real grSim: 0.70–0.95 of real time, wandering); no quartz runs 0.5 % off.
// SenderClock's offset-and-drift line (drift clamped at 1000 ppm, a 2 s floor
// window) cannot follow that: on 30 s of a real grSim's stamps its converted
// times lagged the arrival by 244 ms (mean) / 500 ms (worst), with 11 false
// jumps. Fed the same (stamp, receive time) pairs, this fits the rate
// through 0.5 s bin minima over up to 30 s; beyond kEnter_ppm once the bins
// span kCheckSpan_s of our time it says simulated (hysteresis: it lets go
// below half of that), and SslVisionReceiver then takes the stamps at their
// receive time (the simulator runs on this machine or next to it). A step of
// the delay by more than kRestartStep_s between two packets is the
// simulator restarting; simulated stays as it was. Plain value type, no Qt.
class SimulationTime
{
public:
    static constexpr double kEnter_ppm = 5000.0;
    static constexpr double kCheckSpan_s = 1.5;
    static constexpr double kBin_s = 0.5;
    static constexpr double kFitSpan_s = 30.0;
    static constexpr double kRestartStep_s = 0.5;

    // One (sender stamp, our receive time) pair, seconds of each clock.
    void observe(double stamp_s, double received_s);

    bool simulated() const { return m_simulated; }
    bool checked() const { return m_checked; } // the rate has been fitted at least once
    // As SenderClock's drift: how much faster the sender's time runs than ours (ppm).
    double drift_ppm() const { return m_drift_ppm; }
    // Sender seconds per second of ours.
    double rate() const { return 1.0 / (1.0 - m_drift_ppm * 1e-6); }
    double offset_s() const { return -m_lastD_s; } // sender − ours, by the last packet
    std::uint64_t restarts() const { return m_restarts; }
    // A stamp near the last packet's, in our clock: by that packet's receive time.
    double toLocal(double stamp_s) const { return m_lastReceived_s - (m_lastStamp_s - stamp_s); }

    // A SenderClock status as SslVisionReceiver reports a simulated camera:
    // a drift beyond SenderClock's clamp can only come from here.
    static bool isSimulated(const SenderClock::Status &s);

private:
    struct Bin
    {
        double start_s;    // our time the bin began
        double stamp_s;    // its minimum-delay sample
        double d_s;        // received − stamp of that sample
        double received_s;
    };
    void refit();

    std::deque<Bin> m_bins;
    bool m_any = false;
    bool m_simulated = false;
    bool m_checked = false;
    double m_stampRef_s = 0.0; // x origin of the fit (precision with Unix-sized stamps)
    double m_lastD_s = 0.0;
    double m_lastStamp_s = 0.0;
    double m_lastReceived_s = 0.0;
    double m_drift_ppm = 0.0;
    std::uint64_t m_restarts = 0;
};

} // namespace ssl::net
