#pragma once
// A crowd crossing in the simulator with the robots' firmware in the loop:
// n of our robots (blue) start on a column left of the centre circle and
// swap to the mirrored column on the right (top ↔ bottom), through n
// opponents (yellow) wandering the centre at constant speed, bouncing off a
// box and turning now and then (seeded). The opponents get their commands
// straight through the simulator's radio; the station never commands them.
// Shared by loop_tst_plannedmotion (short) and bench_motion (100 seeds).
#include "core/Angle.h"
#include "core/ThreadCpuClock.h"
#include "loop/Engine.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "sim/WorldSimulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace ssl::testing {

// One contact episode's start, for classifying who ran into whom.
struct CrowdContact
{
    double time_s = 0.0;
    RobotId ours, other;              // `other` may be one of ours too
    Eigen::Vector2d oursVelocity_mps = Eigen::Vector2d::Zero(), otherVelocity_mps = Eigen::Vector2d::Zero();
    double oursClosing_mps = 0.0;     // ours' velocity towards the other
    double otherClosing_mps = 0.0;    // the other's velocity towards ours
    double sinceOtherTurned_s = -1.0; // an opponent: since it last turned or bounced (−1: never)
    const char *oursState = "?";      // ours' planner state in the last snapshot ("goto": go-to-point, "arrived")
    // With an opponent: how long before the contact it was already certain
    // whatever ours did (certainContactFor(); 0: not even one step before).
    double certainFor_s = 0.0;
    // With an opponent: whether one held command would have escaped it from
    // kEscapeLeads_s before (escapeExisted(): 4 m/s², 3 m/s, everyone else on
    // their true paths).
    static constexpr double kEscapeLeads_s[] = {0.1, 0.2, 0.3, 0.5};
    bool escape[4] = {false, false, false, false};
    std::string trace; // the frames before (see CrowdFrame): what each planned, predicted and did
};

// One frame as the engine saw it, kept for a contact's trace: per robot of
// ours the plan's state and samples (from the plan's start), and everyone's
// predicted state at the plan's start.
struct CrowdFrame
{
    double planStart_s = 0.0;
    std::map<RobotId, std::pair<const char *, std::vector<Eigen::Vector2d>>> plans;
    std::map<RobotId, std::pair<Eigen::Vector2d, Eigen::Vector2d>> predicted; // position, velocity
    std::map<RobotId, double> toGoal_m; // ours: predicted position to the planned goal
};

// For a contact at tc between ours and other: from frames lagging before it,
// where ours' plan put it at tc against where it was (tracking), where the
// prediction put the other at tc against where it was, and the gap the two
// predictions left at tc (centre distance − 2·(radius) − margin).
inline std::string traceContact(const std::deque<CrowdFrame> &frames, double tc, RobotId ours, RobotId other,
                                const Eigen::Vector2d &oursAt, const Eigen::Vector2d &otherAt)
{
    const auto planAt = [](const std::vector<Eigen::Vector2d> &samples, double dt) -> Eigen::Vector2d {
        if (samples.empty())
            return Eigen::Vector2d::Constant(std::nan(""));
        const double k = std::max(0.0, dt / loop::PlanStatus::kSample_s);
        const auto i = static_cast<size_t>(k);
        if (i + 1 >= samples.size())
            return samples.back();
        const double f = k - double(i);
        return (1.0 - f) * samples[i] + f * samples[i + 1];
    };
    std::string out;
    char line[400];
    for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
        const double lag = tc - it->planStart_s;
        const auto oursPlan = it->plans.find(ours);
        const auto otherPlan = it->plans.find(other);
        const auto otherPred = it->predicted.find(other);
        const auto oursPred = it->predicted.find(ours);
        if (oursPred == it->predicted.end() || otherPred == it->predicted.end())
            continue;
        const Eigen::Vector2d ourPlanned =
            oursPlan != it->plans.end() ? planAt(oursPlan->second.second, lag) : oursPred->second.first;
        const Eigen::Vector2d otherPlanned = otherPlan != it->plans.end()
                                                 ? planAt(otherPlan->second.second, lag)
                                                 : Eigen::Vector2d(otherPred->second.first + otherPred->second.second * lag);
        std::snprintf(line, sizeof line,
                      "      %+.3f s: ours %-7s |v| %.2f track err %.3f to goal %.2f | other %-7s |v| %.2f pred err %.3f"
                      " to goal %.2f | planned gap %.3f | start gap %.3f\n",
                      -lag, oursPlan != it->plans.end() ? oursPlan->second.first : "-", oursPred->second.second.norm(),
                      (ourPlanned - oursAt).norm(), it->toGoal_m.count(ours) ? it->toGoal_m.at(ours) : -1.0,
                      otherPlan != it->plans.end() ? otherPlan->second.first : "-", otherPred->second.second.norm(),
                      (otherPlanned - otherAt).norm(), it->toGoal_m.count(other) ? it->toGoal_m.at(other) : -1.0,
                      (ourPlanned - otherPlanned).norm() - 0.2,
                      (oursPred->second.first - otherPred->second.first).norm() - 0.2);
        out += line;
    }
    return out;
}

