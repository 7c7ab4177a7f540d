#include "firmware/ports/host/SimulatedDrive.h"

namespace ssl::fw {

SimulatedDrive::SimulatedDrive(const WheelPlantParams& params)
    : m_wheels{WheelPlant(params), WheelPlant(params), WheelPlant(params), WheelPlant(params)}
{
}

void SimulatedDrive::advance(uint32_t us)
{
    for (WheelPlant& w : m_wheels) {
        w.advance(us);
    }
}

void SimulatedDrive::setWheelDuty(size_t wheel, int16_t dutySteps)
{
    if (wheel >= kWheels) {
        return;
    }
    m_commanded[wheel] = dutySteps;
    m_wheels[wheel].setDuty(dutySteps);
}

size_t SimulatedDrive::drainEdges(size_t wheel, hal::HallEdge* out, size_t max)
{
    if (wheel >= kWheels) {
        return 0;
    }
    const size_t n = m_wheels[wheel].drainEdges(out, max);
    if (m_forced[wheel] >= 0) {
        for (size_t i = 0; i < n; ++i) {
            out[i].state = static_cast<uint8_t>(m_forced[wheel]);
        }
    }
    return n;
}

uint8_t SimulatedDrive::hallState(size_t wheel) const
{
    if (wheel >= kWheels) {
        return 0;
    }
    return m_forced[wheel] >= 0 ? static_cast<uint8_t>(m_forced[wheel]) : m_wheels[wheel].hallState();
}

uint16_t SimulatedDrive::captureNow() const { return m_wheels[0].captureNow(); }

void SimulatedDrive::forceHallState(size_t wheel, uint8_t state)
{
    if (wheel < kWheels) {
        m_forced[wheel] = state > 7 ? -1 : static_cast<int16_t>(state);
    }
}

} // namespace ssl::fw
