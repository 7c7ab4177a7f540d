#pragma once

namespace ssl {

// What every robot may do: HALT — stop now (motors off by the halt flag);
// STOP — at most 1.5 m/s and 0.5 m from the ball (SSL rules); Running — play.
enum class GameMode { Running, Stopped, Halted };

} // namespace ssl
