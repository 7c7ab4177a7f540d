#include "sim/ScenarioFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonArray>

#include <cmath>
#include <set>

namespace ssl::sim {

namespace {
const QString kFormat = QStringLiteral("ssl-station scenario");
constexpr int kVersion = 1;
constexpr double kDegToRad = M_PI / 180.0;
} // namespace

QString ScenarioFile::builtInPath(const QString &name)
{
    return QStringLiteral(":/scenarios/%1.json").arg(name);
}

QString ScenarioFile::resolve(const QString &nameOrPath)
{
    if (!nameOrPath.contains(QLatin1Char('/')) && !nameOrPath.endsWith(QLatin1String(".json")))
        return builtInPath(nameOrPath);
    return nameOrPath;
}

ScenarioLoad ScenarioFile::load(const QString &path)
{
    return StrictJsonFile::load<ScenarioLoad>(path, &ScenarioFile::parse);
}

ScenarioLoad ScenarioFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson in(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(in, text, root, kFormat, kVersion,
                                {"format", "version", "name", "description", "field", "seed", "robots", "ball", "radio",
                                 "vision", "wheels", "robot", "our_team", "our_side", "ball_physics", "command_link"}))
        return {std::nullopt, in.error()};

    Scenario s;
    s.name = in.string(root, {}, "name");
    s.description = root.contains("description") ? in.string(root, {}, "description") : QString();
    const QString fieldName = in.string(root, {}, "field");
    bool known = false;
    s.field = FieldGeometry::byName(fieldName, &known);
    if (in.ok() && !known)
        in.fail("field", QStringLiteral("unknown field \"%1\" (thesis, division-b, division-a)").arg(fieldName));
    s.seed = static_cast<std::uint64_t>(in.integer(root, {}, "seed", 0, 2147483647));
    if (root.contains("our_team")) {
        const QString team = in.string(root, {}, "our_team");
        s.ourTeam = parseTeam(team);
        if (in.ok() && !s.ourTeam)
            in.fail("our_team", QStringLiteral("must be \"blue\" or \"yellow\", not \"%1\"").arg(team));
    }
    if (root.contains("our_side")) {
        const QString side = in.string(root, {}, "our_side");
        if (side == QLatin1String("negative"))
            s.ourSide = FieldSide::Negative;
        else if (side == QLatin1String("positive"))
            s.ourSide = FieldSide::Positive;
        else if (in.ok())
            in.fail("our_side", QStringLiteral("must be \"negative\" or \"positive\" (the half of our goal), not \"%1\"").arg(side));
    }

