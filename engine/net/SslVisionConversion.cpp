#include "net/SslVisionConversion.h"

#include <cmath>

namespace ssl::net {

namespace {
constexpr double kMm = SslVisionConversion::kMmPerM;

double m(double mm) { return mm / kMm; }
float mm(double metres) { return static_cast<float>(metres * kMm); }
std::int32_t mmInt(double metres) { return static_cast<std::int32_t>(std::lround(metres * kMm)); }
bool finite(double v) { return std::isfinite(v); }

bool robotFromProto(const SSL_DetectionRobot &r, Team team, RobotDetection &out, QString *why)
{
    if (!finite(r.x()) || !finite(r.y()) || !finite(r.confidence()) || (r.has_orientation() && !finite(r.orientation()))) {
        if (why)
            *why = QStringLiteral("robot with a non-finite value");
        return false;
    }
    if (!r.has_robot_id() || r.robot_id() > static_cast<unsigned>(SslVisionConversion::kMaxRobotId)) {
        if (why)
            *why = QStringLiteral("robot id %1 outside 0–15").arg(r.has_robot_id() ? static_cast<int>(r.robot_id()) : -1);
        return false;
    }
    out.robot = {team, static_cast<int>(r.robot_id())};
    out.confidence = r.confidence();
    out.position_m = {m(r.x()), m(r.y())};
    out.hasOrientation = r.has_orientation();
    out.orientation_rad = r.has_orientation() ? r.orientation() : 0.0;
    if (r.has_height())
        out.height_m = m(r.height());
    out.pixel = {r.pixel_x(), r.pixel_y()};
    return true;
}

void robotToProto(const RobotDetection &r, SSL_DetectionRobot &out)
{
    out.set_confidence(static_cast<float>(r.confidence));
    out.set_robot_id(static_cast<std::uint32_t>(r.robot.id));
    out.set_x(mm(r.position_m.x()));
    out.set_y(mm(r.position_m.y()));
    if (r.hasOrientation)
        out.set_orientation(static_cast<float>(r.orientation_rad));
    out.set_pixel_x(static_cast<float>(r.pixel.x()));
    out.set_pixel_y(static_cast<float>(r.pixel.y()));
    out.set_height(mm(r.height_m));
}
} // namespace

bool SslVisionConversion::fromProto(const SSL_DetectionFrame &in, DetectionFrame &out, QString *why)
{
    DetectionFrame f;
    f.frameNumber = in.frame_number();
    f.cameraId = static_cast<int>(in.camera_id());
    f.captureTime_s = in.t_capture();
    f.sentTime_s = in.t_sent();
    if (!finite(f.captureTime_s) || !finite(f.sentTime_s)) {
        if (why)
            *why = QStringLiteral("non-finite timestamp");
        return false;
    }
    f.balls.reserve(static_cast<size_t>(in.balls_size()));
    f.robots.reserve(static_cast<size_t>(in.robots_yellow_size() + in.robots_blue_size()));
    for (const auto &b : in.balls()) {
        if (!finite(b.x()) || !finite(b.y()) || !finite(b.confidence()) || (b.has_z() && !finite(b.z()))) {
            if (why)
                *why = QStringLiteral("ball with a non-finite value");
            return false;
        }
        BallDetection d;
        d.confidence = b.confidence();
        d.position_m = {m(b.x()), m(b.y())};
        d.height_m = b.has_z() ? m(b.z()) : 0.0;
        d.area_px = b.area();
        d.pixel = {b.pixel_x(), b.pixel_y()};
        f.balls.push_back(d);
    }
    for (const auto &r : in.robots_yellow()) {
        RobotDetection d;
        if (!robotFromProto(r, Team::Yellow, d, why))
            return false;
        f.robots.push_back(d);
    }
    for (const auto &r : in.robots_blue()) {
        RobotDetection d;
        if (!robotFromProto(r, Team::Blue, d, why))
            return false;
        f.robots.push_back(d);
    }
    out = std::move(f);
    return true;
}

void SslVisionConversion::toProto(const DetectionFrame &in, SSL_DetectionFrame &out)
{
    out.Clear();
    out.set_frame_number(in.frameNumber);
    out.set_t_capture(in.captureTime_s);
    out.set_t_sent(in.sentTime_s);
    out.set_camera_id(static_cast<std::uint32_t>(std::max(0, in.cameraId)));
    for (const auto &b : in.balls) {
        SSL_DetectionBall *p = out.add_balls();
        p->set_confidence(static_cast<float>(b.confidence));
        p->set_area(static_cast<std::uint32_t>(std::max(0L, std::lround(b.area_px))));
        p->set_x(mm(b.position_m.x()));
        p->set_y(mm(b.position_m.y()));
        p->set_z(mm(b.height_m));
        p->set_pixel_x(static_cast<float>(b.pixel.x()));
        p->set_pixel_y(static_cast<float>(b.pixel.y()));
    }
    for (const auto &r : in.robots)
        robotToProto(r, r.robot.team == Team::Yellow ? *out.add_robots_yellow() : *out.add_robots_blue());
}

bool SslVisionConversion::fromProto(const SSL_GeometryData &in, const FieldGeometry &base, FieldGeometry &out,
                                    QString *why)
{
    const SSL_GeometryFieldSize &f = in.field();
    if (f.field_length() <= 0 || f.field_width() <= 0 || f.goal_width() <= 0 || f.goal_depth() < 0 ||
        f.boundary_width() < 0) {
        if (why)
            *why = QStringLiteral("field size %1 × %2 mm (goal %3, boundary %4) is not a field")
                       .arg(f.field_length())
                       .arg(f.field_width())
                       .arg(f.goal_width())
                       .arg(f.boundary_width());
        return false;
    }
    FieldGeometry g = base;
    g.name = QStringLiteral("ssl-vision");
    g.length_m = m(f.field_length());
    g.width_m = m(f.field_width());
    g.goalWidth_m = m(f.goal_width());
    g.goalDepth_m = m(f.goal_depth());
    g.boundaryWidth_m = m(f.boundary_width());
    if (f.has_penalty_area_depth() && f.penalty_area_depth() > 0)
        g.defenseAreaDepth_m = m(f.penalty_area_depth());
    if (f.has_penalty_area_width() && f.penalty_area_width() > 0)
        g.defenseAreaWidth_m = m(f.penalty_area_width());
    if (f.has_goal_height() && f.goal_height() > 0)
        g.goalHeight_m = m(f.goal_height());
    if (f.has_center_circle_radius() && f.center_circle_radius() > 0) {
        g.centerCircleRadius_m = m(f.center_circle_radius());
    } else {
        for (const auto &arc : f.field_arcs())
            if ((arc.type() == CenterCircle || arc.name() == "CenterCircle") && arc.radius() > 0 && finite(arc.radius()))
                g.centerCircleRadius_m = m(arc.radius());
    }
    if (f.has_line_thickness() && f.line_thickness() > 0) {
        g.lineWidth_m = m(f.line_thickness());
    } else if (f.field_lines_size() > 0 && f.field_lines(0).thickness() > 0 && finite(f.field_lines(0).thickness())) {
        g.lineWidth_m = m(f.field_lines(0).thickness());
    }
    out = g;
    return true;
}

void SslVisionConversion::toProto(const FieldGeometry &in, SSL_GeometryData &out)
{
    out.Clear();
    SSL_GeometryFieldSize *f = out.mutable_field();
    f->set_field_length(mmInt(in.length_m));
    f->set_field_width(mmInt(in.width_m));
    f->set_goal_width(mmInt(in.goalWidth_m));
    f->set_goal_depth(mmInt(in.goalDepth_m));
    f->set_boundary_width(mmInt(in.boundaryWidth_m));
    f->set_penalty_area_depth(mmInt(in.defenseAreaDepth_m));
    f->set_penalty_area_width(mmInt(in.defenseAreaWidth_m));
    f->set_center_circle_radius(mmInt(in.centerCircleRadius_m));
    f->set_line_thickness(mmInt(in.lineWidth_m));
    f->set_goal_height(mmInt(in.goalHeight_m));
    int i = 0;
    for (const auto &s : in.lineSegments()) {
        SSL_FieldLineSegment *l = f->add_field_lines();
        l->set_name("Line" + std::to_string(i++));
        l->mutable_p1()->set_x(mm(s.a.x()));
        l->mutable_p1()->set_y(mm(s.a.y()));
        l->mutable_p2()->set_x(mm(s.b.x()));
        l->mutable_p2()->set_y(mm(s.b.y()));
        l->set_thickness(mm(in.lineWidth_m));
    }
    for (const auto &a : in.arcs()) {
        SSL_FieldCircularArc *c = f->add_field_arcs();
        c->set_name("CenterCircle");
        c->set_type(CenterCircle);
        c->mutable_center()->set_x(mm(a.center.x()));
        c->mutable_center()->set_y(mm(a.center.y()));
        c->set_radius(mm(a.radius_m));
        c->set_a1(static_cast<float>(a.from_rad));
        c->set_a2(static_cast<float>(a.to_rad));
        c->set_thickness(mm(in.lineWidth_m));
    }
}

} // namespace ssl::net
