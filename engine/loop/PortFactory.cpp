#include "loop/PortFactory.h"

#include "loop/Engine.h"
#include "loop/LogReplaySource.h"
#include "net/GrSimSink.h"
#include "net/RefereeReceiver.h"
#include "net/SimProtocolSink.h"
#include "net/SslVisionReceiver.h"
#include "net/UdpEndpoint.h"
#include "net/XBeeSerialLink.h"
#include "vision/CalibrationFile.h"
#include "vision/FrameSourceFactory.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionDetectionSource.h"
#include "vision/VisionPipeline.h"

#include <chrono>

namespace ssl::loop {

namespace {

bool fail(QString *error, const QString &text)
{
    if (error)
        *error = text;
    return false;
}

// "PREFIX" or "PREFIX:REST" → REST (empty for the bare prefix); false if the spec is something else.
bool splitPrefix(const QString &spec, const QString &prefix, QString &rest)
{
    if (spec == prefix) {
        rest.clear();
        return true;
    }
    if (spec.startsWith(prefix + QLatin1Char(':'))) {
        rest = spec.mid(prefix.size() + 1);
        return true;
    }
    return false;
}

bool endpoint(const QString &what, const QString &text, const net::UdpEndpoint &fallback, net::UdpEndpoint &out,
              QString *error)
{
    if (text.isEmpty()) {
        out = fallback;
        return true;
    }
    QString why;
    if (!net::UdpEndpoint::parse(text, out, &why))
        return fail(error, QStringLiteral("%1: %2").arg(what, why));
    return true;
}

} // namespace

std::optional<PortFactory::BuiltSource> PortFactory::createSource(const QString &spec, const SourceOptions &options,
                                                                   QString *error)
{
    BuiltSource b;
    QString rest;
    if (splitPrefix(spec, QStringLiteral("ssl-vision"), rest)) {
        net::SslVisionReceiver::Options o;
        if (!endpoint(QStringLiteral("source \"%1\"").arg(spec), rest, net::UdpEndpoint::sslVision(), o.endpoint, error))
            return std::nullopt;
        o.convertStamps = !options.trustVisionStamps;
        auto receiver = std::make_shared<net::SslVisionReceiver>(o);
        QString why;
        if (!receiver->open(&why)) {
            fail(error, QStringLiteral("source \"%1\": cannot listen on %2: %3").arg(spec, o.endpoint.toString(), why));
            return std::nullopt;
        }
        b.sslVision = receiver;
        b.source = receiver;
        b.description = QStringLiteral("SSL-Vision %1").arg(o.endpoint.toString());
        return b;
    }
    if (spec.startsWith(QLatin1String("log:"))) {
        const QString path = spec.mid(4);
        if (path.isEmpty()) {
            fail(error, QStringLiteral("source \"log:\": no file (log:FILE)"));
            return std::nullopt;
        }
        auto player = std::make_shared<net::LogPlayer>();
        QString why;
        if (!player->load(path, &why)) {
            fail(error, QStringLiteral("source \"%1\": %2").arg(spec, why));
            return std::nullopt;
        }
        if (player->visionFrames() == 0) {
            fail(error, QStringLiteral("source \"%1\": the log has no vision frames").arg(spec));
            return std::nullopt;
        }
        player->play();
        b.log = std::make_shared<LogReplaySource>(player);
        b.source = b.log;
        b.description = QStringLiteral("log %1 (%2 frames, %3 s%4)")
                            .arg(path)
                            .arg(player->visionFrames())
                            .arg(player->duration_s(), 0, 'f', 1)
                            .arg(player->loadMessage().isEmpty() ? QString() : QStringLiteral("; ") + player->loadMessage());
        return b;
    }
    if (spec.startsWith(QLatin1String("camera:"))) {
        const QString camera = spec.mid(7);
        if (camera.isEmpty()) {
            fail(error, QStringLiteral("source \"camera:\": no camera (camera:0, camera:/dev/video0, camera:FILE…)"));
            return std::nullopt;
        }
        if (options.calibrationPath.isEmpty()) {
            fail(error, QStringLiteral("source \"%1\": a camera needs its calibration file "
                                       "(--calib FILE, the format CalibrationFile reads)").arg(spec));
            return std::nullopt;
        }
        const vision::CalibrationLoad calib = vision::CalibrationFile::load(options.calibrationPath);
        if (!calib.calibration) {
            fail(error, QStringLiteral("source \"%1\": %2").arg(spec, calib.error));
            return std::nullopt;
        }
        const QString thPath =
            options.thresholdsPath.isEmpty() ? vision::ThresholdsFile::defaultPath() : options.thresholdsPath;
        const vision::ThresholdsLoad th = vision::ThresholdsFile::load(thPath);
        if (!th.thresholds) {
            fail(error, QStringLiteral("source \"%1\": %2").arg(spec, th.error));
            return std::nullopt;
        }
        const int id = calib.calibration->cameraId();
        std::unique_ptr<vision::FrameSource> frames = vision::FrameSourceFactory::create(camera, id);
        QString why;
        if (!frames || !frames->open(why)) {
            fail(error, QStringLiteral("source \"%1\": cannot open the camera: %2").arg(spec, why));
            return std::nullopt;
        }
        frames->close(); // the capture thread opens it again
        auto vision = std::make_shared<vision::VisionDetectionSource>();
        vision::VisionConfig config;
        config.onlineColorUpdate = options.onlineUpdateEvery_frames > 0;
        if (config.onlineColorUpdate)
            config.onlineUpdateEvery_frames = options.onlineUpdateEvery_frames;
        config.autoExposure = options.autoExposure;
        vision->addCamera(std::move(frames), vision::VisionPipeline(id, *th.thresholds, *calib.calibration, config));
        b.vision = vision;
        b.source = vision;
        b.description = QStringLiteral("camera %1 (camera id %2) through vision").arg(camera).arg(id);
        return b;
    }
    fail(error, QStringLiteral("unknown source \"%1\" (sim, sim-frames, camera:SPEC, ssl-vision[:ADDR:PORT], log:FILE)")
                    .arg(spec));
    return std::nullopt;
}

std::optional<PortFactory::BuiltSink> PortFactory::createSink(const QString &spec,
                                                               std::shared_ptr<CommandSink> simulator, QString *error,
                                                               std::optional<Team> team)
{
    BuiltSink b;
    QString rest;
    if (spec == QLatin1String("none")) {
        b.description = QStringLiteral("none");
        return b;
    }
    if (spec == QLatin1String("simulator")) {
        if (!simulator) {
            fail(error, QStringLiteral("sink \"simulator\" needs the simulator as the source (sim or sim-frames)"));
            return std::nullopt;
        }
        b.sink = std::move(simulator);
        b.description = QStringLiteral("simulator");
        return b;
    }
    if (splitPrefix(spec, QStringLiteral("grsim"), rest)) {
        net::GrSimSink::Options o;
        if (!endpoint(QStringLiteral("sink \"%1\"").arg(spec), rest, net::UdpEndpoint::grSimCommands(), o.target, error))
            return std::nullopt;
        if (o.target.address.isNull() || o.target.port == 0) {
            fail(error, QStringLiteral("sink \"%1\": grSim needs an address and a port").arg(spec));
            return std::nullopt;
        }
        o.team = team;
        b.grSim = std::make_shared<net::GrSimSink>(o);
        b.sink = b.grSim;
        b.description = b.grSim->sinkName();
        return b;
    }
    if (spec.startsWith(QLatin1String("sim-protocol@")))
        rest = spec.mid(12); // "@PORT": the default address
    if (spec.startsWith(QLatin1String("sim-protocol@")) || splitPrefix(spec, QStringLiteral("sim-protocol"), rest)) {
        net::SimProtocolSink::Options o;
        o.team = team.value_or(Team::Blue);
        QString why;
        if (!net::SimProtocolSink::parseSpec(rest, o, &why)) {
            fail(error, QStringLiteral("sink \"%1\": %2").arg(spec, why));
            return std::nullopt;
        }
        b.simProtocol = std::make_shared<net::SimProtocolSink>(o);
        b.sink = b.simProtocol;
        b.description = b.simProtocol->sinkName();
        return b;
    }
    if (splitPrefix(spec, QStringLiteral("radio"), rest)) {
        net::XBeeSerialLink::Options o;
        const int at = rest.lastIndexOf(QLatin1Char('@'));
        o.portName = at >= 0 ? rest.left(at) : rest;
        if (at >= 0) {
            bool ok = false;
            o.baud = rest.mid(at + 1).toInt(&ok);
            if (!ok || o.baud < 1200 || o.baud > 4000000) {
                fail(error, QStringLiteral("sink \"%1\": baud must be an integer in [1200, 4000000]").arg(spec));
                return std::nullopt;
            }
        }
        if (o.portName.isEmpty()) {
            fail(error, QStringLiteral("sink \"%1\": no serial port (radio:/dev/ttyUSB0[@115200])").arg(spec));
            return std::nullopt;
        }
        // Telemetry is stamped on the engine's live clock (Unix seconds, like
        // SSL-Vision's captures): the snapshot's telemetry age is the engine's
        // now minus this stamp, so a link-local clock would make every report
        // look 1.7e9 s old and the status panel show "no reply" for ever.
        auto link = std::make_shared<net::XBeeSerialLink>(o, [] {
            using namespace std::chrono;
            return duration<double>(system_clock::now().time_since_epoch()).count();
        });
        QString why;
        if (!link->start(&why)) {
            link->stop();
            fail(error, QStringLiteral("sink \"%1\": cannot open %2: %3").arg(spec, o.portName, why));
            return std::nullopt;
        }
        b.radio = link;
        b.sink = link;
        b.description = QStringLiteral("XBee radio %1 @ %2").arg(o.portName).arg(o.baud);
        return b;
    }
    fail(error, QStringLiteral("unknown sink \"%1\" (none, simulator, grsim[:ADDR:PORT], sim-protocol[:ADDR][@PORT], radio:PORT[@BAUD])").arg(spec));
    return std::nullopt;
}

std::shared_ptr<net::RefereeReceiver> PortFactory::createReferee(const QString &text, QString *error)
{
    net::RefereeReceiver::Options o;
    if (!endpoint(QStringLiteral("referee \"%1\"").arg(text), text, net::UdpEndpoint::referee(), o.endpoint, error))
        return nullptr;
    auto referee = std::make_shared<net::RefereeReceiver>(o);
    QString why;
    if (!referee->open(&why)) {
        fail(error, QStringLiteral("referee: cannot listen on %1: %2").arg(o.endpoint.toString(), why));
        return nullptr;
    }
    return referee;
}

void PortFactory::attach(Engine &engine, const BuiltSource &source)
{
    engine.setSource(source.source);
    if (source.log) {
        std::shared_ptr<LogReplaySource> log = source.log;
        engine.setClock([log] { return log->time(); });
        engine.setCycleHook([log](Engine &e) {
            for (const net::RefereeState &s : log->player().takeRefereeStates())
                e.applyReferee(s);
            if (const auto g = log->player().geometryAt(log->time()))
                e.setField(*g);
        });
    } else if (source.sslVision) {
        std::shared_ptr<net::SslVisionReceiver> receiver = source.sslVision;
        engine.setClock({});
        engine.setCycleHook([receiver](Engine &e) {
            if (const auto g = receiver->geometry())
                e.setField(*g);
        });
    } else {
        engine.setClock({});
        engine.setCycleHook({});
    }
}

} // namespace ssl::loop
