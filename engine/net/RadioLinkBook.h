#pragma once

#include "core/RobotTelemetry.h"
#include "core/Team.h"
#include "net/RadioLinkQuality.h"

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

namespace ssl::net {

// The radio link's books, one page per robot — the one place the station
// accounts for its radio, kept by the engine (for any sink) and by the XBee
// link (for its own port):
//  - commands sent, reports received, the latest report;
//  - packet loss over the last second: 1 − (frames the robot counted as
//    received) / (commands we sent), from the robot's good-frame counter;
//  - RadioLinkQuality since the start: command loss by the sequence the
//    firmware saw advance, telemetry loss against uptime / report period.
class RadioLinkBook
{
public:
    struct Page
    {
        std::optional<RobotTelemetry> telemetry;
        std::uint64_t sent = 0;
        std::uint64_t received = 0;
        double loss = std::numeric_limits<double>::quiet_NaN(); // 0…1, NaN until measured
        RadioLinkQuality quality;
    };

    // telemetryPeriod_s: the firmware's report period (FirmwareConfig::telemetryPeriodMs).
    explicit RadioLinkBook(double telemetryPeriod_s = kDefaultTelemetryPeriod_s) : m_period_s(telemetryPeriod_s) {}
    static constexpr double kDefaultTelemetryPeriod_s = 0.010;

    void countSent(RobotId robot);
    void absorb(std::vector<RobotTelemetry> reports);
    void clear() { m_pages.clear(); }

    const Page *page(RobotId robot) const;
    // Robots that have reported at least once.
    std::vector<RobotId> reporting() const;
    std::vector<RadioLinkQuality> quality() const;

private:
    struct Entry
    {
        Page page;
        std::optional<std::uint16_t> lastRxOk;
        std::uint64_t rxOk = 0; // the robot's good-frame count, unwrapped
        // (time, sent, rxOk) at recent reports.
        std::deque<std::tuple<double, std::uint64_t, std::uint64_t>> window;
        // For the sequence-based quality: the previous report.
        bool havePrevious = false;
        std::uint32_t uptimeMs = 0;
        std::uint16_t lastSequence = 0;
    };
    void accountQuality(Entry &e, const RobotTelemetry &t) const;

    double m_period_s;
    std::map<RobotId, Entry> m_pages;
};

} // namespace ssl::net
