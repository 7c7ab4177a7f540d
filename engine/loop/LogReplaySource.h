#pragma once

#include "core/DetectionSource.h"
#include "net/LogPlayer.h"

#include <QElapsedTimer>

#include <cstdint>
#include <memory>
#include <utility>

namespace ssl::loop {

// A match log as the engine's source, with the engine advancing the player:
// every takeDetections() moves the player by the wall time since the previous
// call (× its speed) when it plays. The engine's clock is then time() — the
// player's position — so the tracker runs on log time (the player stamps
// replayed frames in player seconds). Pausing, stepping and seeking go to
// the player from the GUI's log player dock (it is thread-safe).
class LogReplaySource : public DetectionSource
{
public:
    explicit LogReplaySource(std::shared_ptr<net::LogPlayer> player);

    QString sourceName() const override { return m_player->sourceName(); }
    std::vector<DetectionFrame> takeDetections() override;
    // A seek or step back (the log player dock) since the last frames.
    bool takeTimeJump() override { return std::exchange(m_jumped, false); }
    double time() const { return m_player->position_s(); }
    net::LogPlayer &player() { return *m_player; }
    const std::shared_ptr<net::LogPlayer> &playerPtr() const { return m_player; }

private:
    std::shared_ptr<net::LogPlayer> m_player;
    QElapsedTimer m_wall;
    std::uint64_t m_seen = 0; // the player's discontinuities() at the last take
    bool m_jumped = false;
};

} // namespace ssl::loop
