#include "motion/ReciprocalAvoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;
// A pair already closer than the margin may not get closer than it is (less
// this, so a pair holding its gap is admissible).
constexpr double kHoldTolerance_m = 1e-4;
// Slower others (standing, nudged) keep the plain margin: their prediction
// is not the turn of a robot under way, and a robot next to one keeps its place.
constexpr double kGrowthFromSpeed_mps = 0.3;

// Distance from the origin to the segment a → b.
double segmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d e = b - a;
    const double ee = e.squaredNorm();
    const double s = ee > 0.0 ? std::clamp(-a.dot(e) / ee, 0.0, 1.0) : 0.0;
    return (a + s * e).norm();
}

// The smallest (centre distance − 2R − required) of two sampled motions,
// the required gap growing from required0 by growth_m per step but never
// above what the pair has now (less the tolerance): a pair already close
// (a robot standing by an opponent) holds its gap, it is not pushed apart.
double slackBetween(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b, double R,
                    double required0, double growth_m, bool capped = true)
{
    if (a.empty() || b.empty())
        return std::numeric_limits<double>::infinity();
    const auto at = [](const std::vector<Eigen::Vector2d> &x, size_t k) { return x[std::min(k, x.size() - 1)]; };
    const double cap = capped ? std::max(required0, (b.front() - a.front()).norm() - 2.0 * R - kHoldTolerance_m)
                              : std::numeric_limits<double>::infinity();
    const size_t n = std::max(a.size(), b.size());
    double best = (b.front() - a.front()).norm() - 2.0 * R - required0;
    for (size_t k = 1; k < n; ++k)
        best = std::min(best, segmentDistance(at(b, k - 1) - at(a, k - 1), at(b, k) - at(a, k)) - 2.0 * R -
                                  std::min(required0 + growth_m * double(k), cap));
    return best;
}

// How far two sampled motions come below the required gap (as slackBetween:
// growing, capped at what the pair has now), summed over the steps after now.
double depthBetween(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b, double R,
                    double required0, double growth_m, bool capped = true)
{
    if (a.empty() || b.empty())
        return 0.0;
    const auto at = [](const std::vector<Eigen::Vector2d> &x, size_t k) { return x[std::min(k, x.size() - 1)]; };
    const double cap = capped ? std::max(required0, (b.front() - a.front()).norm() - 2.0 * R - kHoldTolerance_m)
                              : std::numeric_limits<double>::infinity();
    const size_t n = std::max(a.size(), b.size());
    double depth = 0.0;
    for (size_t k = 1; k < n; ++k)
        depth += std::max(0.0, std::min(required0 + growth_m * double(k), cap) + 2.0 * R -
                                   segmentDistance(at(b, k - 1) - at(a, k - 1), at(b, k) - at(a, k)));
    return depth;
}

} // namespace

Eigen::Vector2d ReciprocalAvoidance::clampSpeed(const Eigen::Vector2d &v) const
{
    const double s = v.norm();
    return s > m_params.maxSpeed_mps ? Eigen::Vector2d(v * (m_params.maxSpeed_mps / s)) : v;
}

std::vector<Eigen::Vector2d> ReciprocalAvoidance::predict(const Body &body, const Eigen::Vector2d &command_mps,
                                                          bool tail, double window_s) const
{
    const double dt = m_params.step_s;
    const int window = std::max(1, static_cast<int>(std::lround((window_s > 0.0 ? window_s : m_params.window_s) / dt)));
    const int steps = window + (tail ? static_cast<int>(std::lround(m_params.tail_s / dt)) : 0);
    std::vector<Eigen::Vector2d> out;
    out.reserve(static_cast<size_t>(steps) + 1);
    Eigen::Vector2d p = body.position_m, v = body.velocity_mps;
    out.push_back(p);
    if (!body.driven) {
        for (int k = 1; k <= steps; ++k)
            out.push_back(p + v * (k * dt));
        return out;
    }
    // First-order speed loop, its change per step limited by the acceleration.
    const double alpha = 1.0 - std::exp(-dt / m_params.response_s);
    const double maxChange = m_params.acceleration_mps2 * dt;
    for (int k = 1; k <= steps; ++k) {
        const Eigen::Vector2d target = k <= window ? command_mps : Eigen::Vector2d::Zero();
        Eigen::Vector2d dv = (target - v) * alpha;
        if (dv.norm() > maxChange)
            dv *= maxChange / dv.norm();
        const Eigen::Vector2d next = v + dv;
        p += 0.5 * (v + next) * dt;
        v = next;
        out.push_back(p);
    }
    return out;
}

