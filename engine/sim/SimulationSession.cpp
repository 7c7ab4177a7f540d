#include "sim/SimulationSession.h"

#include <algorithm>
#include <iterator>

#include <cmath>
#include <stdexcept>

namespace ssl::sim {

SimulationSession::SimulationSession(const Scenario &scenario, const Options &options)
    : m_scenario(scenario)
    , m_options(options)
    , m_linkRng(scenario.seed ^ 0x6c696e6bull)
{
    if (!(options.frameRate_hz >= 1.0 && options.frameRate_hz <= 1000.0))
        throw std::invalid_argument("simulation frame rate must be 1–1000 Hz");
    build();
}

void SimulationSession::build()
{
    m_world = m_scenario.instantiate();
    m_detector.emplace(m_scenario.vision, m_scenario.seed);
    m_cameraSplit.reset();
    if (!m_scenario.visionRealism.isPlain())
        m_cameraSplit.emplace(m_scenario.field, m_scenario.vision, m_scenario.visionRealism, m_scenario.seed);
    m_nextFrame_s = 0.0;
    m_frameNumber = 0;
    m_detections.clear();
    m_frames.clear();
    m_telemetry.clear();
    m_links[0].clear();
    m_links[1].clear();
    m_linkRng.seed(m_scenario.seed ^ 0x6c696e6bull);
    if (m_options.output != Output::Detections) {
        if (!m_rig) { // the cameras' ray maps and backgrounds are built once
            CameraRig::Options rigOptions = m_options.rig;
            rigOptions.frameRate_hz = m_options.frameRate_hz;
            m_rig = CameraRig::thesisPair(m_scenario.field, rigOptions);
            SyntheticCamera::Options cam = m_options.camera;
            cam.field = m_scenario.field;
            m_cameras = SyntheticCamera::fromRig(*m_rig, cam);
        }
    }
}

void SimulationSession::setSpeedFactor(double factor)
{
    if (!(factor > 0.0 && factor <= 100.0))
        throw std::invalid_argument("speed factor must be in (0, 100]");
    m_speed = factor;
}

void SimulationSession::advance(double simSeconds)
{
    const double dt = m_world->config().physicsStep_s;
    const auto steps = static_cast<long long>(std::floor(simSeconds / dt + 1e-9));
    for (long long i = 0; i < steps; ++i) {
        deliverCommands();
        produceFrames();
        m_world->step();
        const std::vector<std::uint8_t> bytes = m_world->stationReceive();
        if (!bytes.empty()) {
            auto t = m_codec.decode(bytes.data(), bytes.size(), m_world->time());
            m_telemetry.insert(m_telemetry.end(), t.begin(), t.end());
        }
    }
}

void SimulationSession::advanceWallClock(double elapsed_s)
{
    if (m_paused || !(elapsed_s > 0.0))
        return;
    // Whole physics steps only; the remainder carries over, so pacing does not drift.
    m_wallDebt_s += elapsed_s * m_speed;
    const double dt = m_world->config().physicsStep_s;
    const double whole = std::floor(m_wallDebt_s / dt) * dt;
    m_wallDebt_s -= whole;
    advance(whole + 1e-12);
}

void SimulationSession::produceFrames()
{
    const double now = m_world->time();
    if (now + 1e-12 < m_nextFrame_s)
        return;
    const double period = 1.0 / m_options.frameRate_hz;
    m_nextFrame_s += period;
    const WorldTruth truth = m_world->truth();
    if (m_options.output != Output::CameraFrames) {
        if (m_cameraSplit) {
            for (DetectionFrame &f : m_cameraSplit->detect(truth))
                m_detections.push_back(std::move(f));
        } else {
            m_detections.push_back(m_detector->detect(truth));
        }
    }
    if (m_options.output != Output::Detections) {
        for (SyntheticCamera &c : m_cameras)
            m_frames.push_back(c.render(truth, m_frameNumber));
    }
    ++m_frameNumber;
}

bool SimulationSession::setCameraExposure(int cameraId, double factor)
{
    for (SyntheticCamera &c : m_cameras)
        if (c.cameraId() == cameraId) {
            c.setExposure(factor);
            return true;
        }
    return false;
}

bool SimulationSession::setCameraWhiteBalance(int cameraId, double blue, double red)
{
    for (SyntheticCamera &c : m_cameras)
        if (c.cameraId() == cameraId) {
            c.setWhiteBalance(blue, red);
            return true;
        }
    return false;
}

void SimulationSession::placeRobot(RobotId id, const Eigen::Vector2d &position, double orientation)
{
    m_world->placeRobot(id, position, orientation);
}

void SimulationSession::placeBall(const Eigen::Vector2d &position, const Eigen::Vector2d &velocity)
{
    m_world->placeBall({position.x(), position.y(), 0.0}, {velocity.x(), velocity.y(), 0.0});
}

void SimulationSession::reset()
{
    build();
}

std::vector<DetectionFrame> SimulationSession::takeDetections()
{
    // A frame is delivered when vision would have sent it (capture + the
    // scenario's vision latency), so the station sees the latency it has to
    // predict across.
    std::vector<DetectionFrame> out;
    const double now = m_world->time() + 1e-9;
    const auto due = std::stable_partition(m_detections.begin(), m_detections.end(),
                                           [now](const DetectionFrame &f) { return f.sentTime_s <= now; });
    out.assign(std::make_move_iterator(m_detections.begin()), std::make_move_iterator(due));
    m_detections.erase(m_detections.begin(), due);
    return out;
}

std::vector<CameraFrame> SimulationSession::takeCameraFrames()
{
    std::vector<CameraFrame> out;
    out.swap(m_frames);
    return out;
}

void SimulationSession::stepSimulator()
{
    pause();
    advance(1.0 / frameRate());
}

void SimulationSession::sendCommands(const std::vector<RobotCommand> &commands)
{
    if (!m_options.commandLinks) {
        for (const RobotCommand &c : commands) {
            const std::vector<std::uint8_t> frame = m_codec.encode(c);
            m_world->stationTransmit(frame.data(), frame.size());
        }
        return;
    }
    // Per team: the batch is lost, or queued for delay ± jitter (never
    // overtaking the one ahead: a link does not reorder).
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int t = 0; t < 2; ++t) {
        const Team team = t == 0 ? Team::Blue : Team::Yellow;
        const Scenario::CommandLink &link = t == 0 ? m_scenario.blueLink : m_scenario.yellowLink;
        LinkBatch batch{time(), {}};
        for (const RobotCommand &c : commands)
            if (c.robot.team == team)
                batch.commands.push_back(c);
        if (batch.commands.empty())
            continue;
        if (link.loss > 0.0 && unit(m_linkRng) < link.loss)
            continue;
        const double jitter = link.jitter_s > 0.0 ? link.jitter_s * (2.0 * unit(m_linkRng) - 1.0) : 0.0;
        batch.deliverAt_s = time() + std::max(0.0, link.delay_s + jitter);
        if (!m_links[t].empty())
            batch.deliverAt_s = std::max(batch.deliverAt_s, m_links[t].back().deliverAt_s);
        m_links[t].push_back(std::move(batch));
    }
    deliverCommands();
}

