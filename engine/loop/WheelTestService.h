#pragma once

#include "core/ServiceLink.h"
#include "loop/WheelTestReport.h"
#include "loop/WheelTestRequest.h"
#include "net/RadioLinkBook.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace ssl::loop {

// The station's side of the wheel workflow of thesis ch. 3, on the engine
// thread: runs step tests (StepTestRequest → StepTestChunks, lost chunks
// asked for again with StepTestResend, the request repeated when nothing
// answers), fits the open-loop response at once (FOPDT least squares and the
// 63 % rule), and sends SetGains to one robot or all, judging each robot's
// answer from its telemetry (gains_sequence echoed: accepted; the
// kStatusGainsRejected flag: rejected). Time is the engine's clock, so on
// the simulator everything runs on virtual time.
//
// The engine feeds it every cycle (poll) with the sink's service side and
// the radio books; the robot's firmware does the real-time part and its
// failsafe and HALT still apply (a halt flag aborts the test on board).
class WheelTestService
{
public:
    static constexpr double kSamplePeriod_s = 0.001;   // fw::kStepTestSamplePeriodMs
    // After the last sample is due, wait this long for the chunks in flight.
    static constexpr double kAnswerMargin_s = 0.15;
    // Then ask again for what is missing, this often, this many times.
    static constexpr double kRetryInterval_s = 0.25;
    static constexpr int kMaxRetries = 6;
    // A SetGains verdict comes from a report received this long after the send
    // (a few telemetry periods plus the radio's latency both ways) …
    static constexpr double kVerdictDelay_s = 0.06;
    // … else it is sent again, this many times in all.
    static constexpr double kGainsRetry_s = 0.3;
    static constexpr int kGainsAttempts = 3;

    // First sequence number; real robots keep their last test across a
    // station restart, so the engine seeds it (WheelTestService(seed)).
    explicit WheelTestService(std::uint16_t firstSequence = 1);

    // Starts a step test or a gains round. Empty: started; else why not
    // (also in report().refusal). reporting: robots whose telemetry arrives.
    QString start(const WheelStepRequest &request, ServiceLink *link, const net::RadioLinkBook &radio,
                  double now_s);
    QString start(const WheelGainsRequest &request, ServiceLink *link, const net::RadioLinkBook &radio,
                  double now_s);
    // A request the engine refuses before it gets here (e.g. while halted).
    QString refuse(const QString &why);
    // HALT (or the operator's abort): the running test is over; the caller
    // stops the wheel (a halt command). Returns the robot under test, if any.
    std::optional<RobotId> abort(const QString &why);

    // Once per engine cycle: takes the chunks, retries, judges the gains.
    // True when the report changed.
    bool poll(ServiceLink *link, const net::RadioLinkBook &radio, double now_s);

    const WheelTestReport &report() const { return m_report; }
    bool stepRunning() const { return m_report.step.state == WheelStepStatus::State::Running; }
    // Gains sent by this service per robot (what the per-robot files keep).
    std::uint16_t nextGainsSequence() const { return m_nextSequence; }

private:
    void absorb(const ReceivedStepChunk &chunk);
    void retry(ServiceLink *link, double now_s);
    void finishStep();
    void sendGains(GainsVerdict &v, double kpDis, double kdDis, ServiceLink *link, const net::RadioLinkBook &radio,
                   double now_s);
    std::uint16_t takeSequence();
    void changed() { ++m_report.revision; }

    WheelTestReport m_report;
    std::uint16_t m_nextSequence;
    std::vector<std::optional<std::int16_t>> m_samples; // deci-Hz by index
    std::vector<std::uint8_t> m_request;                // the step request's envelope, for repeats
    double m_deadline_s = 0.0;  // next time to look for missing samples
    int m_retries = 0;
};

} // namespace ssl::loop