double ReciprocalAvoidance::minimumGap(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b,
                                       double robotRadius_m, double growth_m)
{
    const size_t n = std::max(a.size(), b.size());
    if (a.empty() || b.empty())
        return std::numeric_limits<double>::infinity();
    const auto at = [](const std::vector<Eigen::Vector2d> &x, size_t k) { return x[std::min(k, x.size() - 1)]; };
    double best = (at(b, 0) - at(a, 0)).norm();
    for (size_t k = 1; k < n; ++k) // the segment's closest point counted at its end's (larger) growth
        best = std::min(best, segmentDistance(at(b, k - 1) - at(a, k - 1), at(b, k) - at(a, k)) - growth_m * double(k));
    return best - 2.0 * robotRadius_m;
}

std::vector<ReciprocalAvoidance::Neighbour> ReciprocalAvoidance::neighbours(const std::vector<Body> &bodies,
                                                                           size_t i, double window_s) const
{
    const double R = m_params.robotRadius_m, dt = m_params.step_s;
    const Body &me = bodies[i];
    // What the pair could close at most over the longest check, to skip far ones.
    const double span_s = window_s > 0.0 ? window_s
                                         : std::max(othersWindow(), m_params.window_s + (m_params.brakingTail ? m_params.tail_s : 0.0));
    // Where body i can be t after now under any command: within
    // min(s·t, |v|·t + ½·a·t²) of where it is (its speed never above s).
    const double speed = me.velocity_mps.norm(), topSpeed = std::max(m_params.maxSpeed_mps, speed);
    const auto reachOf = [&](double t) {
        return std::min(topSpeed * t, speed * t + 0.5 * m_params.acceleration_mps2 * t * t);
    };
    std::vector<Neighbour> out;
    for (size_t j = 0; j < bodies.size(); ++j) {
        if (j == i)
            continue;
        const Body &o = bodies[j];
        Neighbour n;
        n.driven = o.driven;
        n.growth_m = o.driven || o.velocity_mps.norm() < kGrowthFromSpeed_mps ? 0.0
                                                                              : m_params.othersGrowth * o.velocity_mps.norm() * dt;
        n.capped = m_params.othersGrowthCapped || n.growth_m <= 0.0;
        const double now = (o.position_m - me.position_m).norm() - 2.0 * R;
        n.required_m = std::min(o.driven ? m_params.margin_m : othersMargin(), now - kHoldTolerance_m);
        const double otherTop = std::max({o.velocity_mps.norm(), o.command_mps.norm(), o.driven ? m_params.maxSpeed_mps : 0.0});
        if (now - n.required_m > (topSpeed + otherTop) * span_s)
            continue;
        if (window_s > 0.0)
            n.path = predict(o, o.command_mps, false, window_s);
        else
            n.path = o.driven ? predict(o, o.command_mps, m_params.brakingTail) : predict(o, o.velocity_mps, false, othersWindow());
        // A lower bound of the gap any command of body i leaves to this path
        // (step by step; between steps the two relative positions lie at most
        // half a step's relative travel from one of them): far enough, it
        // never counts and is not checked candidate by candidate.
        double bound = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < n.path.size(); ++k)
            bound = std::min(bound, (n.path[k] - me.position_m).norm() - reachOf(double(k) * dt) - n.growth_m * double(k));
        bound -= 2.0 * R + 0.5 * (topSpeed + otherTop) * dt + n.growth_m; // a segment counts its end's growth
        if (bound > n.required_m)
            continue;
        n.bound_m = bound - n.required_m;
        out.push_back(std::move(n));
    }
    // The likeliest to fail a candidate first (slackTo stops at its floor).
    std::stable_sort(out.begin(), out.end(), [](const Neighbour &a, const Neighbour &b) { return a.bound_m < b.bound_m; });
    return out;
}

