#include "ai/plays/PlayGeometry.h"

#include "ai/skills/GoalWindow.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ssl::ai {

namespace {
Eigen::Vector2d closestOnSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 1e-12 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

// The point of the polyline a → path[0] → path[1] … nearest to p, and the
// unit normal of its segment (fallback when the polyline is a point).
Eigen::Vector2d closestOnPath(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const std::vector<Eigen::Vector2d> &path,
                              Eigen::Vector2d *normal, const Eigen::Vector2d &fallback)
{
    Eigen::Vector2d best = a;
    double bestD = (p - a).norm();
    *normal = fallback;
    Eigen::Vector2d from = a;
    for (const Eigen::Vector2d &to : path) {
        const Eigen::Vector2d q = closestOnSegment(p, from, to);
        const double d = (p - q).norm();
        const Eigen::Vector2d seg = to - from;
        if (d < bestD - 1e-9 || (d <= bestD + 1e-9 && seg.norm() > 1e-6 && *normal == fallback)) {
            best = q;
            bestD = d;
            if (seg.norm() > 1e-6)
                *normal = Eigen::Vector2d(-seg.y(), seg.x()).normalized();
        }
        from = to;
    }
    return best;
}

// Push p out of the circle around c (radius r), away from c (or along `fallback` when on it).
Eigen::Vector2d pushOut(const Eigen::Vector2d &p, const Eigen::Vector2d &c, double r, const Eigen::Vector2d &fallback)
{
    const Eigen::Vector2d d = p - c;
    if (d.norm() >= r)
        return p;
    const Eigen::Vector2d u = d.norm() > 1e-6 ? Eigen::Vector2d(d.normalized()) : fallback;
    return c + u * r;
}
} // namespace

Eigen::Vector2d PlayGeometry::defenseEdge(const Eigen::Vector2d &towards, double grow) const
{
    const FieldGeometry &f = *m_view.field;
    const Eigen::Vector2d goal = m_view.ourGoal();
    Eigen::Vector2d d = towards - goal;
    // Never behind the goal line.
    if (d.x() * -m_view.ourGoalSign() < 0.05)
        d.x() = -m_view.ourGoalSign() * 0.05;
    d.normalize();
    const double depth = f.defenseAreaDepth_m + grow;
    const double halfW = 0.5 * f.defenseAreaWidth_m + grow;
    const double tx = std::abs(d.x()) > 1e-9 ? depth / std::abs(d.x()) : 1e9;
    const double ty = std::abs(d.y()) > 1e-9 ? halfW / std::abs(d.y()) : 1e9;
    return goal + d * std::min(tx, ty);
}

Eigen::Vector2d PlayGeometry::legalise(Eigen::Vector2d p, const Constraints &c) const
{
    const Eigen::Vector2d wanted = p;
    p = project(p, c);
    if (legal(p, c, -kSearchSlack_m))
        return p;
    // The projections fight (a ball next to a defense area, in a corner):
    // the nearest point on rings around the wanted one that meets them all.
    for (double r = kSearchStep_m; r <= kMaxSearch_m + 1e-9; r += kSearchStep_m)
        for (int k = 0; k < kSearchAngles; ++k) {
            const double a = 2.0 * M_PI * k / kSearchAngles;
            const Eigen::Vector2d q = wanted + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (legal(q, c, -kSearchSlack_m))
                return q;
        }
    return p;
}

Eigen::Vector2d PlayGeometry::legaliseApart(const Eigen::Vector2d &wanted, const Constraints &c, const Eigen::Vector2d *taken,
                                            std::size_t count, double gap) const
{
    const auto apart = [&](const Eigen::Vector2d &q) {
        for (std::size_t i = 0; i < count; ++i)
            if ((q - taken[i]).norm() < gap)
                return false;
        return true;
    };
    const Eigen::Vector2d p = legalise(wanted, c);
    if (apart(p))
        return p;
    for (double r = kSearchStep_m; r <= kMaxSearch_m + 1e-9; r += kSearchStep_m)
        for (int k = 0; k < kSearchAngles; ++k) {
            const double a = 2.0 * M_PI * k / kSearchAngles;
            const Eigen::Vector2d q = p + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (apart(q) && legal(q, c, -kSearchSlack_m))
                return q;
        }
    return p;
}

