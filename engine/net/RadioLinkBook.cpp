#include "net/RadioLinkBook.h"

#include <algorithm>
#include <cmath>

namespace ssl::net {

namespace {
// Packet loss is measured over this window, once it holds enough commands.
constexpr double kLossWindow_s = 1.0;
constexpr std::uint64_t kMinCommandsForLoss = 10;
} // namespace

void RadioLinkBook::countSent(RobotId robot)
{
    Entry &e = m_pages[robot];
    ++e.page.sent;
    e.page.quality.robot = robot;
    ++e.page.quality.commandsSent;
}

void RadioLinkBook::accountQuality(Entry &e, const RobotTelemetry &t) const
{
    RadioLinkQuality &q = e.page.quality;
    q.robot = t.robot;
    q.lastSeen_s = t.receivedAt_s;
    ++q.reports;
    const std::uint32_t uptime = t.report.uptimeMs;
    if (e.havePrevious && uptime > e.uptimeMs) {
        const double periodMs = std::max(1.0, m_period_s * 1000.0);
        const auto expected =
            static_cast<std::uint64_t>(std::max(1L, std::lround((uptime - e.uptimeMs) / periodMs)));
        q.reportsExpected += expected;
        const std::uint16_t dSeq = static_cast<std::uint16_t>(t.report.lastSequence - e.lastSequence);
        const std::uint16_t dOk = static_cast<std::uint16_t>(t.report.rxFramesOk - e.lastRxOk.value_or(0));
        q.commandsCounted += dSeq;
        q.commandsDelivered += std::min(dOk, dSeq);
    } else {
        // First report, or the firmware restarted (uptime went back): new baseline.
        ++q.reportsExpected;
    }
    e.havePrevious = true;
    e.uptimeMs = uptime;
    e.lastSequence = t.report.lastSequence;
}

void RadioLinkBook::absorb(std::vector<RobotTelemetry> reports)
{
    for (RobotTelemetry &t : reports) {
        Entry &e = m_pages[t.robot];
        ++e.page.received;
        accountQuality(e, t);
        if (e.lastRxOk)
            e.rxOk += static_cast<std::uint16_t>(t.report.rxFramesOk - *e.lastRxOk);
        e.lastRxOk = t.report.rxFramesOk;
        e.window.emplace_back(t.receivedAt_s, e.page.sent, e.rxOk);
        while (e.window.size() > 2 && std::get<0>(e.window.front()) < t.receivedAt_s - kLossWindow_s)
            e.window.pop_front();
        const auto &[t0, sent0, rx0] = e.window.front();
        const std::uint64_t sent = e.page.sent - sent0;
        if (sent >= kMinCommandsForLoss)
            e.page.loss = std::clamp(1.0 - static_cast<double>(e.rxOk - rx0) / static_cast<double>(sent), 0.0, 1.0);
        e.page.telemetry = std::move(t);
    }
}

const RadioLinkBook::Page *RadioLinkBook::page(RobotId robot) const
{
    const auto it = m_pages.find(robot);
    return it == m_pages.end() ? nullptr : &it->second.page;
}

std::vector<RobotId> RadioLinkBook::reporting() const
{
    std::vector<RobotId> ids;
    for (const auto &[id, e] : m_pages)
        if (e.page.telemetry)
            ids.push_back(id);
    return ids;
}

std::vector<RadioLinkQuality> RadioLinkBook::quality() const
{
    std::vector<RadioLinkQuality> out;
    for (const auto &[id, e] : m_pages)
        out.push_back(e.page.quality);
    return out;
}

} // namespace ssl::net