double ReciprocalAvoidance::slackTo(const std::vector<Neighbour> &neighbours, const Body &body,
                                    const Eigen::Vector2d &c, double floor) const
{
    bool anyDriven = false, anyOther = false;
    for (const Neighbour &n : neighbours)
        (n.driven ? anyDriven : anyOther) = true;
    // Ours are checked over the window (and the tail), the others over their
    // window: one prediction when the two are the same.
    const bool same = !m_params.brakingTail && othersWindow() == m_params.window_s;
    std::vector<Eigen::Vector2d> withTail, windowOnly;
    if (anyDriven || (same && anyOther))
        withTail = predict(body, c, m_params.brakingTail);
    if (anyOther && !same)
        windowOnly = predict(body, c, false, othersWindow());
    const std::vector<Eigen::Vector2d> &others = same ? withTail : windowOnly;
    double slack = std::numeric_limits<double>::infinity();
    for (const Neighbour &n : neighbours) {
        slack = std::min(slack, slackBetween(n.driven ? withTail : others, n.path, m_params.robotRadius_m, n.required_m,
                                             n.growth_m, n.capped));
        if (slack <= floor)
            break;
    }
    return slack;
}

double ReciprocalAvoidance::slackOver(const std::vector<Neighbour> &neighbours, const Body &body,
                                      const Eigen::Vector2d &c, double window_s, double floor) const
{
    const std::vector<Eigen::Vector2d> path = predict(body, c, false, window_s);
    double slack = std::numeric_limits<double>::infinity();
    for (const Neighbour &n : neighbours) {
        slack = std::min(slack, slackBetween(path, n.path, m_params.robotRadius_m, n.required_m, n.growth_m, n.capped));
        if (slack <= floor)
            break;
    }
    return slack;
}

double ReciprocalAvoidance::depthTo(const std::vector<Neighbour> &neighbours, const Body &body, const Eigen::Vector2d &c,
                                    double window_s) const
{
    const std::vector<Eigen::Vector2d> path = predict(body, c, false, window_s);
    double depth = 0.0;
    for (const Neighbour &n : neighbours)
        depth += depthBetween(path, n.path, m_params.robotRadius_m, n.required_m, n.growth_m, n.capped);
    return depth;
}

