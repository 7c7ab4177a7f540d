#include "loop/WheelTestService.h"

#include "net/StationRadioFrames.h"

#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"
#include "firmware/protocol/Telemetry.h"

#include <QLoggingCategory>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcWheel, "ssl.wheel")

namespace ssl::loop {

namespace {
constexpr double kDeciHzPerHz = 10.0;
constexpr double kMaxSetpoint_hz = fw::kStepTestMaxSetpointDeciHz / kDeciHzPerHz;
// Gains travel as millionths in an i32 (protocol/SetGains.h).
constexpr double kMaxGain = 2000.0;
// A rejection is read from this many reports after the send (the flag of a
// report sent before the SetGains arrived belongs to an older verdict).
constexpr std::uint64_t kReportsForRejection = 3;

fw::RobotAddress addressOf(RobotId robot)
{
    return {robot.team == Team::Yellow ? fw::TeamColor::Yellow : fw::TeamColor::Blue,
            static_cast<std::uint8_t>(robot.id)};
}

bool reporting(const net::RadioLinkBook &radio, RobotId robot)
{
    const net::RadioLinkBook::Page *page = radio.page(robot);
    return page && page->telemetry;
}
} // namespace

QString stepStateName(WheelStepStatus::State state)
{
    switch (state) {
    case WheelStepStatus::State::Idle: return QStringLiteral("idle");
    case WheelStepStatus::State::Running: return QStringLiteral("running");
    case WheelStepStatus::State::Done: return QStringLiteral("done");
    case WheelStepStatus::State::Aborted: return QStringLiteral("aborted");
    case WheelStepStatus::State::Failed: return QStringLiteral("failed");
    }
    return {};
}

QString verdictName(GainsVerdict::State state)
{
    switch (state) {
    case GainsVerdict::State::Pending: return QStringLiteral("pending");
    case GainsVerdict::State::Accepted: return QStringLiteral("accepted");
    case GainsVerdict::State::Rejected: return QStringLiteral("rejected");
    case GainsVerdict::State::NoAnswer: return QStringLiteral("no answer");
    }
    return {};
}

WheelTestService::WheelTestService(std::uint16_t firstSequence) : m_nextSequence(firstSequence ? firstSequence : 1) {}

std::uint16_t WheelTestService::takeSequence()
{
    const std::uint16_t s = m_nextSequence++;
    if (m_nextSequence == 0)
        m_nextSequence = 1; // 0 is the firmware's "boot gains" in gains_sequence
    return s;
}

QString WheelTestService::refuse(const QString &why)
{
    m_report.refusal = why;
    changed();
    qCWarning(lcWheel).noquote() << why;
    return why;
}

QString WheelTestService::start(const WheelStepRequest &r, ServiceLink *link, const net::RadioLinkBook &radio,
                                double now_s)
{
    if (!link)
        return refuse(QStringLiteral("step test: this sink cannot reach the robots' firmware "
                                     "(use the simulator, radio:PORT or the field emulator)"));
    if (stepRunning())
        return refuse(QStringLiteral("step test: one is running on %1 wheel %2")
                          .arg(robotIdName(m_report.step.robot))
                          .arg(m_report.step.wheel));
    if (r.wheel < 0 || r.wheel > 3)
        return refuse(QStringLiteral("step test: wheel %1 out of range 0–3").arg(r.wheel));
    if (r.setpoint_hz) {
        if (!std::isfinite(*r.setpoint_hz) || *r.setpoint_hz == 0.0 || std::abs(*r.setpoint_hz) > kMaxSetpoint_hz)
            return refuse(QStringLiteral("step test: setpoint %1 Hz out of range (0, ±%2]")
                              .arg(*r.setpoint_hz)
                              .arg(kMaxSetpoint_hz));
    } else if (r.dutySteps == 0 || std::abs(r.dutySteps) > fw::kPwmMaxDutySteps) {
        return refuse(QStringLiteral("step test: duty %1 out of range ±1…±%2 steps").arg(r.dutySteps).arg(fw::kPwmMaxDutySteps));
    }
    const double samplesD = std::round(r.duration_s / kSamplePeriod_s);
    if (!std::isfinite(samplesD) || samplesD < 1 || samplesD > fw::kStepTestMaxSamples)
        return refuse(QStringLiteral("step test: duration %1 s out of range 0.001–%2 s")
                          .arg(r.duration_s)
                          .arg(fw::kStepTestMaxSamples * kSamplePeriod_s));
    if (!r.robotLifted)
        return refuse(QStringLiteral("step test: confirm that %1 is lifted (its wheels off the ground)").arg(robotIdName(r.robot)));
    if (!reporting(radio, r.robot))
        return refuse(QStringLiteral("step test: %1 does not report (no telemetry from it)").arg(robotIdName(r.robot)));
    // A step starts from rest (the fit assumes it; a turning wheel would not show the motor).
    const std::int16_t turning = radio.page(r.robot)->telemetry->report.wheelSpeedDeciHz[r.wheel];
    if (turning != 0)
        return refuse(QStringLiteral("step test: %1 wheel %2 still turns (%3 Hz); a step starts from rest")
                          .arg(robotIdName(r.robot))
                          .arg(r.wheel)
                          .arg(turning / kDeciHzPerHz));

    fw::StepTestRequest m;
    m.address = addressOf(r.robot);
    m.sequence = takeSequence();
    m.wheel = static_cast<std::uint8_t>(r.wheel);
    m.sampleCount = static_cast<std::uint16_t>(samplesD);
    if (r.setpoint_hz) {
        m.mode = fw::StepTestMode::ClosedLoop;
        m.setpointDeciHz = static_cast<std::int16_t>(std::lround(*r.setpoint_hz * kDeciHzPerHz));
    } else {
        m.dutySteps = static_cast<std::int16_t>(r.dutySteps);
    }
    m_request = net::StationRadioFrames::envelope(m);
    if (!link->sendServiceMessage(r.robot, m_request))
        return refuse(QStringLiteral("step test: the radio could not send the request (port closed or busy)"));

    WheelStepStatus s;
    s.state = WheelStepStatus::State::Running;
    s.robot = r.robot;
    s.wheel = r.wheel;
    s.dutySteps = r.setpoint_hz ? 0 : r.dutySteps;
    s.setpoint_hz = r.setpoint_hz;
    s.sequence = m.sequence;
    s.totalSamples = m.sampleCount;
    s.startedAt_s = now_s;
    s.message = QStringLiteral("step test on %1 wheel %2: requested").arg(robotIdName(r.robot)).arg(r.wheel);
    m_report.step = s;
    m_report.refusal.clear();
    m_samples.assign(m.sampleCount, std::nullopt);
    m_retries = 0;
    m_deadline_s = now_s + m.sampleCount * kSamplePeriod_s + kAnswerMargin_s;
    changed();
    qCInfo(lcWheel).noquote() << s.message << (r.setpoint_hz ? QStringLiteral("closed loop %1 Hz").arg(*r.setpoint_hz)
                                                             : QStringLiteral("duty %1").arg(r.dutySteps));
    return {};
}

QString WheelTestService::start(const WheelGainsRequest &r, ServiceLink *link, const net::RadioLinkBook &radio,
                                double now_s)
{
    if (!link)
        return refuse(QStringLiteral("gains: this sink cannot reach the robots' firmware "
                                     "(use the simulator, radio:PORT or the field emulator)"));
    if (!std::isfinite(r.kpDis) || !std::isfinite(r.kdDis) || std::abs(r.kpDis) > kMaxGain || std::abs(r.kdDis) > kMaxGain)
        return refuse(QStringLiteral("gains: Kp_dis %1, Kd_dis %2 not representable (|gain| ≤ %3)")
                          .arg(r.kpDis)
                          .arg(r.kdDis)
                          .arg(kMaxGain));
    std::vector<RobotId> robots = r.robots.empty() ? radio.reporting() : r.robots;
    if (robots.empty())
        return refuse(QStringLiteral("gains: no robot reports (no telemetry)"));
    for (RobotId id : robots)
        if (!reporting(radio, id))
            return refuse(QStringLiteral("gains: %1 does not report (no telemetry from it)").arg(robotIdName(id)));
    WheelGainsStatus g;
    g.kpDis = r.kpDis;
    g.kdDis = r.kdDis;
    for (RobotId id : robots) {
        GainsVerdict v;
        v.robot = id;
        v.sequence = takeSequence();
        sendGains(v, r.kpDis, r.kdDis, link, radio, now_s);
        g.robots.push_back(v);
    }
    m_report.gains = g;
    m_report.refusal.clear();
    changed();
    return {};
}

void WheelTestService::sendGains(GainsVerdict &v, double kpDis, double kdDis, ServiceLink *link,
                                 const net::RadioLinkBook &radio, double now_s)
{
    fw::SetGains m;
    m.address = addressOf(v.robot);
    m.sequence = v.sequence;
    m.kpDisMicro = static_cast<std::int32_t>(std::lround(kpDis * fw::kGainMicroScale));
    m.kdDisMicro = static_cast<std::int32_t>(std::lround(kdDis * fw::kGainMicroScale));
    const net::RadioLinkBook::Page *page = radio.page(v.robot);
    v.reportsAtSend = page ? page->received : 0;
    v.sentAt_s = now_s;
    ++v.attempts;
    if (!link->sendServiceMessage(v.robot, net::StationRadioFrames::envelope(m)))
        qCWarning(lcWheel).noquote() << "gains for" << robotIdName(v.robot) << ": the radio could not send them now";
}

std::optional<RobotId> WheelTestService::abort(const QString &why)
{
    if (!stepRunning())
        return std::nullopt;
    m_report.step.state = WheelStepStatus::State::Aborted;
    m_report.step.message = QStringLiteral("step test on %1 wheel %2 aborted: %3")
                                .arg(robotIdName(m_report.step.robot))
                                .arg(m_report.step.wheel)
                                .arg(why);
    changed();
    qCInfo(lcWheel).noquote() << m_report.step.message;
    return m_report.step.robot;
}

void WheelTestService::absorb(const ReceivedStepChunk &c)
{
    WheelStepStatus &s = m_report.step;
    if (c.robot != s.robot || c.chunk.sequence != s.sequence)
        return; // another robot's, or an earlier test's
    ++s.chunksReceived;
    for (int i = 0; i < c.chunk.count; ++i) {
        const size_t index = static_cast<size_t>(c.chunk.firstSample) + static_cast<size_t>(i);
        if (index >= m_samples.size())
            break;
        if (!m_samples[index])
            ++s.receivedSamples;
        m_samples[index] = c.chunk.hallDeciHz[i];
    }
    s.samples = {};
    s.samples.reserve(static_cast<size_t>(s.receivedSamples));
    for (size_t i = 0; i < m_samples.size(); ++i)
        if (m_samples[i])
            s.samples.append(static_cast<double>(i) * kSamplePeriod_s, *m_samples[i] / kDeciHzPerHz);
    s.message = QStringLiteral("step test on %1 wheel %2: %3 of %4 samples")
                    .arg(robotIdName(s.robot))
                    .arg(s.wheel)
                    .arg(s.receivedSamples)
                    .arg(s.totalSamples);
}

void WheelTestService::retry(ServiceLink *link, double now_s)
{
    WheelStepStatus &s = m_report.step;
    if (m_retries >= kMaxRetries) {
        s.state = WheelStepStatus::State::Failed;
        s.message = s.chunksReceived == 0
                        ? QStringLiteral("step test on %1: no answer after %2 requests").arg(robotIdName(s.robot)).arg(m_retries + 1)
                        : QStringLiteral("step test on %1: %2 of %3 samples missing after %4 retries")
                              .arg(robotIdName(s.robot))
                              .arg(s.totalSamples - s.receivedSamples)
                              .arg(s.totalSamples)
                              .arg(m_retries);
        qCWarning(lcWheel).noquote() << s.message;
        return;
    }
    ++m_retries;
    m_deadline_s = now_s + kRetryInterval_s;
    if (s.chunksReceived == 0) {
        // Request or every answer lost: the very request again (the robot
        // runs it, or resends what it took if it ran it already).
        link->sendServiceMessage(s.robot, m_request);
        ++s.requestRepeats;
        qCInfo(lcWheel).noquote() << "step test: no answer, request repeated";
        return;
    }
    for (size_t i = 0; i < m_samples.size();) {
        if (m_samples[i]) {
            ++i;
            continue;
        }
        size_t end = i;
        while (end < m_samples.size() && !m_samples[end])
            ++end;
        fw::StepTestResend m;
        m.address = addressOf(s.robot);
        m.sequence = s.sequence;
        m.firstSample = static_cast<std::uint16_t>(i);
        m.count = static_cast<std::uint16_t>(end - i);
        link->sendServiceMessage(s.robot, net::StationRadioFrames::envelope(m));
        ++s.resendRequests;
        qCInfo(lcWheel).noquote() << "step test: samples" << i << "to" << end - 1 << "lost, asked again";
        i = end;
    }
}

void WheelTestService::finishStep()
{
    WheelStepStatus &s = m_report.step;
    s.state = WheelStepStatus::State::Done;
    s.message = QStringLiteral("step test on %1 wheel %2: %3 samples").arg(robotIdName(s.robot)).arg(s.wheel).arg(s.totalSamples);
    if (!s.closedLoop()) {
        s.fit = lti::StepIdentification::fitLeastSquares(lti::StepIdentification::centreHallPeriods(s.samples), s.dutySteps);
        s.fit63 = lti::StepIdentification::fitSixtyThreePercent(s.samples, s.dutySteps);
        if (s.fit->model)
            s.message += QStringLiteral(", fit K = %1 Hz/step, τ = %2 ms, delay = %3 ms")
                             .arg(s.fit->model->gain, 0, 'f', 4)
                             .arg(s.fit->model->tau_s * 1e3, 0, 'f', 1)
                             .arg(s.fit->model->delay_s * 1e3, 0, 'f', 1);
        else
            s.message += QStringLiteral(", no fit: ") + s.fit->error;
    }
    qCInfo(lcWheel).noquote() << s.message;
}

bool WheelTestService::poll(ServiceLink *link, const net::RadioLinkBook &radio, double now_s)
{
    const std::uint64_t before = m_report.revision;
    if (link) {
        for (const ReceivedStepChunk &c : link->takeStepChunks())
            if (stepRunning()) {
                const int samplesBefore = m_report.step.receivedSamples;
                absorb(c);
                if (m_report.step.receivedSamples > samplesBefore) {
                    // Progress: the retries start over, and the robot gets
                    // the time for what is still in flight (a slow link, an
                    // emulated robot on a loaded machine).
                    m_retries = 0;
                    m_deadline_s = std::max(m_deadline_s, now_s + kAnswerMargin_s);
                }
                changed();
            }
    }
    if (stepRunning()) {
        if (m_report.step.receivedSamples == m_report.step.totalSamples) {
            finishStep();
            changed();
        } else if (now_s >= m_deadline_s && link) {
            retry(link, now_s);
            changed();
        }
    }
    if (m_report.gains) {
        for (GainsVerdict &v : m_report.gains->robots) {
            if (v.state != GainsVerdict::State::Pending)
                continue;
            const net::RadioLinkBook::Page *page = radio.page(v.robot);
            const bool fresh = page && page->telemetry && page->received > v.reportsAtSend;
            if (fresh) {
                const fw::Telemetry &t = page->telemetry->report;
                v.reportedSequence = t.gainsSequence;
                if (t.gainsSequence == v.sequence) {
                    v.state = GainsVerdict::State::Accepted;
                } else if ((t.status & fw::kStatusGainsRejected) &&
                           page->received >= v.reportsAtSend + kReportsForRejection) {
                    v.state = GainsVerdict::State::Rejected;
                }
            }
            if (v.state == GainsVerdict::State::Pending && now_s >= v.sentAt_s + kGainsRetry_s) {
                if (v.attempts < kGainsAttempts && link)
                    sendGains(v, m_report.gains->kpDis, m_report.gains->kdDis, link, radio, now_s);
                else
                    v.state = GainsVerdict::State::NoAnswer;
            }
            if (v.state != GainsVerdict::State::Pending) {
                qCInfo(lcWheel).noquote() << "gains" << v.sequence << "for" << robotIdName(v.robot) << verdictName(v.state)
                                          << "(robot reports gains_sequence" << v.reportedSequence << ")";
                changed();
            }
        }
    }
    return m_report.revision != before;
}

} // namespace ssl::loop
