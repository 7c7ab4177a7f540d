// The trajectory planner (engine/motion/TrajectoryPlanner): planning cost of
// one robot among 21 moving obstacles and of 11 robots per frame (planned in
// priority order against each other's trajectories), against today's
// go-to-point + collision guard measured in the same loop; and time to target
// on random moves on an empty field against the 1-D time-optimal bound and
// against go-to-point driven forward at 60 Hz with the same limits.
// Usage: bench_planner [--smoke]
#include "core/FieldGeometry.h"
#include "motion/CollisionGuard.h"
#include "motion/GoToPoint.h"
#include "motion/TrajectoryPlanner.h"

#include "BenchTimer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace ssl::motion;

namespace {

constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kArrived_m = 0.005;

double nowUs()
{
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Stopwatch
{
    double wall = nowUs(), cpu = threadCpuUs();
    void lap(std::vector<double> &wallOut, std::vector<double> &cpuOut)
    {
        const double w = nowUs(), c = threadCpuUs();
        wallOut.push_back(w - wall);
        cpuOut.push_back(c - cpu);
        wall = w;
        cpu = c;
    }
};

void printTimes(const char *what, const std::vector<double> &wall, const std::vector<double> &cpu, const char *target)
{
    std::printf("  %s: wall median %.1f us, p99 %.1f us, max %.0f us | CPU median %.1f us, p99 %.1f us%s\n", what,
                percentile(wall, 0.5), percentile(wall, 0.99), percentile(wall, 1.0), percentile(cpu, 0.5),
                percentile(cpu, 0.99), target);
}

// An opponent (or teammate) wandering at constant velocity, bouncing off the field lines.
struct Mover
{
    Eigen::Vector2d p, v;
    void step(double dt, double hx, double hy, std::mt19937 &rng)
    {
        p += v * dt;
        if (std::abs(p.x()) > hx)
            v.x() = -v.x();
        if (std::abs(p.y()) > hy)
            v.y() = -v.y();
        if (rng() % 120 == 0) { // a new heading now and then
            std::uniform_real_distribution<double> u(-1.5, 1.5);
            v = {u(rng), u(rng)};
        }
    }
};

Eigen::Vector2d randomPoint(std::mt19937 &rng, double hx, double hy)
{
    std::uniform_real_distribution<double> ux(-hx, hx), uy(-hy, hy);
    return {ux(rng), uy(rng)};
}

// A goal a skill could give: inside the field, outside both defense areas
// (with their margin) and the goal walls.
Eigen::Vector2d randomGoal(std::mt19937 &rng, double hx, double hy, const ObstacleSet &field, double radius)
{
    for (;;) {
        const Eigen::Vector2d p = randomPoint(rng, hx, hy);
        if (field.clearance(p, 0.0, radius) > 0.0)
            return p;
    }
}

double restTime(double d, double v, double aAcc, double aDec)
{
    const double vp = std::sqrt(2.0 * aAcc * aDec * d / (aAcc + aDec));
    if (vp <= v)
        return vp / aAcc + vp / aDec;
    return v / aAcc + v / aDec + (d - v * v / (2.0 * aAcc) - v * v / (2.0 * aDec)) / v;
}

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const ssl::FieldGeometry field = ssl::FieldGeometry::divisionB();
    const double hx = field.halfLength() - 0.3, hy = field.halfWidth() - 0.3;
    ObstacleSet::FieldOptions fieldOptions;
    std::printf("CPU: %s\n", cpuModel().c_str());

    // --- 1. one robot among 21 moving obstacles -------------------------------------------
    {
        const int frames = smoke ? 300 : 30000;
        std::mt19937 rng(2026);
        std::vector<Mover> movers(21);
        for (Mover &m : movers) {
            m.p = randomPoint(rng, hx, hy);
            std::uniform_real_distribution<double> u(-1.5, 1.5);
            m.v = {u(rng), u(rng)};
        }
        ObstacleSet fieldOnly;
        fieldOnly.addField(field, fieldOptions);
        TrajectoryPlanner planner(7);
        const double radius = planner.config().robotRadius_m + planner.config().safetyMargin_m;
        TrajectoryPlanner::Request r;
        r.position_m = {-3.0, 0.0};
        r.goal_m = {3.0, 0.0};
        r.latency_s = 0.05;
        GoToPoint gtp;
        const CollisionGuard guard;
        std::vector<double> planUs, planCpuUs, baselineUs, baselineCpuUs, candidates;
        int states[3] = {0, 0, 0};
        int brakingSoon = 0, brakingStill = 0; // braking: direct hit within 0.3 s; robot (nearly) standing
        for (int f = 0; f < frames; ++f) {
            for (Mover &m : movers)
                m.step(kFrame_s, hx, hy, rng);
            ObstacleSet o;
            o.addField(field, fieldOptions);
            for (const Mover &m : movers)
                o.addMovingCircle({m.p, m.v, 0.09, 0.1, 0.0, 0.0});
            Stopwatch watch;
            const auto plan = planner.plan(r, o);
            watch.lap(planUs, planCpuUs);
            // Baseline: go-to-point + the reactive guard against the same 21 robots.
            std::vector<CollisionGuard::Body> bodies;
            bodies.reserve(22);
            const auto c = gtp.step({r.position_m, 0.0}, {r.goal_m, 0.0}, kFrame_s);
            bodies.push_back({r.position_m, c.fieldVelocity_mps, true});
            for (const Mover &m : movers)
                bodies.push_back({m.p, m.v, false});
            guard.apply(bodies);
            watch.lap(baselineUs, baselineCpuUs);
            candidates.push_back(plan.candidatesChecked);
            ++states[static_cast<int>(plan.state)];
            if (plan.state == TrajectoryPlanner::State::Braking) {
                brakingSoon += plan.directHit && plan.directHit->time_s < 0.3 ? 1 : 0;
                brakingStill += r.velocity_mps.norm() < 0.1 ? 1 : 0;
            }
            r.position_m = plan.trajectory.position(kFrame_s);
            r.velocity_mps = plan.trajectory.velocity(kFrame_s);
            if ((r.position_m - r.goal_m).norm() < 0.05 || f % 300 == 299) {
                r.goal_m = randomGoal(rng, hx, hy, fieldOnly, radius);
                gtp.retarget();
            }
        }
        std::printf("\n1 robot among 21 moving obstacles (+ defense areas, goal walls, boundary), %d frames\n", frames);
        printTimes("planner per replan", planUs, planCpuUs, " (target: median <= 30, p99 <= 100)");
        std::printf("  states: direct %d, detour %d, braking %d (of which: direct path hit within 0.3 s %d, robot standing %d);"
                    " trajectories checked per replan: median %.0f, p99 %.0f\n",
                    states[0], states[1], states[2], brakingSoon, brakingStill, percentile(candidates, 0.5),
                    percentile(candidates, 0.99));
        printTimes("baseline, go-to-point + collision guard (same frames)", baselineUs, baselineCpuUs, "");
        std::printf("  planner / baseline (CPU median): %.0fx\n",
                    percentile(planCpuUs, 0.5) / std::max(1e-3, percentile(baselineCpuUs, 0.5)));
    }

    // --- 2. eleven robots per frame, priority order --------------------------------------------
    {
        const int frames = smoke ? 100 : 6000;
        std::mt19937 rng(11);
        std::vector<Mover> opponents(11);
        for (Mover &m : opponents) {
            m.p = randomPoint(rng, hx, hy);
            std::uniform_real_distribution<double> u(-1.5, 1.5);
            m.v = {u(rng), u(rng)};
        }
        ObstacleSet fieldOnly;
        fieldOnly.addField(field, fieldOptions);
        const double radius = TrajectoryPlanner::Config{}.robotRadius_m + TrajectoryPlanner::Config{}.safetyMargin_m;
        std::vector<TrajectoryPlanner> planners;
        std::vector<TrajectoryPlanner::Request> robots(11);
        for (int i = 0; i < 11; ++i) {
            planners.emplace_back(static_cast<std::uint32_t>(100 + i));
            robots[static_cast<size_t>(i)].position_m = randomGoal(rng, hx, hy, fieldOnly, radius);
            robots[static_cast<size_t>(i)].goal_m = randomGoal(rng, hx, hy, fieldOnly, radius);
            robots[static_cast<size_t>(i)].latency_s = 0.05;
        }
        std::vector<double> frameUs, frameCpuUs, robotUs, robotCpuUs;
        int states[3] = {0, 0, 0};
        std::vector<TrajectoryPlanner::Plan> plans(11);
        for (int f = 0; f < frames; ++f) {
            for (Mover &m : opponents)
                m.step(kFrame_s, hx, hy, rng);
            Stopwatch frameWatch;
            for (size_t i = 0; i < 11; ++i) {
                Stopwatch robotWatch;
                ObstacleSet o;
                fieldOptions.ownDefenseArea = i != 0; // robot 0 is the goalie
                o.addField(field, fieldOptions);
                for (const Mover &m : opponents)
                    o.addMovingCircle({m.p, m.v, 0.09, 0.1, 0.0, 0.0});
                for (size_t j = 0; j < 11; ++j) {
                    if (j < i)
                        o.addTrajectory({plans[j].trajectory, 0.09}); // planned earlier this frame
                    else if (j > i)
                        o.addMovingCircle({robots[j].position_m, robots[j].velocity_mps, 0.09, 0.0, 0.0, 0.0});
                }
                plans[i] = planners[i].plan(robots[i], o);
                robotWatch.lap(robotUs, robotCpuUs);
                ++states[static_cast<int>(plans[i].state)];
            }
            frameWatch.lap(frameUs, frameCpuUs);
            for (size_t i = 0; i < 11; ++i) {
                robots[i].position_m = plans[i].trajectory.position(kFrame_s);
                robots[i].velocity_mps = plans[i].trajectory.velocity(kFrame_s);
                if ((robots[i].position_m - robots[i].goal_m).norm() < 0.05 || (f + 37 * int(i)) % 400 == 0)
                    robots[i].goal_m = randomGoal(rng, hx, hy, fieldOnly, radius);
            }
        }
        fieldOptions.ownDefenseArea = true;
        std::printf("\n11 robots per frame (11 moving opponents, earlier robots' trajectories), %d frames\n", frames);
        printTimes("per frame, 11 robots", frameUs, frameCpuUs, " (target: p99 <= 500)");
        printTimes("per robot, incl. its obstacle set", robotUs, robotCpuUs, "");
        std::printf("  states: direct %d, detour %d, braking %d\n", states[0], states[1], states[2]);
    }

    // --- 3. time to target on an empty field ----------------------------------------------------
    // From rest (straight moves: the 1-D bound is known) and from a random
    // start velocity (0.5–3 m/s in any direction: a new target mid-move).
    for (const bool movingStart : {false, true}) {
        const int pairs = smoke ? 40 : 1000;
        std::mt19937 rng(movingStart ? 6 : 5);
        TrajectoryLimits L;
        L.maxSpeed_mps = 3.0;
        L.maxAcceleration_mps2 = 4.0;
        L.maxDeceleration_mps2 = 4.0; // go-to-point brakes within its acceleration limit: same limits for both
        MotionLimits g;
        g.maxSpeed_mps = L.maxSpeed_mps;
        g.maxAcceleration_mps2 = L.maxAcceleration_mps2;
        std::vector<double> vsBound, closedVsBound;
        struct GtpStats
        {
            std::vector<double> vsBound, vsPlanner, overshoot;
            int timeouts = 0;
        } gtpStats[2];
        for (int k = 0; k < pairs; ++k) {
            const Eigen::Vector2d a = randomPoint(rng, field.halfLength(), field.halfWidth());
            const Eigen::Vector2d b = randomPoint(rng, field.halfLength(), field.halfWidth());
            std::uniform_real_distribution<double> heading(-M_PI, M_PI), speed(0.5, 3.0);
            const double h = heading(rng), s0 = speed(rng);
            const Eigen::Vector2d v0 = movingStart ? Eigen::Vector2d(s0 * std::cos(h), s0 * std::sin(h)) : Eigen::Vector2d(0, 0);
            const double bound = restTime((b - a).norm(), L.maxSpeed_mps, L.maxAcceleration_mps2, L.maxDeceleration_mps2);
            if (!movingStart)
                vsBound.push_back(Trajectory2D(a, v0, b, L).totalTime() / bound);
            // Both robots are simulated for the rest bound + 4 s; "time to target"
            // is the last time the robot is farther than 5 mm from the goal
            // (so arriving at speed and overshooting does not count as arrived).
            const int simFrames = static_cast<int>(std::ceil((bound + 4.0) / kFrame_s));
            // The planner replanned every frame, the robot following the plan exactly.
            TrajectoryPlanner planner(1);
            TrajectoryPlanner::Request r;
            r.position_m = a;
            r.velocity_mps = v0;
            r.goal_m = b;
            r.limits = L;
            double tPlan = 0.0;
            for (int f = 0; f < simFrames; ++f) {
                const auto plan = planner.plan(r, ObstacleSet{});
                r.position_m = plan.trajectory.position(kFrame_s);
                r.velocity_mps = plan.trajectory.velocity(kFrame_s);
                if ((r.position_m - b).norm() >= kArrived_m)
                    tPlan = (f + 1) * kFrame_s;
            }
            closedVsBound.push_back(tPlan / bound);
            // Go-to-point: each 60 Hz command reached within the acceleration
            // limit it was made for (the robot's velocity ramps from the last
            // command to the new one over the frame: trapezoidal integration).
            // Twice: braking curve at the full 4 m/s² and at its default share (2/3).
            for (int variant = 0; variant < 2; ++variant) {
                MotionLimits gv = g;
                gv.maxDeceleration_mps2 = variant == 0 ? g.maxAcceleration_mps2 : g.maxAcceleration_mps2 * 2.0 / 3.0;
                GoToPoint gtp(gv);
                gtp.reset(v0);
                Eigen::Vector2d p = a, v = v0;
                double tG = 0.0, overshoot = 0.0;
                const Eigen::Vector2d dir = (b - a).normalized();
                for (int f = 0; f < simFrames; ++f) {
                    const auto c = gtp.step({p, 0.0}, {b, 0.0}, kFrame_s);
                    p += 0.5 * (v + c.fieldVelocity_mps) * kFrame_s;
                    v = c.fieldVelocity_mps;
                    overshoot = std::max(overshoot, (p - b).dot(dir));
                    if ((p - b).norm() >= kArrived_m)
                        tG = (f + 1) * kFrame_s;
                }
                GtpStats &st = gtpStats[variant];
                if (tG >= (simFrames - 1) * kFrame_s)
                    ++st.timeouts;
                st.vsBound.push_back(tG / bound);
                st.vsPlanner.push_back(tG / tPlan);
                st.overshoot.push_back(overshoot);
            }
        }
        std::printf("\n%d random start/goal pairs %s on an empty Division B field, 3 m/s, 4 m/s^2 (both ways)\n", pairs,
                    movingStart ? "from a random velocity (0.5-3 m/s, any direction)" : "from rest");
        if (!movingStart) {
            std::printf("  trajectory time / 1-D time-optimal bound: median %.4f, max %.4f (target: within 2 %%)\n",
                        percentile(vsBound, 0.5), percentile(vsBound, 1.0));
            std::printf("  planner replanned at 60 Hz, time to target / bound: median %.4f, p99 %.4f (within 5 mm)\n",
                        percentile(closedVsBound, 0.5), percentile(closedVsBound, 0.99));
        }
        const char *names[2] = {"go-to-point, braking curve 4 m/s^2", "go-to-point, braking curve 2.67 m/s^2 (its default 2/3)"};
        for (int variant = 0; variant < 2; ++variant) {
            const GtpStats &st = gtpStats[variant];
            std::printf("  %s:\n", names[variant]);
            if (!movingStart)
                std::printf("    time to target / bound: median %.3f, p10 %.3f, p90 %.3f\n", percentile(st.vsBound, 0.5),
                            percentile(st.vsBound, 0.1), percentile(st.vsBound, 0.9));
            std::printf("    time to target / planner's: median %.3f, p10 %.3f, p90 %.3f (planner %.0f %% less time at the median)\n",
                        percentile(st.vsPlanner, 0.5), percentile(st.vsPlanner, 0.1), percentile(st.vsPlanner, 0.9),
                        100.0 * (1.0 - 1.0 / percentile(st.vsPlanner, 0.5)));
            std::printf("    overshoot past the goal: median %.1f mm, max %.1f mm; not settled within the run: %d\n",
                        1000.0 * percentile(st.overshoot, 0.5), 1000.0 * percentile(st.overshoot, 1.0), st.timeouts);
        }
    }
    return 0;
}
