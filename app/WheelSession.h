#pragma once

#include "loop/Engine.h"
#include "loop/PortFactory.h"

#include <QCommandLineParser>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace ssl::sim {
class SimulationSession;
}

namespace ssl::app {

// What `ssl-station wheel step` and `wheel gains` share: the options that
// pick where the robot is (--sink radio:PORT, or the built-in simulator with
// --scenario and the overridden motor constants), an engine on it, and
// waiting for the workflow (virtual time on the simulator, the wall clock on
// a radio).
class WheelSession
{
public:
    static void addOptions(QCommandLineParser &p);

    // Reads the options and starts; false with a message naming the option.
    bool open(const QCommandLineParser &p, QString *error);
    // The robot is there: in the scenario, or reporting over the radio (waits for it).
    bool checkRobot(RobotId robot, QString *error);
    // Runs until done() or the timeout (simulated or wall-clock seconds).
    bool runUntil(const std::function<bool()> &done, double timeout_s);

    loop::Engine &engine() { return *m_engine; }
    bool simulated() const { return m_session != nullptr; }
    QString where() const { return m_where; }

private:
    bool useRobotConfig(const QCommandLineParser &p, QString *error);

    std::shared_ptr<sim::SimulationSession> m_session;
    std::optional<loop::PortFactory::BuiltSink> m_sink;
    std::unique_ptr<loop::Engine> m_engine;
    QString m_where;
};

} // namespace ssl::app