    const QJsonValue robots = root.value("robots");
    if (in.ok() && !robots.isArray())
        in.fail("robots", QStringLiteral("must be an array"));
    std::set<std::pair<int, int>> seen;
    int index = 0;
    for (const QJsonValue &v : robots.toArray()) {
        const QString path = QStringLiteral("robots[%1]").arg(index++);
        if (!in.ok())
            break;
        if (!v.isObject()) {
            in.fail(path, QStringLiteral("must be an object"));
            break;
        }
        const QJsonObject o = v.toObject();
        in.allowOnly(o, path, {"team", "id", "x_m", "y_m", "orientation_deg"});
        Scenario::Robot r;
        const QString team = in.string(o, path, "team");
        if (in.ok() && team != QLatin1String("blue") && team != QLatin1String("yellow"))
            in.fail(path + ".team", QStringLiteral("must be \"blue\" or \"yellow\""));
        r.id.team = team == QLatin1String("yellow") ? Team::Yellow : Team::Blue;
        r.id.id = in.integer(o, path, "id", 0, 15);
        r.position_m.x() = in.number(o, path, "x_m", -s.field.wallX(), s.field.wallX());
        r.position_m.y() = in.number(o, path, "y_m", -s.field.wallY(), s.field.wallY());
        r.orientation_rad = in.number(o, path, "orientation_deg", -360.0, 360.0) * kDegToRad;
        if (in.ok() && !seen.insert({static_cast<int>(r.id.team), r.id.id}).second)
            in.fail(path, QStringLiteral("duplicate robot %1 %2").arg(team).arg(r.id.id));
        s.robots.push_back(r);
    }
    if (in.ok() && root.contains("ball")) {
        const QJsonObject b = in.object(root, {}, "ball");
        in.allowOnly(b, "ball", {"x_m", "y_m"});
        s.ball = Eigen::Vector2d(in.number(b, "ball", "x_m", -s.field.wallX(), s.field.wallX()),
                                 in.number(b, "ball", "y_m", -s.field.wallY(), s.field.wallY()));
    }
    if (in.ok() && root.contains("radio")) {
        const QJsonObject r = in.object(root, {}, "radio");
        in.allowOnly(r, "radio", {"latency_ms", "jitter_ms", "loss"});
        s.radio.latency_s = in.number(r, "radio", "latency_ms", 0.0, 10000.0) * 1e-3;
        s.radio.jitter_s = in.number(r, "radio", "jitter_ms", 0.0, 10000.0) * 1e-3;
        s.radio.lossProbability = in.number(r, "radio", "loss", 0.0, 1.0);
    }
    if (in.ok() && root.contains("vision")) {
        const QJsonObject v = in.object(root, {}, "vision");
        in.allowOnly(v, "vision", {"latency_ms", "position_noise_mm", "orientation_noise_deg", "miss_probability",
                                   "cameras", "camera_overlap_mm", "jitter_ms", "edge_miss_probability",
                                   "edge_width_mm", "false_balls_per_s", "camera_noise_mm"});
        s.vision.latency_s = in.number(v, "vision", "latency_ms", 0.0, 10000.0) * 1e-3;
        s.vision.position_m = in.number(v, "vision", "position_noise_mm", 0.0, 1000.0) * 1e-3;
        s.vision.orientation_rad = in.number(v, "vision", "orientation_noise_deg", 0.0, 180.0) * kDegToRad;
        s.vision.missProbability = in.number(v, "vision", "miss_probability", 0.0, 1.0);
        // The realism knobs (sim --serve), each optional.
        VisionRealism &r = s.visionRealism;
        if (v.contains("cameras")) {
            r.cameras = in.integer(v, "vision", "cameras", 1, 4);
            if (in.ok() && r.cameras == 3)
                in.fail("vision.cameras", QStringLiteral("must be 1, 2 or 4"));
        }
        if (v.contains("camera_overlap_mm"))
            r.overlap_m = in.number(v, "vision", "camera_overlap_mm", 0.0, 5000.0) * 1e-3;
        if (v.contains("jitter_ms"))
            r.jitter_s = in.number(v, "vision", "jitter_ms", 0.0, 10000.0) * 1e-3;
        if (v.contains("edge_miss_probability"))
            r.edgeMissProbability = in.number(v, "vision", "edge_miss_probability", 0.0, 1.0);
        if (v.contains("edge_width_mm"))
            r.edgeWidth_m = in.number(v, "vision", "edge_width_mm", 0.0, 5000.0) * 1e-3;
        if (v.contains("false_balls_per_s"))
            r.falseBallRate_hz = in.number(v, "vision", "false_balls_per_s", 0.0, 1000.0);
        if (in.ok() && v.contains("camera_noise_mm")) {
            const QJsonValue list = v.value("camera_noise_mm");
            if (!list.isArray()) {
                in.fail("vision.camera_noise_mm", QStringLiteral("must be an array of σ in mm, one per camera"));
            } else {
                for (const QJsonValue &n : list.toArray()) {
                    if (!n.isDouble() || !(n.toDouble() >= 0.0) || n.toDouble() > 1000.0) {
                        in.fail("vision.camera_noise_mm", QStringLiteral("each σ must be a number in [0, 1000] mm"));
                        break;
                    }
                    r.cameraNoise_m.push_back(n.toDouble() * 1e-3);
                }
            }
        }
    }
    if (in.ok() && root.contains("wheels")) {
        const QJsonObject w = in.object(root, {}, "wheels");
        in.allowOnly(w, "wheels", {"response_delay_ms", "motor_tau_ms", "motor_gain_hz_per_v"});
        s.wheelResponseDelay_s = in.number(w, "wheels", "response_delay_ms", 0.0, 200.0) * 1e-3;
        if (w.contains("motor_tau_ms"))
            s.wheelMotorTau_s = in.number(w, "wheels", "motor_tau_ms", 1.0, 1000.0) * 1e-3;
        if (w.contains("motor_gain_hz_per_v"))
            s.wheelMotorGain_HzPerV = in.number(w, "wheels", "motor_gain_hz_per_v", 1.0, 1000.0);
    }
    if (in.ok() && root.contains("robot")) {
        const QJsonObject r = in.object(root, {}, "robot");
        in.allowOnly(r, "robot", {"mass_kg", "inertia_lambda", "friction", "top_speed_mps", "kick_speed_noise_mps",
                                  "dribbler_max_accel_mps2"});
        if (r.contains("kick_speed_noise_mps"))
            s.body.kickSpeedNoise_mps = in.number(r, "robot", "kick_speed_noise_mps", 0.0, 10.0);
        if (r.contains("dribbler_max_accel_mps2"))
            s.body.dribblerMaxAcceleration_mps2 = in.number(r, "robot", "dribbler_max_accel_mps2", 0.0, 1000.0);
        if (r.contains("mass_kg"))
            s.body.mass_kg = in.number(r, "robot", "mass_kg", 0.1, 100.0);
        if (r.contains("inertia_lambda"))
            s.body.inertiaLambda = in.number(r, "robot", "inertia_lambda", 0.0, 1.0, true); // thesis eq. 5.18: 0 < λ ≤ 1
        if (r.contains("friction"))
            s.body.frictionCoefficient = in.number(r, "robot", "friction", 0.0, 5.0, true);
        if (r.contains("top_speed_mps"))
            s.body.topSpeed_mps = in.number(r, "robot", "top_speed_mps", 0.1, 20.0);
    }
    if (in.ok() && root.contains("ball_physics")) {
        const QJsonObject b = in.object(root, {}, "ball_physics");
        in.allowOnly(b, "ball_physics", {"rolling_deceleration_mps2", "sliding_deceleration_mps2", "floor_restitution",
                                         "wall_restitution", "goal_restitution"});
        if (b.contains("rolling_deceleration_mps2"))
            s.ballPhysics.rollingDeceleration_mps2 = in.number(b, "ball_physics", "rolling_deceleration_mps2", 0.0, 20.0);
        if (b.contains("sliding_deceleration_mps2"))
            s.ballPhysics.slidingDeceleration_mps2 = in.number(b, "ball_physics", "sliding_deceleration_mps2", 0.0, 50.0);
        if (b.contains("floor_restitution"))
            s.ballPhysics.floorRestitution = in.number(b, "ball_physics", "floor_restitution", 0.0, 1.0);
        if (b.contains("wall_restitution"))
            s.ballPhysics.wallRestitution = in.number(b, "ball_physics", "wall_restitution", 0.0, 1.0);
        if (b.contains("goal_restitution"))
            s.ballPhysics.goalRestitution = in.number(b, "ball_physics", "goal_restitution", 0.0, 1.0);
    }
    if (in.ok() && root.contains("command_link")) {
        const QJsonObject c = in.object(root, {}, "command_link");
        in.allowOnly(c, "command_link", {"blue", "yellow"});
        for (const char *team : {"blue", "yellow"}) {
            if (!in.ok() || !c.contains(QLatin1String(team)))
                continue;
            const QString path = QStringLiteral("command_link.%1").arg(QLatin1String(team));
            const QJsonObject t = in.object(c, "command_link", team);
            in.allowOnly(t, path, {"delay_ms", "jitter_ms", "loss"});
            Scenario::CommandLink &link = QLatin1String(team) == QLatin1String("blue") ? s.blueLink : s.yellowLink;
            if (t.contains("delay_ms"))
                link.delay_s = in.number(t, path, "delay_ms", 0.0, 10000.0) * 1e-3;
            if (t.contains("jitter_ms"))
                link.jitter_s = in.number(t, path, "jitter_ms", 0.0, 10000.0) * 1e-3;
            if (t.contains("loss"))
                link.loss = in.number(t, path, "loss", 0.0, 1.0);
        }
    }
    if (!in.ok())
        return {std::nullopt, in.error()};
    return {s, {}};
}

} // namespace ssl::sim