// The robots' true states at every physics step (for certainContactFor()).
struct CrowdTruthStep
{
    double time_s = 0.0;
    std::vector<Eigen::Vector2d> position_m, velocity_mps; // in the simulator's robot order
};

// How long before a contact of robot `ours` (starting at history[contact])
// it was already certain, whatever ours did under |a| ≤ a (the speed limit
// ignored: it only shrinks where ours can be, so a contact certain without
// it is certain with it): the largest Δ (in kProofStep_s steps, each one
// certain up to it) such that from ours' true state Δ before, at some moment
// τ later every point ours could be at — the disk round p + v·τ of radius
// ½·a·τ² — lay within 2R of an opponent. The opponents are where they truly
// were up to the contact and from there on at their velocity just before it
// (they drive blind at constant velocity; the contact itself pushes them).
// Covering the disk by the opponents' disks is checked on a square grid of
// spacing s through its centre (every point of the disk is within s/√2 of a
// grid point within ρ + s/√2 of the centre), each grid point covered with
// s/√2 to spare: a proof for the opponents' motion, not an estimate.
inline double certainContactFor(const std::vector<CrowdTruthStep> &history, size_t contact, size_t ours,
                                const std::vector<size_t> &opponents, double R, double a)
{
    constexpr double kProofStep_s = 0.005, kGrid_m = 0.005, kMaxLookBack_s = 1.0;
    const double spare = kGrid_m / std::sqrt(2.0), reach = 2.0 * R;
    if (history.size() < 2 || contact < 1 || contact >= history.size())
        return 0.0;
    const double dt = history[1].time_s - history[0].time_s;
    const CrowdTruthStep &last = history[contact - 1]; // before the bodies touch
    const auto opponentAt = [&](size_t j, double t) -> Eigen::Vector2d {
        if (t <= last.time_s) {
            const auto k = static_cast<size_t>(std::lround((t - history[0].time_s) / dt));
            return history[std::min(k, contact - 1)].position_m[j];
        }
        return last.position_m[j] + last.velocity_mps[j] * (t - last.time_s);
    };
    std::vector<Eigen::Vector2d> at(opponents.size());
    const auto covered = [&](const Eigen::Vector2d &p, double margin) {
        for (const Eigen::Vector2d &q : at)
            if ((p - q).norm() < reach - margin)
                return true;
        return false;
    };
    // Every point of disk (c, rho) covered: first a few of its own points
    // (any uncovered one refutes it), then the grid.
    const auto diskCovered = [&](const Eigen::Vector2d &c, double rho) {
        if (!covered(c, 0.0))
            return false;
        for (int k = 0; k < 32; ++k)
            if (!covered(c + rho * Eigen::Vector2d(std::cos(2.0 * kPi * k / 32), std::sin(2.0 * kPi * k / 32)), 0.0))
                return false;
        const int n = static_cast<int>(std::ceil((rho + spare) / kGrid_m));
        for (int ix = -n; ix <= n; ++ix)
            for (int iy = -n; iy <= n; ++iy) {
                const Eigen::Vector2d d(ix * kGrid_m, iy * kGrid_m);
                if (d.norm() <= rho + spare && !covered(c + d, spare))
                    return false;
            }
        return true;
    };
    // Wider than two opponents side by side it is not looked at (conservative).
    const double maxTau = std::sqrt(2.0 * 2.0 * reach / a);
    const auto backSteps = std::max<size_t>(1, static_cast<size_t>(std::lround(kProofStep_s / dt)));
    double certain = 0.0;
    for (size_t back = backSteps; back < contact && static_cast<double>(back) * dt <= kMaxLookBack_s + 1e-9;
         back += backSteps) {
        const CrowdTruthStep &from = history[contact - back];
        bool sure = false;
        for (double tau = dt; tau <= maxTau && !sure; tau += dt) {
            for (size_t n = 0; n < opponents.size(); ++n)
                at[n] = opponentAt(opponents[n], from.time_s + tau);
            sure = diskCovered(from.position_m[ours] + from.velocity_mps[ours] * tau, 0.5 * a * tau * tau);
        }
        if (!sure)
            break;
        certain = static_cast<double>(back) * dt;
    }
    return certain;
}

