#pragma once

#include "vision/ExposureStatus.h"

#include <array>

namespace ssl::vision {

// The station's auto-exposure loop (issue 17, following daylight): ssl-vision
// sets the camera's exposure and gain by hand; a camera with a fixed exposure
// saturates when the hall gets brighter (the markers' dominant channel clips
// at 255 and no colour box can tell them apart any more) and drowns in noise
// when it gets darker. From the same confirmed measure the online colour
// update keeps (the carpet's median brightness over a lattice clear of every
// robot and ball, and the brightest channel of the identified robots' dots),
// it steers the camera's exposure — a factor on the exposure the camera had
// when the thresholds were set — so that the carpet stays at the brightness
// it had then, and the markers' brightest channel stays below kPeakCeiling
// (or, if it was above that when the thresholds were set, below what it was
// then: a camera whose markers clip at calibration was calibrated on that). The colour classes follow what is left with the online
// update.
//
// Every measurement names the exposure its frame was taken with, so the
// target (that exposure × reference / measured) does not depend on how late
// the camera applies a new value: the loop moves a fraction kSmoothing of the
// way toward the target (log scale, at most kMaxStep a step, nothing inside
// kDeadband) and, with a linear camera, never overshoots however late the
// frames reflect it. Within [minExposure, maxExposure] always.
//
// The hall's light also changes colour (daylight against the hall's lamps):
// the same loop steers the camera's white balance — its blue and red gains
// against green, as cameras set it — so the carpet's blue/green and red/green
// stay what they were when the thresholds were set (within ±kMaxBalance).
// Without it a colour cast pushes some robots' dominant channel into the clip
// and not others', and their colours drift apart where one box cannot follow.
class ExposureControl
{
public:
    static constexpr double kSmoothing = 0.5;  // of the way to the target per step
    static constexpr double kMaxStep = 0.1;    // |ln| per step (≈ ±10 %)
    static constexpr double kDeadband = 0.01;  // |ln(target / now)| below this: no change (noise)
    static constexpr double kPeakCeiling = 250.0; // levels: the dots' brightest channel (90 %) kept below
    static constexpr double kPeakQuantile = 0.9;
    static constexpr double kClipped = 254.0; // a peak this high is (nearly) clipped: no headroom to measure
    static constexpr int kMinCarpetSamples = 200;
    static constexpr int kMinPeakDots = 8;
    static constexpr double kDefaultMin = 0.25, kDefaultMax = 4.0; // of the exposure at calibration
    static constexpr double kMaxBalance = 1.25; // white balance gains within [1 / this, this]

    // One sampled frame, raw (before the brightness model): what the camera delivered.
    struct Measure
    {
        double carpetY = 0.0;  // median luma of the carpet lattice (levels)
        int carpetSamples = 0;
        double peak = 0.0;     // kPeakQuantile of the dots' brightest channel (levels)
        int peakDots = 0;
        double exposure = 1.0; // the exposure factor this frame was taken with
        std::array<double, 3> carpetBgr{{0.0, 0.0, 0.0}}; // the carpet's median per channel (levels)
        std::array<double, 2> balance{{1.0, 1.0}};        // blue and red gains this frame was taken with
    };

    explicit ExposureControl(double minExposure = kDefaultMin, double maxExposure = kDefaultMax);

    // New thresholds: the next measure becomes the reference (the exposure in use stays).
    void reset();
    // One step; returns the exposure factor to set for the next frames.
    double update(const Measure &m);
    // What to set now (1 before the first step).
    double exposure() const { return m_status.exposure; }
    // The camera could not take it (no exposure control): the loop stays where the frames are.
    void setUnsupported(const QString &why);
    // The camera cannot set its white balance: the exposure goes on alone.
    void setBalanceUnsupported(const QString &why);
    // Blue and red gains to set now ({1, 1} before the first step).
    const std::array<double, 2> &balance() const { return m_status.balance; }

    const ExposureStatus &status() const { return m_status; }
    ExposureStatus &status() { return m_status; }

private:
    void updateBalance(const Measure &m);

    double m_min, m_max;
    ExposureStatus m_status;
};

} // namespace ssl::vision
