#pragma once
// Four WheelPlants behind the firmware's MotorPwm and HallCapture HAL
// interfaces. Used by HostRobot on the host and, on-chip, by the QEMU port
// (which has no motors). Freestanding: no heap.
#include "firmware/hal/HallCapture.h"
#include "firmware/hal/MotorPwm.h"
#include "firmware/ports/host/WheelPlant.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

class SimulatedDrive final : public hal::MotorPwm, public hal::HallCapture
{
public:
    static constexpr size_t kWheels = hal::MotorPwm::kWheels;

    explicit SimulatedDrive(const WheelPlantParams& params = {});

    // Simulates all wheels for us microseconds.
    void advance(uint32_t us);

    // hal::MotorPwm
    void setWheelDuty(size_t wheel, int16_t dutySteps) override;
    void setDribblerDuty(int16_t dutySteps) override { m_dribblerDuty = dutySteps; }
    // hal::HallCapture
    size_t drainEdges(size_t wheel, hal::HallEdge* out, size_t max) override;
    uint8_t hallState(size_t wheel) const override;
    uint16_t captureNow() const override;

    WheelPlant& wheel(size_t i) { return m_wheels[i]; }
    const WheelPlant& wheel(size_t i) const { return m_wheels[i]; }
    int16_t commandedDuty(size_t i) const { return m_commanded[i]; }
    int16_t dribblerDuty() const { return m_dribblerDuty; }
    // Fault injection: the Hall lines of a wheel report this state instead.
    void forceHallState(size_t wheel, uint8_t state);

private:
    WheelPlant m_wheels[kWheels];
    int16_t m_commanded[kWheels] = {0, 0, 0, 0};
    int16_t m_dribblerDuty = 0;
    int16_t m_forced[kWheels] = {-1, -1, -1, -1};
};

} // namespace ssl::fw
