#include "firmware/ports/host/WheelPlant.h"

#include "firmware/core/HallTransitionTable.h"

#include <math.h>

namespace ssl::fw {

namespace {
constexpr float kSectors = 6.0f;
constexpr float kLastBelowOne = 0.99999994f;
constexpr float kNudge = 1.0e-4f; // of a sector
}

WheelPlant::WheelPlant(const WheelPlantParams& params)
    : m_params(params)
{
    if (m_params.substepUs == 0) {
        m_params.substepUs = 1;
    }
    const float h = static_cast<float>(m_params.substepUs) * 1.0e-6f;
    m_actuatorDecay = expf(-h / m_params.actuatorTauS);
    m_motorDecay = expf(-h / m_params.motorTauS);
    startSegment();
}

void WheelPlant::startSegment()
{
    const float ta = m_params.actuatorTauS;
    const float tm = m_params.motorTauS;
    m_segU = static_cast<float>(m_appliedDuty) * m_params.actuatorGainVPerStep;
    m_segV0 = m_volts;
    m_segFInf = m_params.motorGainHzPerV * m_segU + m_params.loadHz;
    // particular solution of tau_m f' = K_m v + load - f for the e^{-t/ta} part of v
    m_segCa = m_params.motorGainHzPerV * (m_segV0 - m_segU) * ta / (ta - tm);
    m_segCm = m_hallHz - m_segFInf - m_segCa;
    m_segA = 1.0f;
    m_segM = 1.0f;
}

uint8_t WheelPlant::hallState() const { return kHallSequence[m_sector]; }

double WheelPlant::electricalRevolutions() const
{
    // net transitions, plus how far the phase is into the current sector
    const double inSector = static_cast<double>(m_phase) * 6.0 - static_cast<double>(m_sector);
    return (static_cast<double>(m_netSectors) + inSector) / 6.0;
}

uint16_t WheelPlant::captureAt(uint64_t us) const
{
    if (m_params.captureHz == 1000000u) {
        return static_cast<uint16_t>(us & 0xFFFFu); // 1 count per us: no 64-bit division on the MCU
    }
    return static_cast<uint16_t>((us * m_params.captureHz / 1000000u) & 0xFFFFu);
}

void WheelPlant::setDuty(int16_t dutySteps)
{
    int16_t duty = dutySteps;
    if (duty > 600) {
        duty = 600;
    } else if (duty < -600) {
        duty = -600;
    }
    const uint32_t delayUs = static_cast<uint32_t>(m_params.deadTimeS * 1.0e6f + 0.5f);
    if (delayUs == 0) {
        m_appliedDuty = duty;
        startSegment(); // also bounds how long one closed-form segment runs
        return;
    }
    if (m_delayCount == kDelayQueue) {
        // Full: apply the oldest now rather than lose the newest.
        m_appliedDuty = m_delay[m_delayHead].duty;
        m_delayHead = (m_delayHead + 1) % kDelayQueue;
        --m_delayCount;
        startSegment();
    }
    m_delay[(m_delayHead + m_delayCount) % kDelayQueue] = PendingDuty{m_timeUs + delayUs, duty};
    ++m_delayCount;
}

void WheelPlant::advance(uint32_t us)
{
    while (us > 0) {
        const uint32_t h = us < m_params.substepUs ? us : m_params.substepUs;
        // Dead time: duties whose time has come take effect at substep start.
        while (m_delayCount > 0 && m_delay[m_delayHead].atUs <= m_timeUs) {
            const int16_t duty = m_delay[m_delayHead].duty;
            m_delayHead = (m_delayHead + 1) % kDelayQueue;
            --m_delayCount;
            if (duty != m_appliedDuty) {
                m_appliedDuty = duty;
                startSegment();
            }
        }
        substep(h);
        us -= h;
    }
}

void WheelPlant::substep(uint32_t us)
{
    const float h = static_cast<float>(us) * 1.0e-6f;
    float aDecay = m_actuatorDecay;
    float mDecay = m_motorDecay;
    if (us != m_params.substepUs) {
        aDecay = expf(-h / m_params.actuatorTauS);
        mDecay = expf(-h / m_params.motorTauS);
    }
    m_segA *= aDecay;
    m_segM *= mDecay;
    if (m_segA < 1.0e-30f) {
        m_segA = 0.0f; // fully decayed; keeps the product out of denormals
    }
    const float f0 = m_hallHz;
    const float f1 = m_segFInf + m_segCm * m_segM + m_segCa * m_segA;
    m_volts = m_segU + (m_segV0 - m_segU) * m_segA;
    m_hallHz = f1;

    // Electrical angle and Hall transitions.
    const float dPhase = 0.5f * (f0 + f1) * h; // electrical revolutions this substep
    // Sector index = floor(6 x phase); each change of it is one Hall transition.
    const float startSectors = m_phase * kSectors;
    const float endSectors = (m_phase + dPhase) * kSectors;
    const int s0 = static_cast<int>(floorf(startSectors));
    const int s1 = static_cast<int>(floorf(endSectors));
    const float span = endSectors - startSectors;
    for (int k = s0 + 1; k <= s1; ++k) { // forward crossings of boundary k
        const float frac = (static_cast<float>(k) - startSectors) / span;
        m_sector = (m_sector + 1) % 6;
        ++m_netSectors;
        pushEdge(kHallSequence[m_sector], m_timeUs + static_cast<uint32_t>(frac * static_cast<float>(us) + 0.5f));
    }
    for (int k = s0; k > s1; --k) { // backward crossings of boundary k
        const float frac = (static_cast<float>(k) - startSectors) / span;
        m_sector = (m_sector + 5) % 6;
        --m_netSectors;
        pushEdge(kHallSequence[m_sector], m_timeUs + static_cast<uint32_t>(frac * static_cast<float>(us) + 0.5f));
    }
    float phase = m_phase + dPhase;
    phase -= floorf(phase);
    if (phase >= 1.0f) {
        phase = kLastBelowOne; // -tiny + 1 can round up to 1
    }
    // Rounding right at a boundary must not put the phase into a different
    // sector than the transitions reported: nudge it inside m_sector.
    int got = static_cast<int>(phase * kSectors);
    got = got > 5 ? 5 : got;
    if (got != m_sector) {
        phase = got == (m_sector + 1) % 6 ? (static_cast<float>(m_sector + 1) - kNudge) / kSectors
                                          : (static_cast<float>(m_sector) + kNudge) / kSectors;
    }
    m_phase = phase;
    m_timeUs += us;
}

void WheelPlant::pushEdge(uint8_t state, uint64_t atUs)
{
    ++m_totalEdges;
    if (m_edgeCount == kEdgeQueue) {
        ++m_edgeOverflows;
        return;
    }
    hal::HallEdge& e = m_edges[(m_edgeHead + m_edgeCount) % kEdgeQueue];
    e.state = state;
    e.captureCount = captureAt(atUs);
    ++m_edgeCount;
}

size_t WheelPlant::drainEdges(hal::HallEdge* out, size_t max)
{
    size_t n = 0;
    while (n < max && m_edgeCount > 0) {
        out[n++] = m_edges[m_edgeHead];
        m_edgeHead = (m_edgeHead + 1) % kEdgeQueue;
        --m_edgeCount;
    }
    return n;
}

} // namespace ssl::fw
