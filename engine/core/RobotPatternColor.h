#pragma once

#include <cstdint>

namespace ssl {

// Every colour the overhead camera can see, defined once. The nominal BGR
// values are what the synthetic camera paints under neutral light; vision
// thresholds them in YCrCb (thesis 4.2.1), so they were chosen to be well
// apart there: marker green is far brighter than the carpet, pink far
// brighter and redder than the thesis's purple, the ball orange has the
// largest Cr of all.
enum class RobotPatternColor : std::uint8_t {
    Blue,     // team colour, centre dot
    Yellow,   // team colour, centre dot
    Pink,     // SSL standard pattern marker (the rules' "pink"/magenta)
    Green,    // SSL standard pattern marker (light green)
    Purple,   // the thesis's front patch (Fig. 4.3)
    BallOrange,
    Carpet,
    FieldLine,
    RobotTop,  // black top plate
    RobotSide, // the body seen from the side (dark grey)
    GoalWall,
    Surround,  // the floor beyond the field wall
};

struct Bgr
{
    std::uint8_t b = 0, g = 0, r = 0;
};

// Nominal BGR of a colour (0–255 per channel).
constexpr Bgr nominalBgr(RobotPatternColor c)
{
    switch (c) {
    case RobotPatternColor::Blue: return {225, 110, 25};
    case RobotPatternColor::Yellow: return {40, 225, 240};
    case RobotPatternColor::Pink: return {200, 70, 245};
    case RobotPatternColor::Green: return {90, 240, 110};
    case RobotPatternColor::Purple: return {150, 35, 105};
    case RobotPatternColor::BallOrange: return {15, 110, 250};
    case RobotPatternColor::Carpet: return {45, 115, 35};
    case RobotPatternColor::FieldLine: return {235, 235, 235};
    case RobotPatternColor::RobotTop: return {22, 22, 22};
    case RobotPatternColor::RobotSide: return {50, 50, 50};
    case RobotPatternColor::GoalWall: return {200, 200, 200};
    case RobotPatternColor::Surround: return {95, 95, 100};
    }
    return {};
}

inline const char *colorName(RobotPatternColor c)
{
    switch (c) {
    case RobotPatternColor::Blue: return "blue";
    case RobotPatternColor::Yellow: return "yellow";
    case RobotPatternColor::Pink: return "pink";
    case RobotPatternColor::Green: return "green";
    case RobotPatternColor::Purple: return "purple";
    case RobotPatternColor::BallOrange: return "orange";
    case RobotPatternColor::Carpet: return "carpet";
    case RobotPatternColor::FieldLine: return "line";
    case RobotPatternColor::RobotTop: return "robot-top";
    case RobotPatternColor::RobotSide: return "robot-side";
    case RobotPatternColor::GoalWall: return "goal-wall";
    case RobotPatternColor::Surround: return "surround";
    }
    return "?";
}

} // namespace ssl
