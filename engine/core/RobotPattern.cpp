#include "core/RobotPattern.h"

#include <stdexcept>
#include <string>

namespace ssl {

namespace {

constexpr RobotPatternColor P = RobotPatternColor::Pink;
constexpr RobotPatternColor G = RobotPatternColor::Green;

// The league's standard 16-pattern table (SSL rules, "Standard Pattern" figure;
// the same table ssl-vision's standard2010 pattern image encodes), corners in
// the order FrontLeft, FrontRight, RearRight, RearLeft. Ids 0–11 are the older
// 12-pattern set; 12–15 were added with the 16-pattern set. All 16 are distinct.
constexpr std::array<std::array<RobotPatternColor, 4>, RobotPattern::kSslPatternCount> kSslTable{{
    {P, P, P, G}, // 0
    {G, P, P, G}, // 1
    {G, G, P, G}, // 2
    {P, G, P, G}, // 3
    {P, P, G, P}, // 4
    {G, P, G, P}, // 5
    {G, G, G, P}, // 6
    {P, G, G, P}, // 7
    {G, G, G, G}, // 8
    {P, P, P, P}, // 9
    {P, P, G, G}, // 10
    {G, G, P, P}, // 11
    {G, P, G, G}, // 12
    {G, P, P, P}, // 13
    {P, G, G, G}, // 14
    {P, G, P, P}, // 15
}};

void checkSslId(int id)
{
    if (id < 0 || id >= RobotPattern::kSslPatternCount)
        throw std::invalid_argument("SSL standard pattern id " + std::to_string(id)
                                    + " is outside 0–15");
}

} // namespace

RobotPattern::RobotPattern(PatternScheme scheme, Team team, int id, std::vector<PatternDot> dots)
    : m_scheme(scheme), m_team(team), m_id(id), m_dots(std::move(dots))
{
}

std::array<RobotPatternColor, 4> RobotPattern::sslCornerColors(int id)
{
    checkSslId(id);
    return kSslTable[static_cast<size_t>(id)];
}

Eigen::Vector2d RobotPattern::sslCornerOffset(Corner corner)
{
    switch (corner) {
    case FrontLeft: return {kSslFrontDotX_m, kSslFrontDotY_m};
    case FrontRight: return {kSslFrontDotX_m, -kSslFrontDotY_m};
    case RearRight: return {kSslRearDotX_m, -kSslRearDotY_m};
    case RearLeft: return {kSslRearDotX_m, kSslRearDotY_m};
    }
    return Eigen::Vector2d::Zero();
}

int RobotPattern::sslIdFromCorners(const std::array<RobotPatternColor, 4> &colors)
{
    for (size_t i = 0; i < kSslTable.size(); ++i)
        if (kSslTable[i] == colors)
            return static_cast<int>(i);
    return -1;
}

RobotPattern RobotPattern::sslStandard(Team team, int id)
{
    const auto colors = sslCornerColors(id);
    std::vector<PatternDot> dots;
    dots.push_back({Eigen::Vector2d::Zero(), kSslCenterDotRadius_m, teamColor(team)});
    for (int c = 0; c < 4; ++c)
        dots.push_back({sslCornerOffset(static_cast<Corner>(c)), kSslMarkerDotRadius_m,
                        colors[static_cast<size_t>(c)]});
    return RobotPattern(PatternScheme::SslStandard, team, id, std::move(dots));
}

RobotPattern RobotPattern::thesis(Team team)
{
    std::vector<PatternDot> dots;
    dots.push_back({Eigen::Vector2d::Zero(), kThesisCenterPatchRadius_m, teamColor(team)});
    dots.push_back({Eigen::Vector2d(kThesisFrontPatchX_m, 0.0), kThesisFrontPatchRadius_m,
                    RobotPatternColor::Purple});
    return RobotPattern(PatternScheme::Thesis, team, -1, std::move(dots));
}

RobotPattern RobotPattern::forRobot(PatternScheme scheme, RobotId robot)
{
    return scheme == PatternScheme::Thesis ? thesis(robot.team) : sslStandard(robot.team, robot.id);
}

} // namespace ssl
