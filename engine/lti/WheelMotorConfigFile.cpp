#include "lti/WheelMotorConfigFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::lti {

namespace {
const QString kFormat = QStringLiteral("ssl-station wheel motor");
constexpr double kMaxTime_s = 10.0;
} // namespace

WheelMotorConfigLoad WheelMotorConfigFile::load(const QString &path)
{
    return StrictJsonFile::load<WheelMotorConfigLoad>(path, &WheelMotorConfigFile::parse);
}

WheelMotorConfigLoad WheelMotorConfigFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson in(sourceName);
    QJsonObject root;
    if (!in.parse(text, root))
        return {std::nullopt, in.error()};

    in.allowOnly(root, {}, {"format", "version", "plant", "controller"});
    if (in.ok() && in.string(root, {}, "format") != kFormat)
        in.fail("format", QStringLiteral("must be \"%1\"").arg(kFormat));
    if (in.ok() && in.integer(root, {}, "version", 1, 1000) != kVersion)
        in.fail("version", QStringLiteral("unsupported (this build reads version %1)").arg(kVersion));

    WheelMotorConfig c;
    const QJsonObject plant = in.object(root, {}, "plant");
    in.allowOnly(plant, "plant",
                 {"actuator_gain_v_per_step", "actuator_tau_s", "include_actuator", "motor_gain_hz_per_v",
                  "motor_tau_s", "response_delay_s", "pwm_steps"});
    c.actuatorGain_VPerStep = in.number(plant, "plant", "actuator_gain_v_per_step", 0.0, 1e6, true);
    c.actuatorTau_s = in.number(plant, "plant", "actuator_tau_s", 0.0, kMaxTime_s, true);
    c.includeActuator = in.boolean(plant, "plant", "include_actuator");
    c.motorGain_HzPerV = in.number(plant, "plant", "motor_gain_hz_per_v", 0.0, 1e6, true);
    c.motorTau_s = in.number(plant, "plant", "motor_tau_s", 0.0, kMaxTime_s, true);
    c.responseDelay_s = in.number(plant, "plant", "response_delay_s", 0.0, 1.0);
    c.pwmSteps = in.integer(plant, "plant", "pwm_steps", 1, 1 << 20);

    const QJsonObject ctl = in.object(root, {}, "controller");
    in.allowOnly(ctl, "controller", {"ts_s", "pi", "incremental_pd"});
    c.ts_s = in.number(ctl, "controller", "ts_s", 0.0, 1.0, true);
    const QJsonObject pi = in.object(ctl, "controller", "pi");
    in.allowOnly(pi, "controller.pi", {"kp", "ki"});
    c.kp = in.number(pi, "controller.pi", "kp", -1e6, 1e6);
    c.ki = in.number(pi, "controller.pi", "ki", -1e9, 1e9);
    const QJsonObject pd = in.object(ctl, "controller", "incremental_pd");
    in.allowOnly(pd, "controller.incremental_pd", {"kp_dis", "kd_dis"});
    c.kpDis = in.number(pd, "controller.incremental_pd", "kp_dis", -1e6, 1e6);
    c.kdDis = in.number(pd, "controller.incremental_pd", "kd_dis", -1e6, 1e6);

    if (!in.ok())
        return {std::nullopt, in.error()};
    return {c, {}};
}

QByteArray WheelMotorConfigFile::serialize(const WheelMotorConfig &c)
{
    QJsonObject plant{{"actuator_gain_v_per_step", c.actuatorGain_VPerStep},
                      {"actuator_tau_s", c.actuatorTau_s},
                      {"include_actuator", c.includeActuator},
                      {"motor_gain_hz_per_v", c.motorGain_HzPerV},
                      {"motor_tau_s", c.motorTau_s},
                      {"response_delay_s", c.responseDelay_s},
                      {"pwm_steps", c.pwmSteps}};
    QJsonObject controller{{"ts_s", c.ts_s},
                           {"pi", QJsonObject{{"kp", c.kp}, {"ki", c.ki}}},
                           {"incremental_pd", QJsonObject{{"kp_dis", c.kpDis}, {"kd_dis", c.kdDis}}}};
    QJsonObject root{{"format", kFormat}, {"version", kVersion}, {"plant", plant}, {"controller", controller}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString WheelMotorConfigFile::save(const WheelMotorConfig &config, const QString &path)
{
    return StrictJsonFile::write(path, serialize(config));
}

} // namespace ssl::lti
