#include "ai/skills/GetBall.h"

#include "ai/skills/BallContact.h"
#include "ai/skills/GoToPose.h"
#include "ai/skills/TurnWithBall.h"
#include "core/Angle.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

Eigen::Vector2d GetBall::feasibleDirection(const MatchView &view, const Eigen::Vector2d &ball, const Eigen::Vector2d &wanted,
                                           bool goalie, bool placer, const std::optional<Eigen::Vector2d> &kept)
{
    const double contact = BallContact::contactDistance(view.robot);
    const double body = view.robot.radius_m + kAreaBodyClearance_m;
    const double theirBody = view.robot.radius_m + kTheirAreaBodyClearance_m;
    const FieldGeometry &f = *view.field;
    // How far inside the walls (less the clearance) the body is; < 0: beyond.
    const auto wallRoom = [&](const Eigen::Vector2d &p) {
        return std::min(f.wallX() - std::abs(p.x()), f.wallY() - std::abs(p.y())) - view.robot.radius_m - kWallClearance_m;
    };
    // Never with the body in a goal or at its posts (between its walls, past
    // the goal line, with the planner's clearance): a placer allowed in the
    // defense areas would drive in and stick there.
    // In the goal's mouth, clear of its posts, the body may come up to the
    // goal line (a ball resting on the line is fetched facing the goal).
    const double line = f.halfLength(), halfWidth = 0.5 * f.goalWidth_m;
    const double outer = f.goalWalls(1.0)[0].max_m.x(); // the back wall's outer face
    const auto goalGap = [&](const Eigen::Vector2d &p) { return f.goalWallDistance(p) - view.robot.radius_m; };
    const auto outOfGoals = [&](const Eigen::Vector2d &p) {
        const bool mouth = std::abs(p.y()) < halfWidth && std::abs(p.x()) <= outer;
        return goalGap(p) >= kGoalBodyClearance_m &&
               (!mouth || std::abs(p.x()) < line - view.robot.radius_m - kGoalLineClearance_m);
    };
    const auto areaFree = [&](const Eigen::Vector2d &p) {
        if (placer)
            if (const auto in = inGoalRoom(view, ball, p))
                return *in >= 0.0; // fetching it out of the goal it lies in
        return outOfGoals(p) &&
               (placer || (!view.inDefenseArea(p, false, theirBody) && (goalie || !view.inDefenseArea(p, true, body))));
    };
    // The worse of the behind point and the holding point.
    const auto room = [&](const Eigen::Vector2d &dir) {
        const Eigen::Vector2d behind = ball - dir * (contact + kApproachGap_m), hold = ball - dir * contact;
        if (!areaFree(behind) || !areaFree(hold))
            return -1e9;
        double r = std::min(wallRoom(behind), wallRoom(hold));
        if (placer)
            for (const Eigen::Vector2d &p : {behind, hold})
                if (const auto in = inGoalRoom(view, ball, p))
                    r = std::min(r, *in);
        return r;
    };
    if (room(wanted) >= 0.0)
        return wanted;
    if (kept && room(*kept) >= -kKeepSlack_m)
        return *kept;
    // A ball at a wall is taken straight on, facing the wall: at an angle the
    // robot's push slides it along the wall to the dribbler's edge, where it
    // is not gripped (the placer then loses it on every pull back).
    const double atWall = kBallAtWall_m + BallContact::kBallRadius_m;
    for (const Eigen::Vector2d &normal : {Eigen::Vector2d(std::copysign(1.0, ball.x()), 0.0),
                                         Eigen::Vector2d(0.0, std::copysign(1.0, ball.y()))}) {
        const double gap = normal.x() != 0.0 ? f.wallX() - std::abs(ball.x()) : f.wallY() - std::abs(ball.y());
        if (gap < atWall && normal.dot(wanted) < 0.0 && room(normal) >= 0.0)
            return normal;
    }
    // Try directions turned away from `wanted` step by step, both ways; a
    // ball pressed into the wall (its tracked position a few mm deeper than
    // the holding point allows) gets the direction with the most room.
    const double a0 = std::atan2(wanted.y(), wanted.x());
    Eigen::Vector2d best = wanted;
    double bestRoom = room(wanted);
    for (int k = 1; k <= 8; ++k)
        for (const double s : {1.0, -1.0}) {
            const double a = a0 + s * k * kPi / 8.0;
            const Eigen::Vector2d d(std::cos(a), std::sin(a));
            const double r = room(d);
            if (r >= 0.0)
                return d;
            if (r > bestRoom)
                best = d, bestRoom = r;
        }
    return best;
}

double GetBall::theirAreaUnreachable_m(const RobotSpec &robot)
{
    // Held straight from outside, the body's edge is contact − radius beyond
    // the ball's centre; 5 mm more for the tracked ball's noise.
    return kTheirAreaBodyClearance_m + robot.radius_m - BallContact::contactDistance(robot) + 0.005;
}