Eigen::Vector2d PlayGeometry::project(Eigen::Vector2d p, const Constraints &c) const
{
    const FieldGeometry &f = *m_view.field;
    const double R = m_view.robot.radius_m;
    const double s = m_view.ourGoalSign();
    const Eigen::Vector2d towardsOurHalf(s, 0.0);
    for (int round = 0; round < 4; ++round) {
        if (c.insideField) {
            p.x() = std::clamp(p.x(), -f.halfLength() + R + kFieldMargin_m, f.halfLength() - R - kFieldMargin_m);
            p.y() = std::clamp(p.y(), -f.halfWidth() + R + kFieldMargin_m, f.halfWidth() - R - kFieldMargin_m);
        } else {
            p.x() = std::clamp(p.x(), -f.wallX() + R + kWallMargin_m, f.wallX() - R - kWallMargin_m);
            p.y() = std::clamp(p.y(), -f.wallY() + R + kWallMargin_m, f.wallY() - R - kWallMargin_m);
        }
        if (c.ownHalf && p.x() * s < R + kHalfMargin_m)
            p.x() = s * (R + kHalfMargin_m);
        if (c.outsideCentreCircle)
            p = pushOut(p, Eigen::Vector2d::Zero(), f.centerCircleRadius_m + R + kHalfMargin_m, towardsOurHalf);
        if (c.ball && c.behindBall_m) {
            // x measured towards the goal the ball is kicked at.
            const double limit = c.ball->x() * c.behindGoalSign - *c.behindBall_m - R;
            if (p.x() * c.behindGoalSign > limit)
                p.x() = limit * c.behindGoalSign;
        }
        // Out of both defense areas (the goalie may be in ours).
        for (const bool ours : {true, false}) {
            if (ours && c.ownDefenseAreaAllowed)
                continue;
            const double m = kDefenseMargin_m + R;
            if (!m_view.inDefenseArea(p, ours, m))
                continue;
            const double gs = ours ? s : -s;
            const double frontX = gs * (f.halfLength() - f.defenseAreaDepth_m - m);
            const double sideY = 0.5 * f.defenseAreaWidth_m + m;
            // The nearest of the front edge and the two side edges.
            const double toFront = std::abs(p.x() - frontX);
            const double toSide = sideY - std::abs(p.y());
            if (toFront <= toSide)
                p.x() = frontX;
            else
                p.y() = (p.y() >= 0.0 ? 1.0 : -1.0) * sideY;
        }
        if (c.ball) {
            const double r = c.ballDistance_m + R + kBallMargin_m;
            const Eigen::Vector2d away = Eigen::Vector2d(s, 0.0);
            if (!c.path.empty()) {
                Eigen::Vector2d normal;
                const Eigen::Vector2d q = closestOnPath(p, *c.ball, c.path, &normal, away);
                p = pushOut(p, q, r, normal);
            } else {
                p = pushOut(p, *c.ball, r, away);
            }
        }
    }
    return p;
}

bool PlayGeometry::legal(const Eigen::Vector2d &p, const Constraints &c, double slack) const
{
    const FieldGeometry &f = *m_view.field;
    const double R = m_view.robot.radius_m;
    const double s = m_view.ourGoalSign();
    if (c.insideField && (std::abs(p.x()) > f.halfLength() - R + slack || std::abs(p.y()) > f.halfWidth() - R + slack))
        return false;
    if (!c.insideField && (std::abs(p.x()) > f.wallX() - R + slack || std::abs(p.y()) > f.wallY() - R + slack))
        return false;
    if (c.ownHalf && p.x() * s < R - slack)
        return false;
    if (c.outsideCentreCircle && p.norm() < f.centerCircleRadius_m + R - slack)
        return false;
    if (c.ball && c.behindBall_m && p.x() * c.behindGoalSign > c.ball->x() * c.behindGoalSign - *c.behindBall_m - R + slack)
        return false;
    if (!c.ownDefenseAreaAllowed && m_view.inDefenseArea(p, true, R + c.ownDefenseAreaMargin_m - slack))
        return false;
    if (m_view.inDefenseArea(p, false, R + c.theirDefenseAreaDistance_m - slack))
        return false;
    if (c.ball && ballGap(p, c) < c.ballDistance_m - slack)
        return false;
    return true;
}

Eigen::Vector2d PlayGeometry::awayFromBall(const Eigen::Vector2d &p, const Constraints &c) const
{
    const Eigen::Vector2d fallback(m_view.ourGoalSign(), 0.0);
    if (!c.ball)
        return fallback;
    Eigen::Vector2d normal;
    const Eigen::Vector2d d = p - closestOnPath(p, *c.ball, c.path, &normal, fallback);
    return d.norm() > 1e-6 ? Eigen::Vector2d(d.normalized()) : normal;
}

