#pragma once
// Drive geometry of the robot, all in one place (thesis ch. 5.2, Table 5.1).
namespace ssl::fw {

struct RobotGeometry
{
    static constexpr int kWheels = 4;

    // Psi_n: direction of wheel n's positive drive velocity w.r.t. the robot
    // x axis (thesis Table 5.1) [degrees].
    float wheelAngleDeg[kWheels] = {157.0f, 225.0f, 315.0f, 23.0f};
    // R of eq. 5.29: robot centre to wheel contact [m].
    float wheelDistanceM = 0.080f;
    // Omni wheel radius [m] (50 mm wheels).
    float wheelRadiusM = 0.025f;
    // Motor revolutions per wheel revolution (thesis 3.1: 1:3 reduction).
    float gearRatio = 3.0f;
    // Motor pole pairs (thesis eq. 3.3).
    float polePairs = 8.0f;
    // Highest Hall frequency the loaded motor reaches at full duty (thesis
    // Fig. 3.6: 540 Hz = 4050 rpm). The mixer scales all four wheels down
    // together beyond it, so the robot keeps its direction of travel.
    float maxHallHz = 540.0f;
};

} // namespace ssl::fw
