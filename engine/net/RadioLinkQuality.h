#pragma once

#include "core/Team.h"

#include <cstdint>

namespace ssl::net {

// How well the radio reaches one robot, from its telemetry. Loss estimates
// compare what the firmware reports with what should have happened:
//  - command loss: the firmware's count of good frames (rx_frames_ok) against
//    how far the sequence of the last valid command advanced, both between
//    two telemetry reports;
//  - telemetry loss: reports received against uptime / telemetry period.
struct RadioLinkQuality
{
    RobotId robot;
    double lastSeen_s = -1.0;         // station clock; < 0: never
    std::uint64_t reports = 0;        // telemetry reports received
    std::uint64_t reportsExpected = 0;
    std::uint64_t commandsSent = 0;   // by this station, to this robot
    std::uint64_t commandsCounted = 0;   // sequence advance seen in telemetry
    std::uint64_t commandsDelivered = 0; // rx_frames_ok advance over the same reports

    double telemetryLoss() const
    {
        return reportsExpected == 0 ? 0.0 : 1.0 - static_cast<double>(reports) / static_cast<double>(reportsExpected);
    }
    double commandLoss() const
    {
        if (commandsCounted == 0)
            return 0.0;
        const double l = 1.0 - static_cast<double>(commandsDelivered) / static_cast<double>(commandsCounted);
        return l < 0.0 ? 0.0 : l;
    }
    double age_s(double now_s) const { return lastSeen_s < 0.0 ? -1.0 : now_s - lastSeen_s; }
};

} // namespace ssl::net
