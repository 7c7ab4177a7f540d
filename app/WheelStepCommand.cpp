#include "WheelStepCommand.h"

#include "WheelSession.h"

#include "loop/WheelStepCsv.h"

#include <QCommandLineParser>
#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace ssl::app {

namespace {
// Generous: the test itself lasts at most 1 s, retries add a few.
constexpr double kTimeout_s = 10.0;
constexpr int kMaxDuty = 600;

QJsonObject fitJson(const lti::FopdtModel &m)
{
    return {{"gain", m.gain}, {"tau_s", m.tau_s}, {"delay_s", m.delay_s}, {"rmse", m.rmse}, {"r2", m.r2}};
}
} // namespace

int WheelStepCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Step test on one wheel of a lifted robot (thesis Fig. 3.6): a duty step, the Hall frequency\n"
        "sampled every 1 ms and streamed back in chunks (lost ones asked for again), then the FOPDT fit\n"
        "(gain, time constant, delay) and the thesis's 63 % rule. --setpoint-hz instead runs a\n"
        "closed-loop speed step with the gains the robot has (verification)."));
    p.addHelpOption();
    p.addOptions({
        {"robot", "The robot, e.g. blue3.", "ROBOT"},
        {"wheel", "Wheel 0–3.", "N"},
        {"duty", "Duty step, −600…600 PWM steps (open loop).", "STEPS"},
        {"setpoint-hz", "Closed loop: speed-setpoint step, Hall Hz (|·| ≤ 540).", "HZ"},
        {"duration", "Length of the record, s (0.001–1; default 0.3).", "S", "0.3"},
        {"lifted", "Confirm that the robot is lifted (required with --sink)."},
        {"csv", "Write the samples as CSV (t_s,hall_hz, header with robot, wheel, duty, date).", "FILE"},
    });
    WheelSession::addOptions(p);
    if (!p.parse(args)) {
        err << "ssl-station wheel step: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << "ssl-station wheel step: " << message << "\n";
        return 2;
    };
    if (!p.isSet("robot"))
        return usage(QStringLiteral("--robot is required (e.g. --robot blue3)"));
    const auto robot = parseRobotName(p.value("robot"));
    if (!robot)
        return usage(QStringLiteral("--robot \"%1\" is not TEAMID (blue0…blue15, yellow0…yellow15)").arg(p.value("robot")));
    bool ok = false;
    if (!p.isSet("wheel"))
        return usage(QStringLiteral("--wheel is required (0–3)"));
    const int wheel = p.value("wheel").toInt(&ok);
    if (!ok || wheel < 0 || wheel > 3)
        return usage(QStringLiteral("--wheel must be 0, 1, 2 or 3"));
    loop::WheelStepRequest request;
    request.robot = *robot;
    request.wheel = wheel;
    if (p.isSet("setpoint-hz") == p.isSet("duty"))
        return usage(QStringLiteral("give either --duty (open loop) or --setpoint-hz (closed loop)"));
    if (p.isSet("duty")) {
        request.dutySteps = p.value("duty").toInt(&ok);
        if (!ok || request.dutySteps == 0 || std::abs(request.dutySteps) > kMaxDuty)
            return usage(QStringLiteral("--duty must be a non-zero integer in −600…600"));
    } else {
        const double sp = p.value("setpoint-hz").toDouble(&ok);
        if (!ok || !std::isfinite(sp) || sp == 0.0 || std::abs(sp) > 540.0)
            return usage(QStringLiteral("--setpoint-hz must be non-zero, at most 540 Hz either way"));
        request.setpoint_hz = sp;
    }
    request.duration_s = p.value("duration").toDouble(&ok);
    if (!ok || !(request.duration_s >= 0.001 && request.duration_s <= 1.0))
        return usage(QStringLiteral("--duration must be in [0.001, 1] s"));
    if (p.isSet("sink") && !p.isSet("lifted"))
        return usage(QStringLiteral("--lifted: confirm that %1 is lifted (its wheels off the ground)").arg(robotIdName(*robot)));
    request.robotLifted = true; // the simulator lifts its robot itself

    WheelSession session;
    QString error;
    if (!session.open(p, &error))
        return usage(error);
    if (!session.checkRobot(*robot, &error)) {
        err << "ssl-station wheel step: " << error << "\n";
        return session.simulated() ? 2 : 1; // not in the scenario: bad input; silent on the radio: failure
    }
    session.engine().wheelTest(request);
    const loop::WheelTestReport *report = &session.engine().wheelTests().report();
    if (!report->refusal.isEmpty()) {
        err << "ssl-station wheel step: " << report->refusal << "\n";
        return 1;
    }
    session.runUntil([&] { return session.engine().wheelTests().report().step.finished(); }, kTimeout_s);
    const loop::WheelStepStatus &s = session.engine().wheelTests().report().step;
    const QDateTime now = QDateTime::currentDateTimeUtc();
    if (p.isSet("csv") && !s.samples.empty()) {
        const QString e = loop::WheelStepCsv::save(s, now, p.value("csv"));
        if (!e.isEmpty()) {
            err << "ssl-station wheel step: --csv " << e << "\n";
            return 1;
        }
    }
    const bool done = s.state == loop::WheelStepStatus::State::Done;
    if (p.isSet("json")) {
        QJsonArray samples;
        for (size_t i = 0; i < s.samples.size(); ++i)
            samples.append(QJsonObject{{"t_s", s.samples.t[i]}, {"hall_hz", s.samples.value[i]}});
        QJsonObject o{{"robot", robotIdName(s.robot)},
                      {"wheel", s.wheel},
                      {"where", session.where()},
                      {"state", loop::stepStateName(s.state)},
                      {"message", s.message},
                      {"samples", samples},
                      {"total_samples", s.totalSamples},
                      {"chunks", s.chunksReceived},
                      {"resend_requests", s.resendRequests},
                      {"request_repeats", s.requestRepeats}};
        if (s.closedLoop())
            o.insert("setpoint_hz", *s.setpoint_hz);
        else
            o.insert("duty", s.dutySteps);
        if (s.fit && s.fit->model)
            o.insert("fit", fitJson(*s.fit->model));
        else if (s.fit)
            o.insert("fit_error", s.fit->error);
        if (s.fit63 && s.fit63->model)
            o.insert("fit_63", fitJson(*s.fit63->model));
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
    } else {
        out << s.message << "\n";
        out << QStringLiteral("  on %1; %2 chunks, %3 resend requests, %4 request repeats\n")
                   .arg(session.where())
                   .arg(s.chunksReceived)
                   .arg(s.resendRequests)
                   .arg(s.requestRepeats);
        if (s.fit && s.fit->model) {
            const lti::FopdtModel &m = *s.fit->model;
            out << QStringLiteral("  fit: K = %1 Hz/step, tau = %2 ms, delay = %3 ms, rmse = %4 Hz\n")
                       .arg(m.gain, 0, 'f', 4)
                       .arg(m.tau_s * 1e3, 0, 'f', 2)
                       .arg(m.delay_s * 1e3, 0, 'f', 2)
                       .arg(m.rmse, 0, 'f', 2);
        }
        if (s.fit63 && s.fit63->model)
            out << QStringLiteral("  63 % rule: K = %1 Hz/step, tau = %2 ms\n")
                       .arg(s.fit63->model->gain, 0, 'f', 4)
                       .arg(s.fit63->model->tau_s * 1e3, 0, 'f', 2);
        if (p.isSet("csv"))
            out << "  samples written to " << p.value("csv") << "\n";
    }
    return done ? 0 : 1;
}

} // namespace ssl::app
