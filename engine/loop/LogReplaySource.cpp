#include "loop/LogReplaySource.h"

namespace ssl::loop {

LogReplaySource::LogReplaySource(std::shared_ptr<net::LogPlayer> player)
    : m_player(std::move(player))
    , m_seen(m_player->discontinuities())
{
}

std::vector<DetectionFrame> LogReplaySource::takeDetections()
{
    if (!m_wall.isValid()) {
        m_wall.start();
    } else {
        const double elapsed = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9;
        m_wall.restart();
        // A stall (debugger, suspended laptop) must not skip a match half.
        m_player->advance(std::min(elapsed, 0.1));
    }
    std::uint64_t discontinuities = 0;
    std::vector<DetectionFrame> frames = m_player->takeDetections(discontinuities);
    if (discontinuities != m_seen) {
        m_seen = discontinuities;
        m_jumped = true;
    }
    return frames;
}

} // namespace ssl::loop
