#pragma once

#include "core/FieldGeometry.h"
#include "core/Team.h"
#include "sim/WorldTruth.h"

#include <random>
#include <vector>

namespace ssl::sim {

// Random test scenes for measuring vision on the synthetic camera: every
// call places the given robots at random, non-overlapping positions and
// random orientations inside the field's walls, and the ball (if any) at a
// random spot clear of the robots. Seeded: the same seed gives the same
// sequence of scenes.
class SyntheticScene
{
public:
    static constexpr double kMinRobotGap_m = 0.20;   // centre to centre (robots are 0.18 m wide)
    static constexpr double kBallClearance_m = 0.13; // ball centre to robot centre
    static constexpr double kWallMargin_m = 0.12;

    SyntheticScene(const FieldGeometry &field, std::vector<RobotId> robots, bool withBall, std::uint64_t seed);

    // 12 robots (blue 0–5 and yellow 0–5 with spread ids) + ball: the bench scene.
    static std::vector<RobotId> twelveRobots();

    WorldTruth next(double time_s = 0.0);

private:
    FieldGeometry m_field;
    std::vector<RobotId> m_robots;
    bool m_ball;
    std::mt19937_64 m_rng;
};

} // namespace ssl::sim
