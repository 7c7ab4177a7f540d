#pragma once
// One wheel of thesis ch. 3 as a continuous-time model, stepped on the host
// (or on-chip in the QEMU port):
//
//   duty --[dead time]--> 0.02/(0.00025 s + 1) --V--> (+ load) 45/(0.0465 s + 1) --> f_hall
//
// i.e. G_act (eq. 3.20) and G_mot (eq. 3.22), DC gain 0.9 Hz per duty step
// (eq. 3.8). The electrical angle integrates f_hall; every sixth of an
// electrical period the three Hall lines change (kHallSequence), and each
// change is queued with the capture counter value at its interpolated
// instant, exactly as the MCU's input-capture unit would latch it.
// Freestanding: fixed-size queues, no heap.
#include "firmware/hal/HallCapture.h"
#include "firmware/ports/host/WheelPlantParams.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

class WheelPlant
{
public:
    static constexpr size_t kEdgeQueue = 64;
    static constexpr size_t kDelayQueue = 64;

    explicit WheelPlant(const WheelPlantParams& params = {});

    // Duty from now on (after the dead time) [duty steps, clamped to +-600].
    void setDuty(int16_t dutySteps);
    // Simulates us microseconds.
    void advance(uint32_t us);

    float hallHz() const { return m_hallHz; }        // true electrical frequency [Hz]
    float actuatorVolts() const { return m_volts; }  // motor voltage [V]
    int16_t appliedDuty() const { return m_appliedDuty; } // after the dead time
    uint8_t hallState() const;
    uint64_t timeUs() const { return m_timeUs; }
    uint16_t captureNow() const { return captureAt(m_timeUs); }
    // Net electrical revolutions since construction (signed).
    double electricalRevolutions() const;
    int64_t netTransitions() const { return m_netSectors; }

    size_t drainEdges(hal::HallEdge* out, size_t max);
    uint32_t edgesQueued() const { return m_edgeCount; }
    uint32_t edgeOverflows() const { return m_edgeOverflows; }
    uint64_t totalEdges() const { return m_totalEdges; }

    void setLoadHz(float loadHz)
    {
        m_params.loadHz = loadHz;
        startSegment();
    }
    const WheelPlantParams& params() const { return m_params; }

private:
    struct PendingDuty
    {
        uint64_t atUs;
        int16_t duty;
    };

    void substep(uint32_t us);
    void startSegment();
    void pushEdge(uint8_t state, uint64_t atUs);
    uint16_t captureAt(uint64_t us) const;

    WheelPlantParams m_params;
    float m_actuatorDecay = 0.0f; // exp(-h / tau_act) for the default substep
    float m_motorDecay = 0.0f;    // exp(-h / tau_m)
    // Closed-form solution since the input last changed ("segment"):
    //   v(t) = u + (v0 - u) a(t),  f(t) = fInf + cm m(t) + ca a(t),
    //   a(t) = exp(-t / tau_act), m(t) = exp(-t / tau_m).
    // Evaluating it from the segment start (instead of accumulating tiny
    // per-substep increments) keeps single-precision float exact enough to
    // converge to the true final value on the MCU too.
    float m_segU = 0.0f, m_segV0 = 0.0f, m_segFInf = 0.0f, m_segCm = 0.0f, m_segCa = 0.0f;
    float m_segA = 1.0f, m_segM = 1.0f;
    uint64_t m_timeUs = 0;
    int16_t m_appliedDuty = 0;
    float m_volts = 0.0f;
    float m_hallHz = 0.0f;
    float m_phase = 0.0f; // electrical angle within the period, [0, 1)
    int m_sector = 0;     // index into kHallSequence
    int64_t m_netSectors = 0; // forward minus backward Hall transitions

    PendingDuty m_delay[kDelayQueue] = {};
    size_t m_delayHead = 0;
    size_t m_delayCount = 0;

    hal::HallEdge m_edges[kEdgeQueue] = {};
    size_t m_edgeHead = 0;
    uint32_t m_edgeCount = 0;
    uint32_t m_edgeOverflows = 0;
    uint64_t m_totalEdges = 0;
};

} // namespace ssl::fw
