#pragma once
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"

namespace ssl::fw {

// What RadioLink delivers: messages that passed framing, CRC and field checks.
class RadioLinkListener
{
public:
    virtual void onRadioCommand(const RadioCommand& command) = 0;
    virtual void onSetGains(const SetGains& gains) = 0;
    virtual void onStepTestRequest(const StepTestRequest& request) = 0;
    virtual void onStepTestResend(const StepTestResend& request) = 0;

protected:
    ~RadioLinkListener() = default;
};

} // namespace ssl::fw
