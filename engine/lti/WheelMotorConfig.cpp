#include "lti/WheelMotorConfig.h"

namespace ssl::lti {

TransferFunction WheelMotorConfig::plant() const
{
    const TransferFunction motor = TransferFunction::firstOrderLag(motorGain_HzPerV, motorTau_s);
    if (!includeActuator)
        return firstOrderPlant();
    return TransferFunction::firstOrderLag(actuatorGain_VPerStep, actuatorTau_s) * motor;
}

TransferFunction WheelMotorConfig::firstOrderPlant() const
{
    return TransferFunction::firstOrderLag(dcGain_HzPerStep(), motorTau_s);
}

bool WheelMotorConfig::samePlant(const WheelMotorConfig &o) const
{
    return actuatorGain_VPerStep == o.actuatorGain_VPerStep && actuatorTau_s == o.actuatorTau_s &&
           motorGain_HzPerV == o.motorGain_HzPerV && motorTau_s == o.motorTau_s &&
           responseDelay_s == o.responseDelay_s && includeActuator == o.includeActuator && ts_s == o.ts_s &&
           pwmSteps == o.pwmSteps;
}

bool WheelMotorConfig::operator==(const WheelMotorConfig &o) const
{
    return samePlant(o) && kp == o.kp && ki == o.ki && kpDis == o.kpDis && kdDis == o.kdDis;
}

} // namespace ssl::lti
