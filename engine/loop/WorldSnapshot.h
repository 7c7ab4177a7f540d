#pragma once

#include "core/DetectionFrame.h"
#include "core/FieldGeometry.h"
#include "core/RobotCommand.h"
#include "core/RobotTelemetry.h"
#include "core/SinkFeedback.h"
#include "ai/formation/FormationExecution.h"
#include "ai/plays/PlayKind.h"
#include "ai/roles/Role.h"
#include "ai/skills/SkillKind.h"
#include "core/FieldSide.h"
#include "core/SenderClock.h"
#include "loop/Intent.h"
#include "loop/MotionMode.h"
#include "loop/PlanStatus.h"
#include "loop/PlannerSummary.h"
#include "loop/Playbook.h"
#include "loop/TaskKind.h"
#include "net/InputStats.h"
#include "net/RefereeState.h"
#include "sim/WorldTruth.h"
#include "tracking/TrackedWorld.h"

#include <QMetaType>
#include <QString>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace ssl::loop {

// What one robot is doing, as the status panel and field view show it.
struct RobotStatus
{
    RobotId robot;
    std::optional<tracking::TrackedRobot> tracked; // unset: not tracked (never seen, or dropped)
    // Task.
    TaskKind task = TaskKind::Idle;      // taskName(task) for display
    // The match AI (task Play): its role and skill (roleName / skillName for display).
    ai::Role role = ai::Role::None;
    ai::SkillKind skill = ai::SkillKind::None;
    std::optional<Pose> target;
    std::vector<Eigen::Vector2d> path;   // planned positions ahead (patrol waypoints, trajectory samples)
    bool arrived = false;
    bool goalBlocked = false;            // its goal is on a robot or in an area it may not enter
    std::optional<PlanStatus> plan;      // planned motion: state, time to target, trajectory, obstacles
    std::optional<RobotCommand> command; // sent this cycle
    // Radio and firmware.
    std::optional<RobotTelemetry> telemetry; // latest report
    double telemetryAge_s = std::numeric_limits<double>::infinity();
    Eigen::Vector4d commandedWheel_hz = Eigen::Vector4d::Zero(); // firmware setpoints (Hall Hz)
    Eigen::Vector4d measuredWheel_hz = Eigen::Vector4d::Zero();
    // Body velocity (robot frame: vx, vy, ω) from the measured wheel speeds
    // through κ's pseudo-inverse, and how far the wheels are from any rigid
    // motion (slip) [m/s]; set with telemetry.
    std::optional<Eigen::Vector3d> wheelOdometry;
    double wheelSlip_mps = 0.0;
    double packetLoss = std::numeric_limits<double>::quiet_NaN(); // 0…1 of commands that did not arrive
    std::uint64_t commandsSent = 0;
    std::uint64_t telemetryReceived = 0;
    // The simulator's dribbler ball contact (league simulation protocol sink); unset: not reported.
    std::optional<bool> ballContact;
};

// Wall-clock time of each stage in the last frame (engine/loop: World →
// Strategy → Motion → Safety → Output, then the snapshot).
struct StageTimings
{
    double source_us = 0.0;   // taking the frames (and, for live sources, decoding)
    double world_us = 0.0;    // tracker + latency prediction
    double strategy_us = 0.0;
    double motion_us = 0.0;
    double safety_us = 0.0;
    double output_us = 0.0;   // robot frame, wheel mixing, the sink
    double snapshot_us = 0.0; // building the previous frame's snapshot
    double total_us = 0.0;
    // World + strategy + motion + safety in the engine thread's CPU time
    // (the match AI's budget on one core, whatever the machine's load).
    double beforeOutputCpu_us = 0.0;
};

struct LatencySummary
{
    double last_s = 0.0;
    double p50_s = 0.0;
    double p99_s = 0.0;
    double max_s = 0.0;
    std::size_t samples = 0;
};

// One immutable picture of the engine after a loop iteration. The engine
// publishes it as shared_ptr<const WorldSnapshot>; widgets keep the latest.
struct WorldSnapshot
{
    std::uint64_t cycle = 0;
    double time_s = 0.0;             // engine clock (simulation time when simulating)
    GameMode mode = GameMode::Running;
    Team ourTeam = Team::Blue;           // the team the station plays; only its robots are commanded
    FieldSide ourSide = FieldSide::Negative; // the half our goal is on
    QString sourceName;
    QString sinkName;
    FieldGeometry field;

    std::vector<DetectionFrame> detections; // the frames used this cycle
    tracking::TrackedWorld tracked;         // at the latest capture time
    tracking::TrackedWorld predicted;       // at the moment this cycle's commands take effect
    double predictionHorizon_s = 0.0;
    std::vector<RobotStatus> robots;        // our robots: tracked, tasked or reporting, by id
    ai::FormationExecution::Status formation; // the formation being executed (state None: none)
    std::vector<Eigen::Vector2d> ballTrail; // oldest first

    MotionMode motionMode = MotionMode::Planned;
    // Who plays (EngineConfig::playbook) and the match AI's play this frame
    // (PlayKind::None with the operator's playbook); playName() for display.
    Playbook playbook = Playbook::Operator;
    ai::PlayKind play = ai::PlayKind::None;
    // The cost of a frame before the output (world + strategy + motion +
    // safety, wall clock, the last 600 frames) — the match AI's budget.
    LatencySummary beforeOutput;
    PlannerSummary planner;                 // the last 600 replans
    StageTimings timings;
    LatencySummary latency;                 // capture → command leaving the sink
    LatencySummary loopTime;                // one iteration, wall clock
    double frameRate_hz = 0.0;              // detection frames used per second (engine clock)
    std::uint64_t framesUsed = 0;
    std::uint64_t framesDropped = 0;        // late frames skipped (a newer one of the same camera was waiting)
    std::optional<net::RefereeState> referee; // the game controller's latest state, if a referee is attached
    // What the network inputs did with their datagrams (accepted, rejected
    // by reason), when the source is SSL-Vision / a referee is attached.
    std::optional<net::InputStats> visionInput;
    std::optional<net::InputStats> refereeInput;
    // SSL-Vision source: each camera's clock against ours (offset, drift, jumps), by camera id.
    std::map<int, SenderClock::Status> visionClocks;
    // STOP with the ball tracked: robots keep this far from the ball
    // (tracked.ball) — the rule's distance, measured to the robot's body; 0: no circle.
    double ballKeepOut_m = 0.0;
    // The sink's simulator replies (sim-protocol: responses, SimulatorErrors, ball contact).
    std::optional<SinkFeedback> sinkFeedback;

    // Simulator only.
    bool simulated = false;
    bool simPaused = false;
    double simSpeed = 1.0;
    std::optional<sim::WorldTruth> truth;
    std::uint64_t robotCollisions = 0;

    const RobotStatus *robot(RobotId id) const
    {
        for (const auto &r : robots)
            if (r.robot == id)
                return &r;
        return nullptr;
    }
};

using WorldSnapshotPtr = std::shared_ptr<const WorldSnapshot>;

} // namespace ssl::loop

Q_DECLARE_METATYPE(ssl::loop::WorldSnapshotPtr)
