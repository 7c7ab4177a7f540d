#include "vision/ExposureControl.h"

#include <algorithm>
#include <cmath>

namespace ssl::vision {

ExposureControl::ExposureControl(double minExposure, double maxExposure)
    : m_min(std::min(minExposure, maxExposure)), m_max(std::max(minExposure, maxExposure))
{
    m_status.exposure = std::clamp(1.0, m_min, m_max);
}

void ExposureControl::reset()
{
    m_status.referenceCarpetY = 0.0;
    m_status.referencePeak = 0.0;
    m_status.referenceBgr = {{0.0, 0.0, 0.0}};
    m_status.target = m_status.exposure;
}

void ExposureControl::setBalanceUnsupported(const QString &why)
{
    m_status.balanceSupported = false;
    m_status.balanceMessage = why;
}

void ExposureControl::setUnsupported(const QString &why)
{
    m_status.supported = false;
    m_status.message = why;
}

void ExposureControl::updateBalance(const Measure &m)
{
    ExposureStatus &st = m_status;
    const auto &ref = st.referenceBgr, &now = m.carpetBgr;
    if (!st.balanceSupported || !(ref[0] > 0.0 && ref[1] > 0.0 && ref[2] > 0.0)
        || !(now[0] > 0.0 && now[1] > 0.0 && now[2] > 0.0))
        return;
    bool moved = false;
    for (std::size_t k = 0; k < 2; ++k) {
        const std::size_t ch = k == 0 ? 0 : 2; // blue, red (BGR order) against green
        // The gain that would have given this frame's carpet the reference's channel ratio.
        const double target = m.balance[k] * (ref[ch] / ref[1]) / (now[ch] / now[1]);
        const double error = std::log(target / st.balance[k]);
        if (std::abs(error) < kDeadband)
            continue;
        const double next = std::clamp(st.balance[k] * std::exp(std::clamp(kSmoothing * error, -kMaxStep, kMaxStep)),
                                       1.0 / kMaxBalance, kMaxBalance);
        if (next != st.balance[k])
            st.balance[k] = next, moved = true;
    }
    st.balanceMoves += moved;
}

double ExposureControl::update(const Measure &m)
{
    ExposureStatus &st = m_status;
    ++st.updates;
    st.frameExposure = m.exposure;
    st.carpetY = m.carpetY;
    st.peak = m.peakDots >= kMinPeakDots ? m.peak : 0.0;
    if (m.carpetSamples < kMinCarpetSamples || !(m.carpetY > 0.0) || !(m.exposure > 0.0))
        return st.exposure;
    if (!(st.referenceCarpetY > 0.0)) {
        // The carpet as the thresholds were made to see it: the level it is kept at.
        st.referenceCarpetY = m.carpetY;
        st.referencePeak = st.peak;
        st.referenceBgr = m.carpetBgr;
        st.target = st.exposure;
        return st.exposure;
    }
    updateBalance(m);
    if (!(st.referencePeak > 0.0) && st.peak > 0.0) // the first frame with enough robots in view
        st.referencePeak = st.peak * st.referenceCarpetY / m.carpetY;
    if (!st.supported) // nothing the camera can do; keep measuring for the status line
        return st.exposure;
    // The exposure that would have shown the carpet at its reference in this frame's light.
    double target = m.exposure * st.referenceCarpetY / m.carpetY;
    bool headroom = false;
    // …unless the markers' brightest channel would then come closer to 255 than the
    // ceiling — or, where they were above it already when the thresholds were set
    // (what the classes were made from), brighter than then. A clipped reading (255)
    // understates the excess: the next step cuts further. Where they clipped already
    // then, a reading of 255 says nothing (the classes were made on clipped dots):
    // the carpet alone decides.
    const double ceiling = std::max(kPeakCeiling, st.referencePeak);
    if (st.peak > 0.0 && ceiling < kClipped) {
        const double peakLimit = m.exposure * ceiling / st.peak;
        if (peakLimit < target)
            target = peakLimit, headroom = true;
    }
    st.target = target;
    const double error = std::log(target / st.exposure);
    if (std::abs(error) < kDeadband)
        return st.exposure;
    const double step = std::clamp(kSmoothing * error, -kMaxStep, kMaxStep);
    const double wanted = st.exposure * std::exp(step);
    const double next = std::clamp(wanted, m_min, m_max);
    if (next != wanted)
        ++st.atLimit;
    if (next != st.exposure) {
        st.exposure = next;
        ++st.moves;
        st.headroomMoves += headroom;
    }
    return st.exposure;
}

} // namespace ssl::vision
