#pragma once

#include "core/RobotSpec.h"

#include "core/RobotPatternColor.h"
#include "core/Team.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace ssl {

// Which pattern a team wears on its robot tops.
enum class PatternScheme {
    Thesis,      // team-colour centre patch + purple front patch (thesis Fig. 4.3)
    SslStandard, // SSL standard 16-pattern set: team-colour centre + 4 pink/green dots
};

// One circular colour patch on the top plate, in the robot frame
// (x towards the robot's front, y to its left, metres from the centre).
struct PatternDot
{
    Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
    double radius_m = 0.0;
    RobotPatternColor color = RobotPatternColor::Blue;
};

// The marker geometry shared by the synthetic camera (which paints it) and
// vision (which decodes it). Dots never overlap and all fit inside the top
// plate (radius 0.09 m, flat front at frontCutDistance_m).
class RobotPattern
{
public:
    // SSL standard pattern (rules "Standard Pattern", ssl-vision's
    // standard2010 set): centre dot 50 mm, four 40 mm dots whose centres are
    // 65 mm from the centre — front pair at (+35, ±54.77) mm, wider apart
    // than the rear pair at (−54.77, ±35) mm, which gives the orientation.
    static constexpr double kSslCenterDotRadius_m = 0.025;
    static constexpr double kSslMarkerDotRadius_m = 0.020;
    static constexpr double kSslFrontDotX_m = 0.035;
    static constexpr double kSslFrontDotY_m = 0.054772;
    static constexpr double kSslRearDotX_m = -0.054772;
    static constexpr double kSslRearDotY_m = 0.035;
    static constexpr int kSslPatternCount = 16;

    // The thesis's pattern (Fig. 4.3; the thesis gives no sizes, these are
    // what an SSL team would use): a 50 mm team-colour patch at the centre
    // and a 40 mm purple patch 50 mm ahead of it, towards the robot's front.
    static constexpr double kThesisCenterPatchRadius_m = 0.025;
    static constexpr double kThesisFrontPatchRadius_m = 0.020;
    static constexpr double kThesisFrontPatchX_m = 0.050;

    // The top plate: a 0.09 m circle with the flat front SSL robots have
    // (kicker/dribbler side), 0.075 m ahead of the centre (chord ≈ 0.10 m).
    static constexpr double kTopRadius_m = RobotSpec::kSslRadius_m;
    static constexpr double kFrontCutDistance_m = 0.075;

    enum Corner { FrontLeft = 0, FrontRight = 1, RearRight = 2, RearLeft = 3 };

    // Throws std::invalid_argument for id outside 0–15.
    static RobotPattern sslStandard(Team team, int id);
    static RobotPattern thesis(Team team);
    // The scheme's pattern; the thesis scheme ignores the id.
    static RobotPattern forRobot(PatternScheme scheme, RobotId robot);

    // Marker colours of SSL pattern id at each corner (FrontLeft, FrontRight,
    // RearRight, RearLeft): the league's standard id → colour table.
    // Throws std::invalid_argument for id outside 0–15.
    static std::array<RobotPatternColor, 4> sslCornerColors(int id);
    // Centre of a corner dot in the robot frame.
    static Eigen::Vector2d sslCornerOffset(Corner corner);
    // The SSL id whose corners have these colours, or -1.
    static int sslIdFromCorners(const std::array<RobotPatternColor, 4> &colors);

    static RobotPatternColor teamColor(Team team)
    {
        return team == Team::Blue ? RobotPatternColor::Blue : RobotPatternColor::Yellow;
    }

    PatternScheme scheme() const { return m_scheme; }
    Team team() const { return m_team; }
    int id() const { return m_id; } // -1 for the thesis pattern
    // Centre dot first, then the others.
    const std::vector<PatternDot> &dots() const { return m_dots; }

private:
    RobotPattern(PatternScheme scheme, Team team, int id, std::vector<PatternDot> dots);

    PatternScheme m_scheme;
    Team m_team;
    int m_id;
    std::vector<PatternDot> m_dots;
};

} // namespace ssl
