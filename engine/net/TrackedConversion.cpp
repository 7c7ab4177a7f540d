#include "net/TrackedConversion.h"

#include "net/SslVisionConversion.h"

#include "ssl_vision_wrapper_tracked.pb.h"

#include <cmath>

namespace ssl::net {

namespace {
bool finite(double v) { return std::isfinite(v); }

bool fail(QString *why, const QString &reason)
{
    if (why)
        *why = reason;
    return false;
}
} // namespace

bool TrackedConversion::parse(const QByteArray &bytes, TrackerWrapperPacket &out, QString *why)
{
    out.Clear();
    if (!out.ParsePartialFromArray(bytes.constData(), bytes.size()))
        return fail(why, QStringLiteral("not a TrackerWrapperPacket (%1 bytes)").arg(bytes.size()));
    if (!out.IsInitialized())
        return fail(why, QStringLiteral("TrackerWrapperPacket lacks required fields: %1")
                             .arg(QString::fromStdString(out.InitializationErrorString())));
    return true;
}

bool TrackedConversion::toDetectionFrame(const TrackedFrame &in, DetectionFrame &out, QString *why)
{
    DetectionFrame f;
    f.frameNumber = in.frame_number();
    f.cameraId = kPseudoCameraId;
    f.captureTime_s = in.timestamp();
    f.sentTime_s = in.timestamp();
    if (!finite(f.captureTime_s))
        return fail(why, QStringLiteral("tracked frame %1: non-finite timestamp").arg(in.frame_number()));
    f.balls.reserve(static_cast<size_t>(in.balls_size()));
    for (const ::TrackedBall &b : in.balls()) {
        const double vis = b.has_visibility() ? double(b.visibility()) : 1.0;
        if (!finite(b.pos().x()) || !finite(b.pos().y()) || !finite(b.pos().z()) || !finite(vis))
            return fail(why, QStringLiteral("tracked frame %1: ball with a non-finite value").arg(in.frame_number()));
        BallDetection d;
        d.position_m = {b.pos().x(), b.pos().y()};
        d.height_m = b.pos().z();
        d.confidence = vis;
        f.balls.push_back(d);
    }
    f.robots.reserve(static_cast<size_t>(in.robots_size()));
    for (const ::TrackedRobot &r : in.robots()) {
        const double vis = r.has_visibility() ? double(r.visibility()) : 1.0;
        if (!finite(r.pos().x()) || !finite(r.pos().y()) || !finite(r.orientation()) || !finite(vis))
            return fail(why, QStringLiteral("tracked frame %1: robot with a non-finite value").arg(in.frame_number()));
        const ::RobotId &id = r.robot_id();
        if (id.id() > static_cast<unsigned>(SslVisionConversion::kMaxRobotId))
            return fail(why, QStringLiteral("tracked frame %1: robot id %2 outside 0–15").arg(in.frame_number()).arg(id.id()));
        if (id.team_color() != TEAM_COLOR_YELLOW && id.team_color() != TEAM_COLOR_BLUE)
            return fail(why, QStringLiteral("tracked frame %1: robot %2 without team colour").arg(in.frame_number()).arg(id.id()));
        RobotDetection d;
        d.robot = {id.team_color() == TEAM_COLOR_YELLOW ? Team::Yellow : Team::Blue, static_cast<int>(id.id())};
        d.position_m = {r.pos().x(), r.pos().y()};
        d.orientation_rad = r.orientation();
        d.hasOrientation = true;
        d.confidence = vis;
        f.robots.push_back(d);
    }
    out = std::move(f);
    return true;
}

} // namespace ssl::net