std::optional<double> GetBall::inGoalRoom(const MatchView &view, const Eigen::Vector2d &ball, const Eigen::Vector2d &p)
{
    const FieldGeometry &f = *view.field;
    const double line = f.halfLength(), halfWidth = 0.5 * f.goalWidth_m;
    const bool ballIn = std::abs(ball.x()) > line && std::abs(ball.x()) < line + f.goalDepth_m && std::abs(ball.y()) < halfWidth;
    if (!ballIn || p.x() * ball.x() <= 0.0 || std::abs(p.x()) < line - view.robot.radius_m - kGoalLineClearance_m)
        return std::nullopt; // the body is clear of the goal line: the field's rules apply
    const double body = view.robot.radius_m + kInGoalClearance_m;
    return std::min(line + f.goalDepth_m - body - std::abs(p.x()), halfWidth - body - std::abs(p.y()));
}

RobotOrder GetBall::step(const MatchView &view, const tracking::TrackedRobot &me, const Eigen::Vector2d &ball,
                         Eigen::Vector2d dir)
{
    if (dir.squaredNorm() < 1e-12)
        dir = Eigen::Vector2d(std::cos(me.orientation_rad), std::sin(me.orientation_rad));
    dir.normalize();
    const double contact = BallContact::contactDistance(view.robot);
    const double facing = std::atan2(dir.y(), dir.x());
    const Eigen::Vector2d behind = ball - dir * (contact + kApproachGap_m);
    const Eigen::Vector2d rel = me.position_m - ball;
    const double along = rel.dot(dir); // < 0: behind the ball
    const double lateral = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
    const double headingError = std::abs(wrapAngle(me.orientation_rad - facing));
    const bool atKicker = BallContact::atKicker(view.robot, me.position_m, me.orientation_rad, ball,
                                                m_phase == Phase::Holding ? kHoldTolerance_m : kCaptureTolerance_m);

    if (atKicker)
        m_phase = Phase::Holding;
    else if (m_phase == Phase::Holding)
        m_phase = lateral < kAlignLeave_m && along < 0.0 && headingError < kHeadingLeave_rad ? Phase::Capture
                                                                                            : Phase::Approach;
    else if (m_phase == Phase::Approach && (me.position_m - behind).norm() < kAlignEnter_m &&
             headingError < kHeadingEnter_rad)
        m_phase = Phase::Capture;
    else if (m_phase == Phase::Capture &&
             (lateral > kAlignLeave_m || along > -view.robot.frontDistance_m || headingError > kHeadingLeave_rad))
        m_phase = Phase::Approach;

    switch (m_phase) {
    case Phase::Approach:
        return GoToPose::order(me.robot, behind, facing);
    case Phase::Capture: {
        RobotOrder o;
        o.robot = me.robot;
        o.motion = RobotOrder::Motion::GoTo;
        // A little into the ball: the robot drives on until it touches.
        o.target_m = ball - dir * (contact - 0.03);
        // Not past where the planner lets the robot go (a ball at the wall: it
        // touches the ball there instead of stopping short of a refused goal).
        const double wx = view.field->wallX() - view.robot.radius_m - kWallClearance_m;
        const double wy = view.field->wallY() - view.robot.radius_m - kWallClearance_m;
        o.target_m = {std::clamp(o.target_m.x(), -wx, wx), std::clamp(o.target_m.y(), -wy, wy)};
        // Nor closer to a goal's inner walls than the planner lets it (a ball
        // fetched out of a goal): a refused target is moved away by the planner.
        const FieldGeometry &f = *view.field;
        if (std::abs(ball.x()) > f.halfLength() && std::abs(ball.y()) < 0.5 * f.goalWidth_m) {
            const double body = view.robot.radius_m + kInGoalTargetClearance_m;
            const double gx = f.halfLength() + f.goalDepth_m - body, gy = 0.5 * f.goalWidth_m - body;
            if (std::abs(o.target_m.x()) > gx)
                o.target_m.x() = std::copysign(gx, o.target_m.x());
            if (std::abs(o.target_m.x()) > f.halfLength() - body && std::abs(o.target_m.y()) > gy)
                o.target_m.y() = std::copysign(gy, o.target_m.y());
        }
        // Nor within the planner's clearance of a goal's walls from outside
        // (a ball in front of a post): the planner refuses such a target and
        // the robot waits behind the ball for good. Back along the way, at
        // most the 3 cm "into the ball" (the front still touches it).
        for (int k = 0; k < kPostBackSteps && f.goalWallDistance(o.target_m) < view.robot.radius_m + kGoalBodyClearance_m; ++k)
            o.target_m -= dir * kPostBackStep_m;
        o.heading_rad = facing;
        o.maxSpeed_mps = kCaptureSpeed_mps;
        o.dribbler_rpm = TurnWithBall::kDribbler_rpm;
        o.skill = SkillKind::GoToPose;
        return o;
    }
    case Phase::Holding:
        break;
    }
    RobotOrder o = TurnWithBall::order(me, me.orientation_rad);
    o.target_m = me.position_m;
    return o;
}

} // namespace ssl::ai
