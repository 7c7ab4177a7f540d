#include "WheelGainsCommand.h"

#include "WheelSession.h"

#include "lti/ControllerDesign.h"
#include "lti/WheelMotorConfigFile.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace ssl::app {

namespace {
constexpr double kTimeout_s = 5.0;
} // namespace

int WheelGainsCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Send the firmware's speed-controller gains (thesis eqs. 3.40–3.44) to one robot or all.\n"
        "Each robot checks them against its Jury region and answers in its telemetry (gains_sequence,\n"
        "or the gains-rejected flag); the station checks them with Jury's test on --plant's model."));
    p.addHelpOption();
    p.addOptions({
        {"robot", "The robot, e.g. blue3, or \"all\" (every robot that reports).", "ROBOT"},
        {"kp-dis", "Kp_dis, duty steps per Hall Hz (thesis 0.21).", "X"},
        {"kd-dis", "Kd_dis, duty steps × s per Hall Hz (thesis 0.004).", "Y"},
        {"plant", "Motor configuration for the station's Jury check (default: the thesis's).", "FILE"},
    });
    WheelSession::addOptions(p);
    if (!p.parse(args)) {
        err << "ssl-station wheel gains: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << "ssl-station wheel gains: " << message << "\n";
        return 2;
    };
    if (!p.isSet("robot"))
        return usage(QStringLiteral("--robot is required (e.g. --robot blue3, or all)"));
    loop::WheelGainsRequest request;
    if (p.value("robot") != QLatin1String("all")) {
        const auto robot = parseRobotName(p.value("robot"));
        if (!robot)
            return usage(QStringLiteral("--robot \"%1\" is not TEAMID (blue0…blue15, yellow0…yellow15) or all")
                             .arg(p.value("robot")));
        request.robots = {*robot};
    }
    bool okP = false, okD = false;
    request.kpDis = p.value("kp-dis").toDouble(&okP);
    request.kdDis = p.value("kd-dis").toDouble(&okD);
    if (!p.isSet("kp-dis") || !p.isSet("kd-dis") || !okP || !okD || !std::isfinite(request.kpDis) ||
        !std::isfinite(request.kdDis))
        return usage(QStringLiteral("--kp-dis and --kd-dis are required numbers"));
    lti::WheelMotorConfig plant;
    if (p.isSet("plant")) {
        const lti::WheelMotorConfigLoad load = lti::WheelMotorConfigFile::load(p.value("plant"));
        if (!load.config)
            return usage(QStringLiteral("--plant: %1").arg(load.error));
        plant = *load.config;
    }
    plant.kpDis = request.kpDis;
    plant.kdDis = request.kdDis;
    const bool stationStable = lti::ControllerDesign::analyse(plant).discrete.stable;

    WheelSession session;
    QString error;
    if (!session.open(p, &error))
        return usage(error);
    for (RobotId r : request.robots)
        if (!session.checkRobot(r, &error)) {
            err << "ssl-station wheel gains: " << error << "\n";
            return session.simulated() ? 2 : 1;
        }
    if (request.robots.empty())
        session.runUntil([&] { return !session.engine().radio().reporting().empty(); }, kTimeout_s);
    session.engine().wheelTest(request);
    if (!session.engine().wheelTests().report().refusal.isEmpty()) {
        err << "ssl-station wheel gains: " << session.engine().wheelTests().report().refusal << "\n";
        return 1;
    }
    session.runUntil([&] { return session.engine().wheelTests().report().gains->finished(); }, kTimeout_s);
    const loop::WheelGainsStatus &g = *session.engine().wheelTests().report().gains;
    bool allAccepted = true;
    QJsonArray robots;
    for (const loop::GainsVerdict &v : g.robots) {
        allAccepted = allAccepted && v.state == loop::GainsVerdict::State::Accepted;
        robots.append(QJsonObject{{"robot", robotIdName(v.robot)},
                                  {"verdict", loop::verdictName(v.state)},
                                  {"accepted", v.state == loop::GainsVerdict::State::Accepted},
                                  {"sent_sequence", v.sequence},
                                  {"gains_sequence", v.reportedSequence},
                                  {"attempts", v.attempts}});
    }
    if (p.isSet("json")) {
        QJsonObject o{{"kp_dis", g.kpDis},          {"kd_dis", g.kdDis}, {"where", session.where()},
                      {"accepted", allAccepted},     {"station_jury_stable", stationStable},
                      {"robots", robots}};
        if (g.robots.size() == 1)
            o.insert("gains_sequence", g.robots.front().reportedSequence);
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
    } else {
        out << QStringLiteral("Kp_dis = %1, Kd_dis = %2 on %3; station's Jury check: %4\n")
                   .arg(g.kpDis)
                   .arg(g.kdDis)
                   .arg(session.where(), stationStable ? QStringLiteral("stable") : QStringLiteral("UNSTABLE"));
        for (const loop::GainsVerdict &v : g.robots)
            out << QStringLiteral("  %1: %2 (sent sequence %3, robot reports gains_sequence %4)\n")
                       .arg(robotIdName(v.robot), loop::verdictName(v.state))
                       .arg(v.sequence)
                       .arg(v.reportedSequence);
    }
    return allAccepted ? 0 : 1;
}

} // namespace ssl::app
