#include "sim/Scenario.h"

#include "sim/WorldSimulator.h"

namespace ssl::sim {

std::unique_ptr<WorldSimulator> Scenario::instantiate() const
{
    WorldSimulatorConfig c;
    c.field = field;
    c.radio = radio;
    c.seed = seed;
    c.body = body;
    c.ball = ballPhysics;
    c.wheels.deadTimeS = static_cast<float>(wheelResponseDelay_s);
    if (wheelMotorTau_s)
        c.wheels.motorTauS = static_cast<float>(*wheelMotorTau_s);
    if (wheelMotorGain_HzPerV)
        c.wheels.motorGainHzPerV = static_cast<float>(*wheelMotorGain_HzPerV);
    auto world = std::make_unique<WorldSimulator>(c);
    for (const Robot &r : robots)
        world->addRobot(r.id, r.position_m, r.orientation_rad);
    if (ball)
        world->placeBall(Eigen::Vector3d(ball->x(), ball->y(), 0.0));
    return world;
}

void Scenario::reset(WorldSimulator &world) const
{
    for (const Robot &r : robots) {
        if (world.robot(r.id))
            world.placeRobot(r.id, r.position_m, r.orientation_rad);
        else
            world.addRobot(r.id, r.position_m, r.orientation_rad);
    }
    if (ball)
        world.placeBall(Eigen::Vector3d(ball->x(), ball->y(), 0.0));
    else
        world.removeBall();
}

} // namespace ssl::sim