// The other half of the oracle: a witness that a contact of robot `ours`
// (starting at history[contact]) could have been avoided from `lead_s`
// before it. From ours' true state then, a robot that holds one velocity
// command u (reached at |a| ≤ a, |u| ≤ vMax; rings of kRing_mps × 32
// directions, u = 0 first) is checked against everyone else where they truly
// were up to the contact and at their velocity just before it afterwards
// (they drive on as if nothing had happened: the opponents are blind, our
// others keep their own paths), until `after_s` past the contact: a gap ≥ 0
// (sampled every physics step, kSlack_m to spare for what lies between) is
// an escape. True: some command escapes (the contact was ours to avoid);
// false: none of these does (not a proof — certainContactFor() is).
inline constexpr double kEscapeAcceleration_mps2 = 4.0; // the drive's (TrajectoryLimits), not the harder braking
inline constexpr double kEscapeSpeed_mps = 3.0;
inline bool escapeExisted(const std::vector<CrowdTruthStep> &history, size_t contact, size_t ours, double lead_s,
                          double R, double a, double vMax, double after_s = 0.5)
{
    constexpr double kRing_mps = 0.25, kSlack_m = 0.002;
    constexpr int kDirections = 32;
    if (history.size() < 2 || contact < 1 || contact >= history.size())
        return false;
    const double dt = history[1].time_s - history[0].time_s;
    const auto back = static_cast<size_t>(std::lround(lead_s / dt));
    if (back >= contact)
        return false;
    const size_t from = contact - back;
    const CrowdTruthStep &last = history[contact - 1];
    const size_t steps = back + static_cast<size_t>(std::lround(after_s / dt));
    const size_t bodies = history[from].position_m.size();
    std::vector<std::vector<Eigen::Vector2d>> others(steps + 1, std::vector<Eigen::Vector2d>(bodies));
    for (size_t k = 0; k <= steps; ++k)
        for (size_t j = 0; j < bodies; ++j)
            others[k][j] = from + k < contact ? history[from + k].position_m[j]
                                              : Eigen::Vector2d(last.position_m[j] + last.velocity_mps[j] *
                                                                                       (double(from + k - (contact - 1)) * dt));
    const auto escapes = [&](const Eigen::Vector2d &u) {
        Eigen::Vector2d p = history[from].position_m[ours], v = history[from].velocity_mps[ours];
        for (size_t k = 1; k <= steps; ++k) {
            Eigen::Vector2d dv = u - v;
            if (dv.norm() > a * dt)
                dv *= a * dt / dv.norm();
            const Eigen::Vector2d next = v + dv;
            p += 0.5 * (v + next) * dt;
            v = next;
            for (size_t j = 0; j < bodies; ++j)
                if (j != ours && (others[k][j] - p).norm() < 2.0 * R + kSlack_m)
                    return false;
        }
        return true;
    };
    if (escapes(Eigen::Vector2d::Zero()))
        return true;
    for (double s = kRing_mps; s <= vMax + 1e-9; s += kRing_mps)
        for (int d = 0; d < kDirections; ++d)
            if (escapes(s * Eigen::Vector2d(std::cos(2.0 * kPi * d / kDirections), std::sin(2.0 * kPi * d / kDirections))))
                return true;
    return false;
}

