#pragma once

#include "core/FieldGeometry.h"
#include "sim/GoalWalls.h"
#include "sim/RadioLinkModel.h"
#include "sim/RobotPhysicsParams.h"
#include "sim/SimBall.h"
#include "sim/SimEvent.h"
#include "sim/SimRobot.h"
#include "sim/WorldTruth.h"

#include "firmware/protocol/XBeeParser.h"

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace ssl::sim {

// The firmware's wheel plant is closed-form between input changes and
// interpolates Hall edge times exactly, so a 250 µs integration step gives the
// same trajectories as its 10 µs default (checked in tst_worldsimulator) at a
// 25th of the cost: what makes 22 robots run ≥ 50× real time.
inline fw::WheelPlantParams simulatorWheels()
{
    fw::WheelPlantParams p;
    p.substepUs = 250;
    return p;
}

struct WorldSimulatorConfig
{
    FieldGeometry field = FieldGeometry::divisionB();
    RobotPhysicsParams body;
    fw::WheelPlantParams wheels = simulatorWheels(); // the chapter-3 plant of every wheel
    RadioLinkParams radio;
    SimBall::Params ball;
    std::uint64_t seed = 1;
    double physicsStep_s = 0.001; // ≤ 1 ms; the firmware runs every 2 ms of it
};

// The built-in simulator's world: field walls, up to 11 robots per team
// running their real firmware, the ball, collisions, and the radio between
// the station and the robots. Deterministic for a given seed; advances in
// fixed steps of virtual time, as fast as the CPU allows (pace it to the
// wall clock from outside).
//
// The station talks to it as to its real XBee module: stationTransmit() takes
// the bytes the station writes to the module's serial port (API frames, 0x10
// transmit requests carrying firmware protocol messages), stationReceive()
// returns what the module would output (0x90 receive packets from robots).
class WorldSimulator
{
public:
    static constexpr int kMaxRobotsPerTeam = 11;
    // The 64-bit address of a robot's radio module. Frames sent to it reach that
    // robot only; frames to the broadcast address reach every robot.
    static std::uint64_t moduleAddress(RobotId id);

    explicit WorldSimulator(const WorldSimulatorConfig &config = {});
    ~WorldSimulator();

    const WorldSimulatorConfig &config() const { return m_config; }
    void setRadioParams(const RadioLinkParams &params) { m_radio.setParams(params); }
    // Live changes from the next step (simulator dock, simulation protocol).
    void setBallParams(const SimBall::Params &params);
    // Every robot's body, and the one robots added later get (per-robot bodies stay).
    void setBody(const RobotPhysicsParams &body);
    // One robot's body (the protocol's RobotSpecs), now and when it is added again.
    void setRobotBody(RobotId id, const RobotPhysicsParams &body);
    const RobotPhysicsParams &bodyOf(RobotId id) const;
    // The field's walls move with it (robots and ball outside are pushed in by the walls).
    void setField(const FieldGeometry &field)
    {
        m_config.field = field;
        m_goals = GoalWalls(field);
    }

    // Throws std::invalid_argument for a duplicate id, an id outside 0–15, or
    // more than kMaxRobotsPerTeam robots in a team.
    SimRobot &addRobot(RobotId id, const Eigen::Vector2d &position, double orientation);
    bool removeRobot(RobotId id);
    SimRobot *robot(RobotId id);
    const std::vector<std::unique_ptr<SimRobot>> &robots() const { return m_robots; }
    void placeRobot(RobotId id, const Eigen::Vector2d &position, double orientation);
    void placeBall(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero());
    void removeBall() { m_hasBall = false; }
    bool hasBall() const { return m_hasBall; }
    SimBall &ball() { return m_ball; }
    const SimBall &ball() const { return m_ball; }

    void step();                   // one physics step
    void advance(double duration_s); // whole steps covering the duration
    double time() const { return static_cast<double>(m_steps) * m_config.physicsStep_s; }
    std::uint64_t steps() const { return m_steps; }

    WorldTruth truth() const;

    // The station's radio module.
    void stationTransmit(const std::uint8_t *data, size_t length);
    std::vector<std::uint8_t> stationReceive();
    const RadioLinkModel &radio() const { return m_radio; }

    // Robot–robot contacts begun so far (a pair touching counts once per touch).
    std::uint64_t robotCollisions() const { return m_robotCollisions; }
    std::uint64_t wallCollisions() const { return m_wallCollisions; }

    // Ball touches, kicks and robot contacts, numbered from 0 in order (the
    // referee's view of the game; the last kEventHistory are kept).
    static constexpr size_t kEventHistory = 4096;
    std::uint64_t eventCount() const { return m_eventCount; }
    // Events numbered ≥ sequence that are still kept, oldest first.
    std::vector<SimEvent> eventsSince(std::uint64_t sequence) const;

private:
    class StationFrames;
    class RobotFrames;
    void collideRobots();
    void collideWalls(SimRobot &r);
    bool collideBall(SimRobot &r); // true while the ball touches the robot's body
    void record(SimEvent e);
    void exchangeRadio();

    WorldSimulatorConfig m_config;
    std::map<RobotId, RobotPhysicsParams> m_bodies; // per robot, from setRobotBody
    std::vector<std::unique_ptr<SimRobot>> m_robots;
    GoalWalls m_goals; // the field's two goals
    SimBall m_ball;
    bool m_hasBall = false;
    std::uint64_t m_steps = 0;
    int m_stepsPerFirmwareTick = 2;
    RadioLinkModel m_radio;
    std::mt19937_64 m_rng; // kick noise
    fw::XBeeParser m_stationParser;
    std::unique_ptr<StationFrames> m_stationFrames;
    std::vector<fw::XBeeParser> m_robotParsers;
    std::vector<std::uint8_t> m_toStation;
    std::vector<std::vector<bool>> m_touching; // robot pairs in contact last step
    std::vector<bool> m_ballTouching;          // per robot: the ball touched it last step
    std::deque<SimEvent> m_events;
    std::uint64_t m_eventCount = 0;
    std::uint64_t m_robotCollisions = 0, m_wallCollisions = 0;
};

} // namespace ssl::sim