double PlayGeometry::ballGap(const Eigen::Vector2d &p, const Constraints &c) const
{
    if (!c.ball)
        return std::numeric_limits<double>::infinity();
    Eigen::Vector2d normal;
    const Eigen::Vector2d q = closestOnPath(p, *c.ball, c.path, &normal, Eigen::Vector2d::UnitX());
    return (p - q).norm() - m_view.robot.radius_m;
}

std::vector<Eigen::Vector2d> PlayGeometry::defenders(int n, const Eigen::Vector2d &ball) const
{
    std::vector<Eigen::Vector2d> out;
    if (n <= 0)
        return out;
    const double R = m_view.robot.radius_m;
    const Eigen::Vector2d centre = defenseEdge(ball, kDefenseMargin_m + R);
    Eigen::Vector2d u = ball - m_view.ourGoal();
    u = u.norm() > 1e-6 ? Eigen::Vector2d(u.normalized()) : Eigen::Vector2d(-m_view.ourGoalSign(), 0.0);
    const Eigen::Vector2d across(-u.y(), u.x());
    const double spacing = 2.0 * R + 0.04;
    for (int k = 0; k < n; ++k) {
        const double off = (k - 0.5 * (n - 1)) * spacing;
        // Each slides along the edge: the point of the grown area in its own direction.
        out.push_back(defenseEdge(centre + across * off, kDefenseMargin_m + R));
    }
    return out;
}

std::vector<Eigen::Vector2d> PlayGeometry::supporters(int n, const Eigen::Vector2d &ball, bool ownHalf, RobotId passer,
                                                      const std::vector<Eigen::Vector2d> &kept) const
{
    std::vector<Eigen::Vector2d> out;
    if (n <= 0)
        return out;
    const FieldGeometry &f = *m_view.field;
    const double a = ownHalf ? -1.0 : 1.0; // along the attack direction
    // A fixed grid of candidates (no allocation beyond the result).
    constexpr int kCols = 3, kRows = 5;
    std::array<std::pair<double, Eigen::Vector2d>, kCols * kRows> cand;
    int m = 0;
    for (int i = 0; i < kCols; ++i)
        for (int j = 0; j < kRows; ++j) {
            const double fx = ownHalf ? 0.25 + 0.22 * i : 0.12 + 0.26 * i; // share of the half length
            const double fy = -0.8 + 0.4 * j;                              // share of the half width
            // Not at their defense area's front (Division A's deepest column
            // would be 0.27 m from it): a supporter passing by in STOP on a
            // detour would be in the rules' 0.2 m band.
            const double x = ownHalf ? fx * f.halfLength()
                                     : std::min(fx * f.halfLength(), f.halfLength() - f.defenseAreaDepth_m -
                                                                         m_view.robot.radius_m - kSupporterAreaGap_m);
            const Eigen::Vector2d p(m_view.attackSign() * a * x, fy * f.halfWidth());
            double score = 0.0;
            // Open lane from the ball, open shot, not too near the ball, spread out.
            if (GoalWindow::lineFree(m_view, ball, p, 0.25, passer, passer))
                score += 2.0;
            if (!ownHalf)
                score += 2.0 * GoalWindow::largest(m_view, p, true, passer).width_m / f.goalWidth_m;
            const double d = (p - ball).norm();
            score -= d < 1.2 ? 2.0 : 0.0;
            score -= 0.1 * d;
            for (const Eigen::Vector2d &q : kept)
                if ((q - p).norm() < 1e-6)
                    score += kKeepSpotScore;
            cand[static_cast<size_t>(m++)] = {-score, p};
        }
    std::sort(cand.begin(), cand.begin() + m, [](const auto &x, const auto &y) { return x.first < y.first; });
    for (int k = 0; k < m && static_cast<int>(out.size()) < n; ++k) {
        const Eigen::Vector2d &p = cand[static_cast<size_t>(k)].second;
        bool near = false;
        for (const auto &q : out)
            near = near || (p - q).norm() < 1.0;
        if (!near)
            out.push_back(p);
    }
    for (int k = 0; k < m && static_cast<int>(out.size()) < n; ++k)
        out.push_back(cand[static_cast<size_t>(k)].second + Eigen::Vector2d(0.0, 0.3 * k));
    return out;
}

} // namespace ssl::ai
