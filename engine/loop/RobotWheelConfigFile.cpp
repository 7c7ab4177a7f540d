#include "loop/RobotWheelConfigFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::loop {

namespace {
const QString kFormat = QStringLiteral("ssl-station robot wheel");
constexpr double kMaxTime_s = 10.0;
constexpr double kMaxGain = 2000.0; // what SetGains carries (i32 millionths)
} // namespace

RobotWheelConfigLoad RobotWheelConfigFile::load(const QString &path)
{
    return StrictJsonFile::load<RobotWheelConfigLoad>(path, &RobotWheelConfigFile::parse);
}

RobotWheelConfigLoad RobotWheelConfigFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson in(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(in, text, root, kFormat, kVersion, {"format", "version", "robot", "plant", "gains"}))
        return {std::nullopt, in.error()};
    RobotWheelConfig c;
    const QString name = in.string(root, {}, "robot");
    if (in.ok()) {
        const auto robot = parseRobotName(name);
        if (!robot)
            in.fail("robot", QStringLiteral("\"%1\" is not TEAMID (blue0…blue15, yellow0…yellow15)").arg(name));
        else
            c.robot = *robot;
    }
    if (in.ok() && root.contains("plant")) {
        const QJsonObject p = in.object(root, {}, "plant");
        in.allowOnly(p, "plant", {"gain_hz_per_step", "tau_s", "delay_s"});
        c.plantGain_HzPerStep = in.number(p, "plant", "gain_hz_per_step", 0.0, 1e6, true);
        c.plantTau_s = in.number(p, "plant", "tau_s", 0.0, kMaxTime_s, true);
        c.plantDelay_s = in.number(p, "plant", "delay_s", 0.0, 1.0);
    }
    const QJsonObject g = in.object(root, {}, "gains");
    in.allowOnly(g, "gains", {"kp_dis", "kd_dis", "sequence"});
    c.kpDis = in.number(g, "gains", "kp_dis", -kMaxGain, kMaxGain);
    c.kdDis = in.number(g, "gains", "kd_dis", -kMaxGain, kMaxGain);
    c.gainsSequence = static_cast<std::uint16_t>(in.integer(g, "gains", "sequence", 1, 0xFFFF));
    if (!in.ok())
        return {std::nullopt, in.error()};
    return {c, {}};
}

QByteArray RobotWheelConfigFile::serialize(const RobotWheelConfig &c)
{
    QJsonObject root{{"format", kFormat}, {"version", kVersion}, {"robot", robotIdName(c.robot)}};
    if (c.plantGain_HzPerStep && c.plantTau_s && c.plantDelay_s)
        root.insert("plant", QJsonObject{{"gain_hz_per_step", *c.plantGain_HzPerStep},
                                         {"tau_s", *c.plantTau_s},
                                         {"delay_s", *c.plantDelay_s}});
    root.insert("gains", QJsonObject{{"kp_dis", c.kpDis}, {"kd_dis", c.kdDis}, {"sequence", int(c.gainsSequence)}});
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString RobotWheelConfigFile::save(const RobotWheelConfig &config, const QString &path)
{
    return StrictJsonFile::write(path, serialize(config));
}

} // namespace ssl::loop
