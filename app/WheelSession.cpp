#include "WheelSession.h"

#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>

#include <cmath>

namespace ssl::app {

namespace {
constexpr double kSimSlice_s = 0.01;
constexpr double kSettle_s = 0.2;        // the robots report before the first request
constexpr double kReportTimeout_s = 3.0; // a real robot must report within this
constexpr int kPollInterval_ms = 5;

QString scenarioPath(const QString &arg)
{
    if (!arg.contains(QLatin1Char('/')) && !arg.endsWith(QLatin1String(".json")))
        return sim::ScenarioFile::builtInPath(arg);
    return arg;
}
} // namespace

void WheelSession::addOptions(QCommandLineParser &p)
{
    p.addOptions({
        {"sink", "The robot's radio: radio:PORT[@BAUD] (the XBee module, or the field emulator's pty). "
                 "Default: the built-in simulator.", "SPEC"},
        {"scenario", "Simulator scenario name or file (default: thesis-testbed).", "NAME|FILE", "thesis-testbed"},
        {"motor-tau-ms", "Simulator: the wheel motors' time constant τ_m, ms (thesis 46.5).", "MS"},
        {"motor-gain", "Simulator: the wheel motors' gain K_m, Hall Hz per V (thesis 45).", "HZ_PER_V"},
        {"robot-config", "Per-robot wheel files (blue3.json …): stored gains are sent to robots that report "
                         "others; accepted gains and fits are written back.", "DIR"},
        {"json", "Print one JSON object instead of text."},
    });
}

bool WheelSession::open(const QCommandLineParser &p, QString *error)
{
    if (p.isSet("sink")) {
        if (p.isSet("motor-tau-ms") || p.isSet("motor-gain")) {
            *error = QStringLiteral("--motor-tau-ms and --motor-gain set the simulator's motors; not with --sink");
            return false;
        }
        const QString spec = p.value("sink");
        if (!spec.startsWith(QLatin1String("radio:"))) {
            *error = QStringLiteral("--sink \"%1\": only radio:PORT[@BAUD] reaches the robots' firmware").arg(spec);
            return false;
        }
        m_sink = loop::PortFactory::createSink(spec, nullptr, error);
        if (!m_sink)
            return false;
        m_engine = std::make_unique<loop::Engine>();
        m_engine->setSink(m_sink->sink);
        if (!useRobotConfig(p, error))
            return false;
        m_engine->start();
        m_where = m_sink->description;
        return true;
    }
    const sim::ScenarioLoad load = sim::ScenarioFile::load(scenarioPath(p.value("scenario")));
    if (!load.scenario) {
        *error = QStringLiteral("--scenario: %1").arg(load.error);
        return false;
    }
    sim::Scenario s = *load.scenario;
    bool ok = false;
    if (p.isSet("motor-tau-ms")) {
        const double tau = p.value("motor-tau-ms").toDouble(&ok);
        if (!ok || !(tau >= 1.0 && tau <= 1000.0)) {
            *error = QStringLiteral("--motor-tau-ms must be in [1, 1000] ms");
            return false;
        }
        s.wheelMotorTau_s = tau * 1e-3;
    }
    if (p.isSet("motor-gain")) {
        const double k = p.value("motor-gain").toDouble(&ok);
        if (!ok || !(k >= 1.0 && k <= 1000.0)) {
            *error = QStringLiteral("--motor-gain must be in [1, 1000] Hz/V");
            return false;
        }
        s.wheelMotorGain_HzPerV = k;
    }
    m_session = std::make_shared<sim::SimulationSession>(s);
    m_engine = std::make_unique<loop::Engine>();
    m_engine->useSimulation(m_session);
    if (!useRobotConfig(p, error))
        return false;
    m_engine->runFor(kSettle_s);
    m_where = QStringLiteral("simulator (%1)").arg(s.name);
    return true;
}

bool WheelSession::useRobotConfig(const QCommandLineParser &p, QString *error)
{
    if (!p.isSet("robot-config"))
        return true;
    QStringList problems;
    const QMetaObject::Connection c =
        QObject::connect(m_engine.get(), &loop::Engine::message, [&](const QString &m) { problems << m; });
    m_engine->setRobotConfigFolder(p.value("robot-config"));
    QObject::disconnect(c);
    if (!problems.isEmpty()) {
        *error = QStringLiteral("--robot-config: %1").arg(problems.join("; "));
        return false;
    }
    return true;
}

bool WheelSession::checkRobot(RobotId robot, QString *error)
{
    if (m_session) {
        QStringList names;
        for (const auto &r : m_session->scenario().robots) {
            if (r.id == robot)
                return true;
            names << robotIdName(r.id);
        }
        *error = QStringLiteral("--robot: %1 is not in the scenario (robots: %2)").arg(robotIdName(robot), names.join(", "));
        return false;
    }
    const bool reports = runUntil(
        [&] {
            const auto *page = m_engine->radio().page(robot);
            return page && page->telemetry.has_value();
        },
        kReportTimeout_s);
    if (!reports)
        *error = QStringLiteral("--robot: %1 does not report over %2 (no telemetry in %3 s)")
                     .arg(robotIdName(robot), m_where)
                     .arg(kReportTimeout_s);
    return reports;
}

bool WheelSession::runUntil(const std::function<bool()> &done, double timeout_s)
{
    if (m_session) {
        const double end = m_session->time() + timeout_s;
        while (!done() && m_session->time() < end)
            m_engine->runFor(kSimSlice_s);
        return done();
    }
    QElapsedTimer wall;
    wall.start();
    while (!done() && static_cast<double>(wall.elapsed()) * 1e-3 < timeout_s) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, kPollInterval_ms);
        QThread::msleep(1);
    }
    return done();
}

} // namespace ssl::app
