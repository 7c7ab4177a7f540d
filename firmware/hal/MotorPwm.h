#pragma once
// PWM outputs of the four wheel motor drivers and the dribbler.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::hal {

class MotorPwm
{
public:
    static constexpr size_t kWheels = 4;
    // dutySteps in [-600, 600]: magnitude = PWM compare value out of 600
    // (thesis 3.2.1), sign = direction pin. The port clamps out-of-range values.
    virtual void setWheelDuty(size_t wheel, int16_t dutySteps) = 0;
    virtual void setDribblerDuty(int16_t dutySteps) = 0;

protected:
    ~MotorPwm() = default;
};

} // namespace ssl::fw::hal
