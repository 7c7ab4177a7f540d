#pragma once

#include "core/CommandSink.h"
#include "core/DetectionSource.h"
#include "core/Team.h"

#include <QString>

#include <memory>
#include <optional>

namespace ssl::net {
class SslVisionReceiver;
class RefereeReceiver;
class GrSimSink;
class SimProtocolSink;
class XBeeSerialLink;
}
namespace ssl::vision {
class VisionDetectionSource;
}

namespace ssl::loop {

class Engine;
class LogReplaySource;

// Builds the engine's live and replayed ports from command-line style specs
// (the GUI's dialogs produce the same strings):
//   sources: camera:SPEC          (FrameSourceFactory spec: index, /dev/videoN, file, folder, pattern, URL)
//            ssl-vision[:ADDR:PORT] (default 224.5.23.2:10006)
//            log:FILE              (a match log, plain or .gz)
//   sinks:   none | simulator (given) | grsim[:ADDR:PORT] (default 127.0.0.1:20011) | radio:PORT[@BAUD]
//            sim-protocol[:ADDR][@PORT[,CONTROL]] (the league's simulation protocol; default 127.0.0.1, port
//            10301 for blue / 10302 for yellow by our team, control port 10300)
//   referee: ADDR:PORT            (default 224.5.23.1:10003)
// ("sim" and "sim-frames" need a scenario; the caller handles them.)
// Sockets and serial ports belong to the thread that calls this: call it on
// the engine's thread. Every failure returns nullopt / null with a message
// naming the spec; nothing throws.
class PortFactory
{
public:
    struct SourceOptions
    {
        QString calibrationPath; // camera: required
        QString thresholdsPath;  // camera: empty = the default thresholds resource
        // ssl-vision: take the sender's stamps as our clock (a synchronised
        // machine) instead of converting them with the estimated offset.
        bool trustVisionStamps = false;
        // camera: VisionConfig::onlineColorUpdate every this many frames (0: off).
        int onlineUpdateEvery_frames = 0;
        // camera: VisionConfig::autoExposure (the station steers the camera's exposure).
        bool autoExposure = false;
    };
    struct BuiltSource
    {
        std::shared_ptr<DetectionSource> source;
        std::shared_ptr<net::SslVisionReceiver> sslVision;
        std::shared_ptr<LogReplaySource> log;
        std::shared_ptr<vision::VisionDetectionSource> vision;
        QString description;
    };
    struct BuiltSink
    {
        std::shared_ptr<CommandSink> sink; // null for "none"
        std::shared_ptr<net::GrSimSink> grSim;
        std::shared_ptr<net::SimProtocolSink> simProtocol;
        std::shared_ptr<net::XBeeSerialLink> radio;
        QString description;
    };

    static bool isSimulatorSource(const QString &spec)
    {
        return spec == QLatin1String("sim") || spec == QLatin1String("sim-frames");
    }
    static std::optional<BuiltSource> createSource(const QString &spec, const SourceOptions &options,
                                                   QString *error);
    // team: the grSim sink sends only this team's commands (others are dropped and counted);
    // the sim-protocol sink drives this team (blue when unset).
    static std::optional<BuiltSink> createSink(const QString &spec, std::shared_ptr<CommandSink> simulator,
                                               QString *error, std::optional<Team> team = std::nullopt);
    // Empty text: the league default.
    static std::shared_ptr<net::RefereeReceiver> createReferee(const QString &endpoint, QString *error);

    // Points the engine at a built source: its clock (log time), field
    // updates (SSL-Vision geometry, log geometry) and the log's referee
    // states. Call on the engine's thread.
    static void attach(Engine &engine, const BuiltSource &source);
};

} // namespace ssl::loop
