#include "sim/SyntheticScene.h"

#include <cmath>

namespace ssl::sim {

SyntheticScene::SyntheticScene(const FieldGeometry &field, std::vector<RobotId> robots, bool withBall,
                               std::uint64_t seed)
    : m_field(field), m_robots(std::move(robots)), m_ball(withBall), m_rng(seed)
{
}

std::vector<RobotId> SyntheticScene::twelveRobots()
{
    std::vector<RobotId> ids;
    const int blue[6] = {0, 3, 5, 8, 10, 15};
    const int yellow[6] = {1, 2, 6, 9, 12, 14};
    for (int i = 0; i < 6; ++i) {
        ids.push_back({Team::Blue, blue[i]});
        ids.push_back({Team::Yellow, yellow[i]});
    }
    return ids;
}

WorldTruth SyntheticScene::next(double time_s)
{
    WorldTruth w;
    w.time_s = time_s;
    std::uniform_real_distribution<double> ux(-m_field.wallX() + kWallMargin_m, m_field.wallX() - kWallMargin_m);
    std::uniform_real_distribution<double> uy(-m_field.wallY() + kWallMargin_m, m_field.wallY() - kWallMargin_m);
    std::uniform_real_distribution<double> ua(-M_PI, M_PI);
    auto clear = [&](const Eigen::Vector2d &p, double gap) {
        for (const RobotTruth &r : w.robots)
            if ((r.position_m - p).norm() < gap)
                return false;
        return true;
    };
    for (const RobotId &id : m_robots) {
        Eigen::Vector2d p;
        int tries = 0;
        do {
            p = {ux(m_rng), uy(m_rng)};
        } while (!clear(p, kMinRobotGap_m) && ++tries < 1000);
        RobotTruth r;
        r.robot = id;
        r.position_m = p;
        r.orientation_rad = ua(m_rng);
        w.robots.push_back(r);
    }
    if (m_ball) {
        Eigen::Vector2d p;
        int tries = 0;
        do {
            p = {ux(m_rng), uy(m_rng)};
        } while (!clear(p, kBallClearance_m) && ++tries < 1000);
        BallTruth b;
        b.position_m = {p.x(), p.y(), b.radius_m};
        w.ball = b;
    }
    return w;
}

} // namespace ssl::sim
