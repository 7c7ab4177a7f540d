#pragma once

#include "core/Team.h"
#include "lti/StepIdentification.h"
#include "lti/TimeSeries.h"

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace ssl::loop {

// The step test in progress or last done (WheelTestService).
struct WheelStepStatus
{
    enum class State {
        Idle,      // none yet
        Running,   // requested, samples arriving
        Done,      // every sample received
        Aborted,   // HALT or the operator; the wheel was stopped
        Failed     // no answer, or samples still missing after the retries
    };
    State state = State::Idle;
    RobotId robot;
    int wheel = 0;
    int dutySteps = 0;                  // open loop
    std::optional<double> setpoint_hz;  // closed loop
    std::uint16_t sequence = 0;
    int totalSamples = 0;
    int receivedSamples = 0;
    int chunksReceived = 0;
    int resendRequests = 0;   // StepTestResend messages sent (lost chunks asked for again)
    int requestRepeats = 0;   // the request sent again (no answer at all)
    double startedAt_s = 0.0; // engine clock
    // Received samples in order of index (a gap is left out, not zero):
    // t = index × 1 ms after the step, value Hall Hz.
    lti::TimeSeries samples;
    // Open loop, when done: the FOPDT least-squares fit and the thesis's 63 % rule.
    std::optional<lti::StepFit> fit;
    std::optional<lti::StepFit> fit63;
    QString message; // what happened, for the status line

    bool closedLoop() const { return setpoint_hz.has_value(); }
    bool finished() const { return state == State::Done || state == State::Aborted || state == State::Failed; }
    double progress() const { return totalSamples > 0 ? double(receivedSamples) / totalSamples : 0.0; }
};

// What one robot answered to a SetGains.
struct GainsVerdict
{
    enum class State {
        Pending,  // waiting for its telemetry
        Accepted, // it reports the sequence in gains_sequence
        Rejected, // it flags kStatusGainsRejected (outside its Jury region)
        NoAnswer  // no report after the retries (or the link refused to send)
    };
    RobotId robot;
    State state = State::Pending;
    std::uint16_t sequence = 0;          // sent
    std::uint16_t reportedSequence = 0;  // the robot's gains_sequence in its latest report
    int attempts = 0;
    double sentAt_s = 0.0;           // engine clock, last attempt
    std::uint64_t reportsAtSend = 0; // the robot's reports received before the last attempt
};

struct WheelGainsStatus
{
    double kpDis = 0.0;
    double kdDis = 0.0;
    std::vector<GainsVerdict> robots;
    bool finished() const
    {
        for (const GainsVerdict &v : robots)
            if (v.state == GainsVerdict::State::Pending)
                return false;
        return true;
    }
};

struct WheelTestReport
{
    std::uint64_t revision = 0; // grows with every change
    WheelStepStatus step;
    std::optional<WheelGainsStatus> gains; // the last SetGains round
    QString refusal;                       // the last request refused, and why
};

using WheelTestReportPtr = std::shared_ptr<const WheelTestReport>;

QString stepStateName(WheelStepStatus::State state);
QString verdictName(GainsVerdict::State state);

} // namespace ssl::loop

Q_DECLARE_METATYPE(ssl::loop::WheelTestReportPtr)
