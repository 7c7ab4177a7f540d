// Go-to-point: the thesis's eqs. 5.1–5.11 by hand, and our controller on a
// point-mass robot with a first-order velocity lag and a delay.
#include "motion/GoToPoint.h"

#include <QtTest>

#include <cmath>
#include <deque>

using namespace ssl::motion;

class TestGoToPoint : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void thesisFormByHand()
    {
        // Goal 3 m ahead along +y, robot facing +y (Υ = 90°), V_thrs = 1:
        // field velocity (0, 1) → robot frame (1, 0): straight ahead.
        const auto v = GoToPoint::thesisVelocity({0, 0}, M_PI / 2, {0, 3}, 1.0);
        QVERIFY(std::abs(v.x() - 1.0) < 1e-12 && std::abs(v.y()) < 1e-12);
        // Inside the threshold the velocity is the error itself (eq. 5.5–5.6).
        const auto near = GoToPoint::thesisVelocity({1, 1}, 0.0, {1.3, 0.6}, 1.0);
        QVERIFY(std::abs(near.x() - 0.3) < 1e-12 && std::abs(near.y() + 0.4) < 1e-12);
        // e_x < 0: atan would point the wrong way; atan2 keeps the quadrant.
        const auto behind = GoToPoint::thesisVelocity({0, 0}, 0.0, {-2, -2}, 1.0);
        QVERIFY(std::abs(behind.x() + std::sqrt(0.5)) < 1e-12 && std::abs(behind.y() + std::sqrt(0.5)) < 1e-12);
        // e_x = 0 does not divide by zero.
        const auto side = GoToPoint::thesisVelocity({0, 0}, 0.0, {0, 5}, 2.0);
        QVERIFY(std::abs(side.x()) < 1e-12 && std::abs(side.y() - 2.0) < 1e-12);
    }

    void stopsOnTheTargetWithoutOvershootUnderLagAndDelay()
    {
        MotionLimits limits;
        GoToPoint g(limits);
        // Robot: velocity follows the command with τ = 40 ms, 2 frames of delay.
        const double dt = 1.0 / 60.0, tau = 0.04;
        Eigen::Vector2d p(0, 0), v(0, 0);
        std::deque<Eigen::Vector2d> pipe(2, Eigen::Vector2d::Zero());
        const Eigen::Vector2d target(2.0, 1.0);
        double maxSpeed = 0.0, maxAlong = 0.0, maxAccel = 0.0;
        Eigen::Vector2d lastCommand(0, 0);
        const Eigen::Vector2d dir = target.normalized();
        bool arrived = false;
        for (int k = 0; k < 600; ++k) {
            // The controller sees the state predicted across the delay, as
            // the engine's tracker provides it: the model rolled forward
            // through the commands still in the pipe.
            Eigen::Vector2d pp = p, vp = v;
            for (const auto &u : pipe) {
                vp += (u - vp) * (1.0 - std::exp(-dt / tau));
                pp += vp * dt;
            }
            const auto c = g.step({pp, 0.0}, {target, 0.0}, dt);
            maxAccel = std::max(maxAccel, (c.fieldVelocity_mps - lastCommand).norm() / dt);
            lastCommand = c.fieldVelocity_mps;
            pipe.push_back(c.fieldVelocity_mps);
            const Eigen::Vector2d applied = pipe.front();
            pipe.pop_front();
            v += (applied - v) * (1.0 - std::exp(-dt / tau));
            p += v * dt;
            maxSpeed = std::max(maxSpeed, v.norm());
            maxAlong = std::max(maxAlong, p.dot(dir));
            arrived = arrived || c.arrived;
        }
        QVERIFY(arrived);
        QVERIFY((p - target).norm() < 0.01);
        QVERIFY(maxSpeed <= limits.maxSpeed_mps + 1e-9);
        QVERIFY(maxAccel <= limits.maxAcceleration_mps2 + 1e-6);
        // Overshoot past the target along the approach: under 1 cm.
        QVERIFY2(maxAlong - target.norm() < 0.01, qPrintable(QString::number(maxAlong - target.norm())));
    }

    void holdsTheHeadingWhenNoneIsGiven()
    {
        GoToPoint g;
        // Robot turned by 0.3 rad since the move started: ω turns it back.
        g.step({{0, 0}, 0.5}, {{1, 0}, std::nullopt}, 0.016);
        QVERIFY(g.heldHeading() && std::abs(*g.heldHeading() - 0.5) < 1e-12);
        GoToPoint::Command c;
        for (int i = 0; i < 10; ++i)
            c = g.step({{0, 0}, 0.8}, {{1, 0}, std::nullopt}, 0.016);
        QVERIFY(c.omega_radps < -0.5);
    }

    void robotFrameRotation()
    {
        const Eigen::Vector2d v = GoToPoint::toRobotFrame({1.0, 0.0}, M_PI / 2);
        QVERIFY(std::abs(v.x()) < 1e-12 && std::abs(v.y() + 1.0) < 1e-12); // field +x is the robot's right
        QVERIFY(std::abs(GoToPoint::wrapAngle(3 * M_PI) - M_PI) < 1e-12 || std::abs(GoToPoint::wrapAngle(3 * M_PI) + M_PI) < 1e-12);
        QVERIFY(std::abs(GoToPoint::wrapAngle(-0.25) + 0.25) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestGoToPoint)
#include "tst_gotopoint.moc"