bool ReciprocalAvoidance::resolvePair(std::vector<Body> &bodies, size_t i, size_t j) const
{
    const double R = m_params.robotRadius_m;
    Body &a = bodies[i], &b = bodies[j];
    const double now = (b.position_m - a.position_m).norm() - 2.0 * R;
    const double required = std::min(m_params.margin_m, now - kHoldTolerance_m);
    const bool tail = m_params.brakingTail;
    const auto pairSlack = [&](const Eigen::Vector2d &ca, const Eigen::Vector2d &cb) {
        return minimumGap(predict(a, ca, tail), predict(b, cb, tail), R) - required;
    };
    if (pairSlack(a.command_mps, b.command_mps) >= 0.0)
        return false;
    // The others (not ours) near each of the two, when they count too.
    std::vector<Neighbour> aroundA, aroundB;
    if (m_params.others && m_params.pairsSeeOthers) {
        for (auto &n : neighbours(bodies, i))
            if (!n.driven)
                aroundA.push_back(std::move(n));
        for (auto &n : neighbours(bodies, j))
            if (!n.driven)
                aroundB.push_back(std::move(n));
    }
    const auto slackOf = [&](const Eigen::Vector2d &ca, const Eigen::Vector2d &cb) {
        double s = pairSlack(ca, cb);
        if (!aroundA.empty())
            s = std::min(s, slackTo(aroundA, a, ca));
        if (!aroundB.empty())
            s = std::min(s, slackTo(aroundB, b, cb));
        return s;
    };
    // Candidate changes of the relative command b − a, ring by ring, the
    // directions counted from the current relative command (frame-invariant).
    const Eigen::Vector2d relative = b.command_mps - a.command_mps;
    const Eigen::Vector2d offset = b.position_m - a.position_m;
    const Eigen::Vector2d axis = relative.norm() > 1e-9 ? relative : offset;
    const double base = std::atan2(axis.y(), axis.x());
    Eigen::Vector2d bestA = Eigen::Vector2d::Zero(), bestB = Eigen::Vector2d::Zero(); // both braking
    double bestSlack = slackOf(bestA, bestB);
    for (int r = 1; r <= m_params.rings; ++r) {
        double ringSlack = -std::numeric_limits<double>::infinity();
        Eigen::Vector2d ringA = Eigen::Vector2d::Zero(), ringB = Eigen::Vector2d::Zero();
        for (int d = 0; d < m_params.directions; ++d) {
            const double th = base + 2.0 * kPi * d / m_params.directions;
            const Eigen::Vector2d delta = r * m_params.ringStep_mps * Eigen::Vector2d(std::cos(th), std::sin(th));
            const Eigen::Vector2d ca = clampSpeed(a.command_mps - 0.5 * delta);
            const Eigen::Vector2d cb = clampSpeed(b.command_mps + 0.5 * delta);
            const double s = slackOf(ca, cb);
            if (s > ringSlack) {
                ringSlack = s;
                ringA = ca;
                ringB = cb;
            }
        }
        if (ringSlack >= 0.0) { // the smallest admissible change, the most clearance on its ring
            a.command_mps = ringA;
            b.command_mps = ringB;
            return true;
        }
        if (ringSlack > bestSlack) {
            bestSlack = ringSlack;
            bestA = ringA;
            bestB = ringB;
        }
    }
    a.command_mps = bestA;
    b.command_mps = bestB;
    return true;
}