struct CrowdResult
{
    int ourContacts = 0;           // contacts of one of ours with any robot
    int teammateContacts = 0;      // … of which two of ours
    int contactEpisodes = 0;       // contacts of a pair more than 0.5 s after its last one
    double maxContactSpeed_mps = 0.0; // relative speed of the pair when a contact began (the rules' foul: > 1.5 m/s)
    double minClearance_m = std::numeric_limits<double>::infinity(); // ours ↔ anyone, centre distance − 2 R
    double allArrived_s = -1.0;    // when the last of ours first arrived (−1: not all did)
    int arrived = 0;
    double longestStuck_s = 0.0;   // longest time one of ours, not arrived, moved < 5 cm
    double planTrackingP99_m = 0.0; // |planned position − true position| one lookahead later, p99 (planned mode)
    std::vector<CrowdContact> contacts; // every contact episode's start
    double opponentPeakAcceleration_mps2 = 0.0; // |Δv| over one 60 Hz frame / the frame, the fastest opponent
    std::vector<double> safety_us; // the safety stage per frame (guard + avoidance), wall clock
    // The avoidance (motion::ReciprocalAvoidance, the safety stage's
    // settings) run again per frame on the snapshot's predicted robots, ours
    // commanded at their plan's mean velocity over its first sample: this
    // thread's CPU time, whatever the machine's load.
    std::vector<double> avoidanceCpu_us;
};