void SimulationSession::deliverCommands()
{
    const double now = time() + 1e-9;
    for (auto &queue : m_links) {
        while (!queue.empty() && queue.front().deliverAt_s <= now) {
            for (const RobotCommand &c : queue.front().commands) {
                const std::vector<std::uint8_t> frame = m_codec.encode(c);
                m_world->stationTransmit(frame.data(), frame.size());
            }
            queue.pop_front();
        }
    }
}

void SimulationSession::setRealism(const SimRealism &realism)
{
    QString why;
    if (!SimRealism::validate(realism, &why))
        throw std::invalid_argument(why.toStdString());
    realism.applyTo(m_scenario);
    m_detector->setNoise(m_scenario.vision);
    if (m_scenario.visionRealism.isPlain())
        m_cameraSplit.reset();
    else if (m_cameraSplit)
        m_cameraSplit->setNoise(m_scenario.vision, m_scenario.visionRealism);
    else
        m_cameraSplit.emplace(m_scenario.field, m_scenario.vision, m_scenario.visionRealism, m_scenario.seed);
    m_world->setBallParams(m_scenario.ballPhysics);
    m_world->setBody(m_scenario.body);
}

bool SimulationSession::sendServiceMessage(RobotId robot, const std::vector<std::uint8_t> &message)
{
    const std::vector<std::uint8_t> frame = m_codec.encodeService(robot, message);
    m_world->stationTransmit(frame.data(), frame.size());
    return true;
}

std::vector<RobotTelemetry> SimulationSession::takeTelemetry()
{
    std::vector<RobotTelemetry> out;
    out.swap(m_telemetry);
    return out;
}

std::optional<SinkFeedback> SimulationSession::feedback() const
{
    SinkFeedback f;
    for (const auto &r : m_world->robots())
        f.ballContact[r->id()] = m_world->hasBall() && r->ballAtDribbler(m_world->ball());
    return f;
}

} // namespace ssl::sim
