#include "net/RadioLinkBook.h"

#include <algorithm>

namespace ssl::net {

namespace {
// Packet loss is measured over this window, once it holds enough commands.
constexpr double kLossWindow_s = 1.0;
constexpr std::uint64_t kMinCommandsForLoss = 10;
} // namespace

void RadioLinkBook::absorb(std::vector<RobotTelemetry> reports)
{
    for (RobotTelemetry &t : reports) {
        Entry &e = m_pages[t.robot];
        ++e.page.received;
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

} // namespace ssl::net