inline CrowdResult runCrowdCrossing(int n, std::uint32_t seed, loop::MotionMode mode, double duration_s,
                                    double opponentSpeed_mps = 0.8, double visionLatency_s = 0.0,
                                    const loop::PlannedDrive::Config *planner = nullptr,
                                    double proofAcceleration_mps2 = 5.0,
                                    const loop::SafetyStage::Config *safety = nullptr)
{
    sim::Scenario s;
    s.name = QStringLiteral("crowd-crossing");
    s.field = FieldGeometry::divisionB();
    s.seed = seed;
    s.vision.position_m = 0.002;
    s.vision.orientation_rad = 0.5 * kPi / 180.0;
    s.vision.latency_s = visionLatency_s;
    s.radio.latency_s = visionLatency_s > 0.0 ? 0.004 : 0.0;
    const double spacing = 3.0 / std::max(1, n - 1);
    std::vector<Eigen::Vector2d> goals;
    for (int i = 0; i < n; ++i) {
        const double y = n == 1 ? 0.0 : -1.5 + spacing * i;
        s.robots.push_back({RobotId{Team::Blue, i}, {-1.6, y}, 0.0});
        goals.push_back({1.6, -y});
    }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-0.8, 0.8), uy(-1.6, 1.6), ua(-kPi, kPi);
    std::vector<Eigen::Vector2d> heading(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        s.robots.push_back({RobotId{Team::Yellow, i}, {ux(rng), uy(rng)}, 0.0});
        const double a = ua(rng);
        heading[static_cast<size_t>(i)] = {std::cos(a), std::sin(a)};
    }
    auto session = std::make_shared<sim::SimulationSession>(s);
    loop::EngineConfig config;
    config.motionMode = mode;
    if (planner)
        config.plannedDrive = *planner;
    if (safety)
        config.safety = *safety;
    loop::Engine engine(config);
    engine.useSimulation(session);
    engine.runFor(0.1);
    for (int i = 0; i < n; ++i)
        engine.setIntent(loop::GoToIntent{RobotId{Team::Blue, i}, {goals[static_cast<size_t>(i)], std::nullopt}});

    CrowdResult out;
    const double R = s.body.radius_m;
    const double step = session->world().config().physicsStep_s;
    constexpr double kFrame_s = 1.0 / 60.0;
    std::set<std::pair<int, int>> touching;
    std::map<std::pair<int, int>, double> lastContact; // when the pair last touched
    std::map<int, std::pair<Eigen::Vector2d, double>> still; // ours: where and since when it moved < 5 cm
    std::map<int, double> firstArrived;
    std::vector<double> trackingErrors;
    std::vector<std::pair<double, std::vector<Eigen::Vector2d>>> pendingPlans; // (due time, planned position per robot)
    std::uint64_t lastCycle = 0;
    std::map<int, Eigen::Vector2d> opponentVelocity; // at the last frame
    std::map<RobotId, Eigen::Vector2d> previousVelocity, velocityOneFrameBack;
    std::map<int, double> lastTurn;           // opponent id → when it last turned or bounced
    std::map<int, const char *> oursState;    // ours → planner state in the last snapshot
    std::vector<CrowdTruthStep> history;      // every physics step, for the contacts' proofs
    std::deque<CrowdFrame> frames;            // the last kTraceFrames, for the contacts' traces
    constexpr size_t kTraceFrames = 40;
    const double start = session->time();
    while (session->time() - start < duration_s) {
        // The opponents: constant speed, bouncing off |x| < 1, |y| < 1.8, turning now and then.
        const sim::WorldTruth truth = session->truth();
        std::vector<RobotCommand> theirs;
        for (const auto &r : truth.robots) {
            if (r.robot.team != Team::Yellow)
                continue;
            Eigen::Vector2d &h = heading[static_cast<size_t>(r.robot.id)];
            const Eigen::Vector2d before = h;
            if ((r.position_m.x() > 1.0 && h.x() > 0) || (r.position_m.x() < -1.0 && h.x() < 0))
                h.x() = -h.x();
            if ((r.position_m.y() > 1.8 && h.y() > 0) || (r.position_m.y() < -1.8 && h.y() < 0))
                h.y() = -h.y();
            if (rng() % 180 == 0) {
                const double a = ua(rng);
                h = {std::cos(a), std::sin(a)};
            }
            if (h != before)
                lastTurn[r.robot.id] = truth.time_s;
            const Eigen::Vector2d v = toRobotFrame(h * opponentSpeed_mps, r.orientation_rad);
            RobotCommand c;
            c.robot = r.robot;
            c.vx_mps = v.x();
            c.vy_mps = v.y();
            theirs.push_back(c);
        }
        session->sendCommands(theirs);
        // Every robot's velocity two frames back, for a contact's approach.
        previousVelocity.clear();
        for (const auto &[id, v] : velocityOneFrameBack)
            previousVelocity[id] = v;
        velocityOneFrameBack.clear();
        for (const auto &r : truth.robots)
            velocityOneFrameBack[r.robot] = r.velocity_mps;
        for (const auto &r : truth.robots)
            if (r.robot.team == Team::Yellow) {
                const auto before = opponentVelocity.find(r.robot.id);
                bool free = true; // not pushed by anyone (contacts accelerate far harder)
                for (const auto &q : truth.robots)
                    free = free && (q.robot == r.robot || (q.position_m - r.position_m).norm() > 2.0 * R + 0.02);
                if (before != opponentVelocity.end() && free)
                    out.opponentPeakAcceleration_mps2 =
                        std::max(out.opponentPeakAcceleration_mps2, (r.velocity_mps - before->second).norm() / kFrame_s);
                opponentVelocity[r.robot.id] = r.velocity_mps;
            }
        const double frameEnd = session->time() + kFrame_s;
        while (session->time() < frameEnd - 1e-9) {
            engine.runFor(step);
            const sim::WorldTruth t = session->truth();
            history.push_back({t.time_s, {}, {}});
            for (const auto &r : t.robots) {
                history.back().position_m.push_back(r.position_m);
                history.back().velocity_mps.push_back(r.velocity_mps);
            }
            for (size_t i = 0; i < t.robots.size(); ++i)
                for (size_t j = i + 1; j < t.robots.size(); ++j) {
                    const auto &a = t.robots[i], &b = t.robots[j];
                    if (a.robot.team != Team::Blue && b.robot.team != Team::Blue)
                        continue;
                    const double gap = (a.position_m - b.position_m).norm() - 2.0 * R;
                    out.minClearance_m = std::min(out.minClearance_m, gap);
                    const auto key = std::make_pair(int(i), int(j));
                    if (gap < 0.0) {
                        if (touching.insert(key).second) {
                            ++out.ourContacts;
                            out.teammateContacts += a.robot.team == b.robot.team ? 1 : 0;
                            const auto last = lastContact.find(key);
                            if (last == lastContact.end() || t.time_s - last->second > 0.5) {
                                ++out.contactEpisodes;
                                const bool aOurs = a.robot.team == Team::Blue;
                                const auto &o = aOurs ? a : b, &x = aOurs ? b : a;
                                const Eigen::Vector2d towards = (x.position_m - o.position_m).normalized();
                                CrowdContact c;
                                c.time_s = t.time_s - start;
                                c.ours = o.robot;
                                c.other = x.robot;
                                // Before the contact (the step that touches has the bodies' push in it).
                                const auto earlier = [&](RobotId id, const Eigen::Vector2d &fallback) {
                                    const auto it = previousVelocity.find(id);
                                    return it == previousVelocity.end() ? fallback : it->second;
                                };
                                c.oursVelocity_mps = earlier(o.robot, o.velocity_mps);
                                c.otherVelocity_mps = earlier(x.robot, x.velocity_mps);
                                c.oursClosing_mps = c.oursVelocity_mps.dot(towards);
                                c.otherClosing_mps = -c.otherVelocity_mps.dot(towards);
                                if (x.robot.team == Team::Yellow && lastTurn.count(x.robot.id))
                                    c.sinceOtherTurned_s = t.time_s - lastTurn[x.robot.id];
                                if (oursState.count(o.robot.id))
                                    c.oursState = oursState[o.robot.id];
                                if (x.robot.team == Team::Yellow) {
                                    std::vector<size_t> opponents;
                                    for (size_t q = 0; q < t.robots.size(); ++q)
                                        if (t.robots[q].robot.team == Team::Yellow)
                                            opponents.push_back(q);
                                    c.certainFor_s = certainContactFor(history, history.size() - 1, aOurs ? i : j, opponents, R,
                                                                       proofAcceleration_mps2);
                                    for (size_t e = 0; e < 4; ++e)
                                        c.escape[e] = escapeExisted(history, history.size() - 1, aOurs ? i : j,
                                                                    CrowdContact::kEscapeLeads_s[e], R, kEscapeAcceleration_mps2,
                                                                    kEscapeSpeed_mps);
                                }
                                {
                                    std::deque<CrowdFrame> pick;
                                    const size_t nf = frames.size();
                                    for (const size_t lag : {1, 2, 3, 5, 8, 12, 18, 24, 36})
                                        if (lag <= nf)
                                            pick.push_front(frames[nf - lag]);
                                    c.trace = traceContact(pick, t.time_s, o.robot, x.robot, o.position_m, x.position_m);
                                }
                                out.contacts.push_back(c);
                            }
                            out.maxContactSpeed_mps =
                                std::max(out.maxContactSpeed_mps, (a.velocity_mps - b.velocity_mps).norm());
                        }
                        lastContact[key] = t.time_s;
                    } else {
                        touching.erase(key);
                    }
                }
        }
        const auto snap = engine.snapshot();
        const sim::WorldTruth t = session->truth();
        if (!snap || snap->cycle == lastCycle)
            continue;
        lastCycle = snap->cycle;
        out.safety_us.push_back(snap->timings.safety_us);
        {
            const loop::SafetyStage::Config sc = safety ? *safety : loop::SafetyStage::Config{};
            motion::ReciprocalAvoidance::Params p = sc.avoidance;
            p.robotRadius_m = R;
            p.maxSpeed_mps = config.trajectoryLimits.maxSpeed_mps;
            p.acceleration_mps2 = config.trajectoryLimits.maxDeceleration_mps2;
            p.teammates = sc.avoidTeammates;
            p.others = sc.avoidOthers;
            std::vector<motion::ReciprocalAvoidance::Body> bodies;
            for (const auto &r : snap->predicted.robots) {
                motion::ReciprocalAvoidance::Body b;
                b.position_m = r.position_m;
                b.velocity_mps = r.velocity_mps;
                const auto *st = snap->robot(r.robot);
                if (st) { // arrived or not, ours are commanded (holding: at rest)
                    if (st->plan && st->plan->trajectory_m.size() > 1 && !st->arrived)
                        b.command_mps = (st->plan->trajectory_m[1] - st->plan->trajectory_m[0]) / loop::PlanStatus::kSample_s;
                    b.driven = true;
                }
                bodies.push_back(b);
            }
            const double cpu0 = threadCpuTime_us();
            motion::ReciprocalAvoidance(p).apply(bodies);
            out.avoidanceCpu_us.push_back(threadCpuTime_us() - cpu0);
        }
        // Plan tracking: where the plan put each robot one frame ahead vs where it was.
        for (auto it = pendingPlans.begin(); it != pendingPlans.end();) {
            if (it->first > t.time_s + 1e-9) {
                ++it;
                continue;
            }
            for (int i = 0; i < n; ++i)
                for (const auto &r : t.robots)
                    if (r.robot == RobotId{Team::Blue, i} && it->second[static_cast<size_t>(i)].allFinite())
                        trackingErrors.push_back((r.position_m - it->second[static_cast<size_t>(i)]).norm());
            it = pendingPlans.erase(it);
        }
        {
            CrowdFrame f;
            f.planStart_s = snap->tracked.time_s + snap->predictionHorizon_s;
            for (const auto &r : snap->predicted.robots)
                f.predicted[r.robot] = {r.position_m, r.velocity_mps};
            for (const auto &r : snap->robots)
                if (r.plan && !r.arrived)
                    f.plans[r.robot] = {loop::planStateName(r.plan->state), r.plan->trajectory_m};
            for (const auto &r : snap->robots)
                if (r.plan && !r.plan->trajectory_m.empty())
                    f.toGoal_m[r.robot] = (r.plan->goal_m - r.plan->trajectory_m.front()).norm();
            frames.push_back(std::move(f));
            if (frames.size() > kTraceFrames)
                frames.pop_front();
        }
        std::vector<Eigen::Vector2d> planned(static_cast<size_t>(n), Eigen::Vector2d::Constant(std::nan("")));
        for (int i = 0; i < n; ++i) {
            const auto *r = snap->robot(RobotId{Team::Blue, i});
            if (!r)
                continue;
            if (r->arrived)
                firstArrived.try_emplace(i, t.time_s - start);
            oursState[i] = r->arrived ? "arrived" : r->plan ? loop::planStateName(r->plan->state) : "goto";
            // The plan starts at the predicted state (capture + horizon); its
            // sample one 50 ms step later is compared with the truth then.
            if (r->plan && r->plan->trajectory_m.size() > 1 && !r->arrived)
                planned[static_cast<size_t>(i)] = r->plan->trajectory_m[1];
        }
        pendingPlans.push_back({snap->tracked.time_s + snap->predictionHorizon_s + loop::PlanStatus::kSample_s, planned});
        for (const auto &r : t.robots) {
            if (r.robot.team != Team::Blue)
                continue;
            const auto *st = snap->robot(r.robot);
            auto &[where, since] = still.try_emplace(r.robot.id, r.position_m, t.time_s).first->second;
            if ((r.position_m - where).norm() > 0.05 || (st && st->arrived)) {
                where = r.position_m;
                since = t.time_s;
            }
            if (!firstArrived.count(r.robot.id))
                out.longestStuck_s = std::max(out.longestStuck_s, t.time_s - since);
        }
    }
    out.arrived = static_cast<int>(firstArrived.size());
    if (out.arrived == n)
        for (const auto &[id, at] : firstArrived)
            out.allArrived_s = std::max(out.allArrived_s, at);
    if (!trackingErrors.empty()) {
        std::sort(trackingErrors.begin(), trackingErrors.end());
        out.planTrackingP99_m = trackingErrors[static_cast<size_t>(0.99 * double(trackingErrors.size() - 1))];
    }
    return out;
}

} // namespace ssl::testing
