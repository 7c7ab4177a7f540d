#include "sim/SimRealism.h"

#include "sim/CameraSplitDetector.h"

#include <cmath>

namespace ssl::sim {

SimRealism SimRealism::of(const Scenario &s)
{
    SimRealism r;
    r.vision = s.vision;
    r.visionRealism = s.visionRealism;
    r.blueLink = s.blueLink;
    r.yellowLink = s.yellowLink;
    r.ball = s.ballPhysics;
    r.kickSpeedNoise_mps = s.body.kickSpeedNoise_mps;
    r.dribblerMaxAcceleration_mps2 = s.body.dribblerMaxAcceleration_mps2;
    return r;
}

void SimRealism::applyTo(Scenario &s) const
{
    s.vision = vision;
    s.visionRealism = visionRealism;
    s.blueLink = blueLink;
    s.yellowLink = yellowLink;
    s.ballPhysics = ball;
    s.body.kickSpeedNoise_mps = kickSpeedNoise_mps;
    s.body.dribblerMaxAcceleration_mps2 = dribblerMaxAcceleration_mps2;
}

bool SimRealism::validate(const SimRealism &r, QString *error)
{
    QString why;
    auto inRange = [&](const char *knob, double value, double lo, double hi, const char *unit, double scale) {
        if (!why.isEmpty() || (value >= lo && value <= hi))
            return;
        why = QStringLiteral("%1 %2 %3 is outside [%4, %5] %3")
                  .arg(QLatin1String(knob))
                  .arg(value * scale)
                  .arg(QLatin1String(unit))
                  .arg(lo * scale)
                  .arg(hi * scale);
    };
    inRange("vision delay", r.vision.latency_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("vision jitter", r.visionRealism.jitter_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("position noise", r.vision.position_m, 0.0, kMaxNoise_m, "mm", 1e3);
    for (double s : r.visionRealism.cameraNoise_m)
        inRange("camera noise", s, 0.0, kMaxNoise_m, "mm", 1e3);
    inRange("miss rate", r.vision.missProbability, 0.0, 1.0, "", 1.0);
    inRange("edge miss rate", r.visionRealism.edgeMissProbability, 0.0, 1.0, "", 1.0);
    inRange("edge width", r.visionRealism.edgeWidth_m, 0.0, kMaxWidth_m, "mm", 1e3);
    inRange("camera overlap", r.visionRealism.overlap_m, 0.0, kMaxWidth_m, "mm", 1e3);
    inRange("false balls", r.visionRealism.falseBallRate_hz, 0.0, kMaxFalseBalls_hz, "/s", 1.0);
    inRange("blue command delay", r.blueLink.delay_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("yellow command delay", r.yellowLink.delay_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("blue command jitter", r.blueLink.jitter_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("yellow command jitter", r.yellowLink.jitter_s, 0.0, kMaxDelay_s, "ms", 1e3);
    inRange("blue command loss", r.blueLink.loss, 0.0, 1.0, "", 1.0);
    inRange("yellow command loss", r.yellowLink.loss, 0.0, 1.0, "", 1.0);
    inRange("ball rolling deceleration", r.ball.rollingDeceleration_mps2, 0.0, kMaxRollingDeceleration_mps2, "m/s²", 1.0);
    inRange("ball sliding deceleration", r.ball.slidingDeceleration_mps2, 0.0, kMaxSlidingDeceleration_mps2, "m/s²", 1.0);
    inRange("ball floor bounce", r.ball.floorRestitution, 0.0, 1.0, "", 1.0);
    inRange("ball wall bounce", r.ball.wallRestitution, 0.0, 1.0, "", 1.0);
    inRange("ball goal bounce", r.ball.goalRestitution, 0.0, 1.0, "", 1.0);
    inRange("kick speed noise", r.kickSpeedNoise_mps, 0.0, kMaxKickNoise_mps, "m/s", 1.0);
    if (!(std::isinf(r.dribblerMaxAcceleration_mps2) && r.dribblerMaxAcceleration_mps2 > 0.0)) // ∞: glued
        inRange("dribbler strength", r.dribblerMaxAcceleration_mps2, 0.0, kMaxDribbler_mps2, "m/s²", 1.0);
    if (why.isEmpty() && !CameraSplitDetector::validate(r.vision, r.visionRealism, &why) && why.isEmpty())
        why = QStringLiteral("vision realism refused");
    if (why.isEmpty())
        return true;
    if (error)
        *error = why.replace(QStringLiteral("  "), QStringLiteral(" ")).trimmed();
    return false;
}

} // namespace ssl::sim
