#include "FieldEmulatorCommand.h"

#include "InterruptGuard.h"

#include "net/UdpEndpoint.h"
#include "sim/FieldEmulator.h"
#include "sim/ScenarioFile.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <csignal>

namespace ssl::app {

namespace {

constexpr double kMaxDuration_s = 7.0 * 24 * 3600;
constexpr int kSignalPoll_ms = 100;

QString scenarioPath(const QString &arg)
{
    if (!arg.contains(QLatin1Char('/')) && !arg.endsWith(QLatin1String(".json")))
        return sim::ScenarioFile::builtInPath(arg);
    return arg;
}

QString robotName(RobotId id)
{
    return QStringLiteral("%1%2").arg(teamName(id.team)).arg(id.id);
}

} // namespace

int FieldEmulatorCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Emulate a field on this machine: the scenario runs on the wall clock, its detections go out\n"
        "as SSL-Vision packets (SSL_WrapperPacket, geometry once a second) to --vision, and its robots'\n"
        "radio sits behind a pseudo-terminal that the station opens as its XBee serial port\n"
        "(the robots run their real firmware). Scenario radio latency, jitter and loss apply.\n"
        "Built-in scenarios: thesis-testbed, thesis-table-5-2, division-b-11v11; or a scenario JSON file."));
    p.addHelpOption();
    p.addOptions({
        {"scenario", "Scenario name or file (default: thesis-testbed).", "NAME|FILE", "thesis-testbed"},
        {"vision", "Where to send SSL-Vision packets (required), e.g. 127.0.0.1:10006.", "ADDR:PORT"},
        {"duration", "Seconds to run (default: until Ctrl+C).", "S"},
        {"radio-link", "Also make a symbolic link at PATH to the pty, a stable name for the station.", "PATH"},
        {"radio-loss", "Override the scenario's radio packet loss (0–1, each way).", "P"},
        {"radio-latency-ms", "Override the scenario's one-way radio latency.", "MS"},
        {"frame-rate", "Vision frames per second (default 60).", "HZ", "60"},
        {"clock", "The clock vision stamps t_capture/t_sent with: unix (as SSL-Vision; default),\n"
                  "since-start[,drift:PPM] (seconds since the emulator started, as grSim; grSim's 17 ms ticks\n"
                  "run its clock 2 % slow: since-start,drift:-19608), or offset:S[,drift:PPM]\n"
                  "(Unix time S seconds off, running PPM parts per million fast: a camera machine's clock).",
         "CLOCK", "unix"},
        {"frames", "Stop after this many vision packets (and at the latest after --duration).", "N"},
    });
    auto usage = [&](const QString &message) {
        err << "ssl-station field-emulator: " << message << "\n";
        return 2;
    };
    if (!p.parse(args))
        return usage(p.errorText());
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    if (!p.positionalArguments().isEmpty())
        return usage(QStringLiteral("unexpected argument \"%1\"").arg(p.positionalArguments().first()));
    if (!p.isSet("vision"))
        return usage(QStringLiteral("--vision ADDR:PORT is required (e.g. 127.0.0.1:10006)"));
    sim::FieldEmulator::Options options;
    QString error;
    if (!net::UdpEndpoint::parse(p.value("vision"), options.vision, &error))
        return usage(QStringLiteral("--vision: %1").arg(error));
    const QHostAddress &to = options.vision.address;
    if (to.isNull() || to == QHostAddress::Any || to == QHostAddress::AnyIPv4 || to == QHostAddress::AnyIPv6 ||
        options.vision.port == 0)
        return usage(QStringLiteral("--vision: \"%1\" needs an address and a port to send to").arg(p.value("vision")));
    bool ok = false;
    double duration = -1.0;
    if (p.isSet("duration")) {
        duration = p.value("duration").toDouble(&ok);
        if (!ok || !(duration > 0.0) || duration > kMaxDuration_s)
            return usage(QStringLiteral("--duration must be a positive number of seconds (at most a week)"));
    }
    options.frameRate_hz = p.value("frame-rate").toDouble(&ok);
    if (!ok || !(options.frameRate_hz >= 1.0 && options.frameRate_hz <= 1000.0))
        return usage(QStringLiteral("--frame-rate must be in [1, 1000] Hz"));
    options.radioLinkPath = p.value("radio-link");
    if (!sim::FieldEmulator::VisionClock::parse(p.value("clock"), options.visionClock, &error))
        return usage(QStringLiteral("--%1").arg(error));
    if (p.isSet("frames")) {
        const qlonglong frames = p.value("frames").toLongLong(&ok);
        if (!ok || frames < 1)
            return usage(QStringLiteral("--frames must be a positive whole number of packets"));
        options.frameLimit = static_cast<std::uint64_t>(frames);
    }

    const sim::ScenarioLoad load = sim::ScenarioFile::load(scenarioPath(p.value("scenario")));
    if (!load.scenario) {
        err << "ssl-station field-emulator: " << load.error << "\n";
        return 1;
    }
    sim::Scenario scenario = *load.scenario;
    if (p.isSet("radio-loss")) {
        const double loss = p.value("radio-loss").toDouble(&ok);
        if (!ok || !(loss >= 0.0 && loss <= 1.0))
            return usage(QStringLiteral("--radio-loss must be in [0, 1]"));
        scenario.radio.lossProbability = loss;
        scenario.radio.commandLossProbability.reset();
    }
    if (p.isSet("radio-latency-ms")) {
        const double ms = p.value("radio-latency-ms").toDouble(&ok);
        if (!ok || !(ms >= 0.0 && ms <= 1000.0))
            return usage(QStringLiteral("--radio-latency-ms must be in [0, 1000]"));
        scenario.radio.latency_s = ms * 1e-3;
        scenario.radio.jitter_s = std::min(scenario.radio.jitter_s, scenario.radio.latency_s);
    }
    if (!QCoreApplication::instance()) {
        err << "ssl-station field-emulator: needs an application object\n";
        return 1;
    }

    sim::FieldEmulator emulator(scenario, options);
    if (!emulator.start(&error)) {
        err << "ssl-station field-emulator: " << error << "\n";
        return 1;
    }
    const QString port = emulator.stationPort();
    out << QStringLiteral("field emulator: scenario %1, %2 robots\n").arg(scenario.name).arg(scenario.robots.size());
    out << QStringLiteral("  vision: SSL-Vision packets to %1 at %2 Hz, stamped on the %3 clock\n")
               .arg(options.vision.toString())
               .arg(options.frameRate_hz, 0, 'g', 4)
               .arg(options.visionClock.toString());
    out << QStringLiteral("  radio:  XBee serial port %1").arg(emulator.radioPort());
    if (!options.radioLinkPath.isEmpty())
        out << QStringLiteral(" (link %1)").arg(options.radioLinkPath);
    out << QStringLiteral(", latency %1 ms, loss %2 %\n")
               .arg(scenario.radio.latency_s * 1e3, 0, 'f', 1)
               .arg(scenario.radio.lossProbability * 100.0, 0, 'f', 0);
    QString gotoExample;
    if (!scenario.robots.empty()) {
        const auto &r = scenario.robots.front();
        gotoExample = QStringLiteral(" --goto %1:%2,%3").arg(robotName(r.id)).arg(r.position_m.x() + 0.5, 0, 'f', 2).arg(r.position_m.y(), 0, 'f', 2);
    }
    out << "start the station against it (in another terminal):\n"
        << QStringLiteral("  ssl-station run --source ssl-vision:%1 --sink radio:%2%3 --duration 30\n")
               .arg(options.vision.toString(), port, gotoExample);
    if (options.frameLimit > 0)
        out << QStringLiteral("running for %1 vision packets%2\n")
                   .arg(options.frameLimit)
                   .arg(duration > 0.0 ? QStringLiteral(" or %1 s").arg(duration) : QString());
    else
        out << (duration > 0.0 ? QStringLiteral("running for %1 s\n").arg(duration) : QStringLiteral("running until Ctrl+C\n"));
    out.flush();

    QEventLoop loop;
    QObject::connect(&emulator, &sim::FieldEmulator::message, &loop, [&](const QString &text) {
        err << "ssl-station field-emulator: " << text << "\n";
        err.flush();
    });
    QObject::connect(&emulator, &sim::FieldEmulator::frameLimitReached, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    InterruptGuard interrupts;
    QTimer signalPoll;
    QObject::connect(&signalPoll, &QTimer::timeout, &loop, [&] {
        if (InterruptGuard::interrupted())
            loop.quit();
    });
    signalPoll.start(kSignalPoll_ms);
    if (duration > 0.0)
        QTimer::singleShot(static_cast<int>(std::lround(duration * 1e3)), &loop, &QEventLoop::quit);
    loop.exec();
    emulator.stop();

    const auto &s = emulator.stats();
    out << QStringLiteral("stopped after %1 s simulated (%2 s of stalls skipped): %3 vision packets (%4 failed), "
                          "radio %5 bytes in, %6 out, %7 dropped (station's port closed or full)\n")
               .arg(emulator.time(), 0, 'f', 2)
               .arg(s.skipped_s, 0, 'f', 2)
               .arg(s.framesPublished)
               .arg(s.publishErrors)
               .arg(s.bytesFromStation)
               .arg(s.bytesToStation)
               .arg(s.bytesDropped);
    for (const auto &r : emulator.truth().robots)
        out << QStringLiteral("  %1 at (%2, %3) m\n").arg(robotName(r.robot)).arg(r.position_m.x(), 0, 'f', 3).arg(r.position_m.y(), 0, 'f', 3);
    return 0;
}

} // namespace ssl::app
