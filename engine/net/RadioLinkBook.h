#pragma once

#include "core/RobotTelemetry.h"
#include "core/Team.h"

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

namespace ssl::net {

// The radio link's books, one page per robot: commands sent, reports
// received, the latest report, and the packet loss over the last second —
// 1 − (frames the robot counted as received) / (commands we sent), from the
// robot's own good-frame counter.
class RadioLinkBook
{
public:
    struct Page
    {
        std::optional<RobotTelemetry> telemetry;
        std::uint64_t sent = 0;
        std::uint64_t received = 0;
        double loss = std::numeric_limits<double>::quiet_NaN(); // 0…1, NaN until measured
    };

    void countSent(RobotId robot) { ++m_pages[robot].page.sent; }
    void absorb(std::vector<RobotTelemetry> reports);
    void clear() { m_pages.clear(); }

    const Page *page(RobotId robot) const;
    // Robots that have reported at least once.
    std::vector<RobotId> reporting() const;

private:
    struct Entry
    {
        Page page;
        std::optional<std::uint16_t> lastRxOk;
        std::uint64_t rxOk = 0; // the robot's good-frame count, unwrapped
        // (time, sent, rxOk) at recent reports.
        std::deque<std::tuple<double, std::uint64_t, std::uint64_t>> window;
    };
    std::map<RobotId, Entry> m_pages;
};

} // namespace ssl::net