bool ReciprocalAvoidance::resolveAgainstAll(std::vector<Body> &bodies, size_t i) const
{
    const Eigen::Vector2d wanted = bodies[i].command_mps;
    const std::vector<Neighbour> around = neighbours(bodies, i);
    const auto slack = [&](const Eigen::Vector2d &c, double floor = -std::numeric_limits<double>::infinity()) {
        return slackTo(around, bodies[i], c, floor);
    };
    if (slack(wanted) >= 0.0)
        return false;
    const double base = std::atan2(wanted.y(), wanted.x());
    const auto candidate = [&](int r, int d) -> Eigen::Vector2d {
        if (r == 0)
            return Eigen::Vector2d::Zero();
        const double th = base + 2.0 * kPi * d / m_params.directions;
        return clampSpeed(wanted + r * m_params.ringStep_mps * Eigen::Vector2d(std::cos(th), std::sin(th)));
    };
    // Looking further when the command must change: the nearest candidate
    // that keeps the gap over the longer window too (and the window's).
    if (m_params.changeWindow_s > othersWindow()) {
        const std::vector<Neighbour> far = neighbours(bodies, i, m_params.changeWindow_s);
        const auto farSlack = [&](const Eigen::Vector2d &c, double floor) {
            const double s = slack(c, floor);
            return s <= floor ? s : std::min(s, slackOver(far, bodies[i], c, m_params.changeWindow_s, floor));
        };
        for (int r = 1; r <= m_params.rings; ++r) {
            double ringSlack = -std::numeric_limits<double>::infinity();
            Eigen::Vector2d ringBest = Eigen::Vector2d::Zero();
            for (int d = 0; d < m_params.directions; ++d) {
                const Eigen::Vector2d c = candidate(r, d);
                const double s = farSlack(c, std::max(ringSlack, -1e-12));
                if (s > ringSlack) {
                    ringSlack = s;
                    ringBest = c;
                }
            }
            if (ringSlack >= m_params.changeBuffer_m) {
                bodies[i].command_mps = ringBest;
                return true;
            }
        }
    }
    Eigen::Vector2d best = Eigen::Vector2d::Zero();
    double bestSlack = slack(best);
    // With a buffer: the first admissible ring is remembered, the search goes
    // on for one keeping the buffer.
    bool admissible = false;
    Eigen::Vector2d firstAdmissible = Eigen::Vector2d::Zero();
    for (int r = 1; r <= m_params.rings; ++r) {
        double ringSlack = -std::numeric_limits<double>::infinity();
        Eigen::Vector2d ringBest = Eigen::Vector2d::Zero();
        for (int d = 0; d < m_params.directions; ++d) {
            const Eigen::Vector2d c = candidate(r, d);
            // Only a candidate better than the ring's best so far counts, and
            // (inadmissible) only one better than the best ring so far.
            const double s = slack(c, std::max(ringSlack, std::min(bestSlack, 0.0) - 1e-12));
            if (s > ringSlack) {
                ringSlack = s;
                ringBest = c;
            }
        }
        if (ringSlack >= 0.0 && !admissible) {
            admissible = true;
            firstAdmissible = ringBest;
        }
        if (ringSlack >= m_params.changeBuffer_m) {
            bodies[i].command_mps = ringBest;
            return true;
        }
        if (ringSlack > bestSlack) {
            bestSlack = ringSlack;
            best = ringBest;
        }
    }
    if (admissible) {
        bodies[i].command_mps = firstAdmissible;
        return true;
    }
    if (m_params.fallbackByDepth && !m_params.fallbackBrake) {
        // Nothing keeps the gap: the command that comes least below it, summed
        // over the steps (what no command can change in the first steps is the
        // same for all; what differs is how soon and how far it gets out).
        const double window = fallbackWindow();
        const std::vector<Neighbour> near = window == othersWindow() && !m_params.brakingTail &&
                                                    othersWindow() == m_params.window_s
                                                ? around
                                                : neighbours(bodies, i, window);
        const auto depthOf = [&](const Eigen::Vector2d &c) { return depthTo(near, bodies[i], c, window); };
        best = Eigen::Vector2d::Zero();
        double bestDepth = depthOf(best);
        for (int r = 1; r <= m_params.rings; ++r)
            for (int d = 0; d < m_params.directions; ++d) {
                const Eigen::Vector2d c = candidate(r, d);
                const double depth = depthOf(c);
                if (depth < bestDepth) {
                    bestDepth = depth;
                    best = c;
                }
            }
    }
    bodies[i].command_mps = m_params.fallbackBrake ? Eigen::Vector2d::Zero() : best;
    return true;
}

int ReciprocalAvoidance::apply(std::vector<Body> &bodies) const
{
    std::vector<Eigen::Vector2d> requested;
    for (const Body &b : bodies)
        requested.push_back(b.command_mps);
    if (m_params.teammates)
        for (int pass = 0; pass < m_params.passes; ++pass) {
            bool any = false;
            for (size_t i = 0; i < bodies.size(); ++i)
                for (size_t j = i + 1; j < bodies.size(); ++j)
                    if (bodies[i].driven && bodies[j].driven)
                        any = resolvePair(bodies, i, j) || any;
            if (!any)
                break;
        }
    if (m_params.others)
        for (size_t i = 0; i < bodies.size(); ++i)
            if (bodies[i].driven)
                resolveAgainstAll(bodies, i);
    int changed = 0;
    for (size_t i = 0; i < bodies.size(); ++i)
        changed += bodies[i].command_mps != requested[i] ? 1 : 0;
    return changed;
}

} // namespace ssl::motion
