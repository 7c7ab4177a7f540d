#include "sim/WorldSimulator.h"

#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ssl::sim {

std::uint64_t WorldSimulator::moduleAddress(RobotId id)
{
    // Digi's OUI prefix, then team and id: what a team would program into its modules.
    return 0x0013A20000000000ull | (static_cast<std::uint64_t>(id.team == Team::Yellow) << 8) |
           static_cast<std::uint64_t>(id.id);
}

namespace {

std::vector<std::uint8_t> receivePacket(std::uint64_t source, const std::uint8_t *rf, size_t length)
{
    fw::XBeeReceivePacket p;
    p.source64 = source;
    p.source16 = 0xFFFE;
    p.rfData = rf;
    p.rfLength = length;
    std::vector<std::uint8_t> out(fw::kXBeeMaxFrameData + fw::kXBeeFrameOverhead);
    out.resize(fw::encodeReceivePacket(p, out.data(), out.size()));
    return out;
}
} // namespace

// 0x10 frames the station writes: to the robot whose module has the
// destination address, or to every robot for the broadcast address (their
// firmware then keeps what is addressed to it). Unknown addresses reach no one.
class WorldSimulator::StationFrames final : public fw::XBeeFrameHandler
{
public:
    explicit StationFrames(WorldSimulator &w) : m_world(w) {}
    void onFrame(const std::uint8_t *frameData, size_t length) override
    {
        fw::XBeeTransmitRequest request;
        if (!fw::decodeTransmitRequest(frameData, length, request))
            return; // AT commands and the like: the simulated module ignores them
        const auto frame = receivePacket(0x0013A200FFFFFFFFull, request.rfData, request.rfLength);
        const bool broadcast = request.destination64 == fw::kXBeeBroadcast64;
        for (size_t i = 0; i < m_world.m_robots.size(); ++i)
            if (broadcast || moduleAddress(m_world.m_robots[i]->id()) == request.destination64)
                m_world.m_radio.send(m_world.time(), static_cast<int>(i), frame);
    }

private:
    WorldSimulator &m_world;
};

// 0x10 frames a robot's firmware writes: to the station, as 0x90 from that robot.
class WorldSimulator::RobotFrames final : public fw::XBeeFrameHandler
{
public:
    RobotFrames(WorldSimulator &w, RobotId id) : m_world(w), m_id(id) {}
    void onFrame(const std::uint8_t *frameData, size_t length) override
    {
        fw::XBeeTransmitRequest request;
        if (!fw::decodeTransmitRequest(frameData, length, request))
            return;
        m_world.m_radio.send(m_world.time(), RadioLinkModel::kStation,
                             receivePacket(moduleAddress(m_id), request.rfData, request.rfLength));
    }

private:
    WorldSimulator &m_world;
    RobotId m_id;
};

WorldSimulator::WorldSimulator(const WorldSimulatorConfig &config)
    : m_config(config)
    , m_goals(config.field)
    , m_radio(config.radio, config.seed)
    , m_rng(config.seed ^ 0x6b69636bull)
    , m_stationFrames(std::make_unique<StationFrames>(*this))
{
    if (!(config.physicsStep_s > 0.0) || config.physicsStep_s > 0.001 + 1e-12)
        throw std::invalid_argument("physics step must be in (0, 1 ms]");
    m_stepsPerFirmwareTick = std::max(1, static_cast<int>(std::lround(0.002 / config.physicsStep_s)));
    m_ball.setParams(config.ball);
}

WorldSimulator::~WorldSimulator() = default;

void WorldSimulator::setBallParams(const SimBall::Params &params)
{
    m_config.ball = params;
    m_ball.setParams(params);
}

void WorldSimulator::setBody(const RobotPhysicsParams &body)
{
    m_config.body = body;
    for (auto &r : m_robots)
        if (!m_bodies.count(r->id()))
            r->setBody(body);
}

void WorldSimulator::setRobotBody(RobotId id, const RobotPhysicsParams &body)
{
    m_bodies[id] = body;
    if (SimRobot *r = robot(id))
        r->setBody(body);
}

const RobotPhysicsParams &WorldSimulator::bodyOf(RobotId id) const
{
    const auto it = m_bodies.find(id);
    return it != m_bodies.end() ? it->second : m_config.body;
}

SimRobot &WorldSimulator::addRobot(RobotId id, const Eigen::Vector2d &position, double orientation)
{
    if (id.id < 0 || id.id > 15)
        throw std::invalid_argument("robot id must be 0–15");
    int inTeam = 0;
    for (const auto &r : m_robots) {
        if (r->id() == id)
            throw std::invalid_argument("duplicate robot id");
        inTeam += r->id().team == id.team ? 1 : 0;
    }
    if (inTeam >= kMaxRobotsPerTeam)
        throw std::invalid_argument("a team has at most 11 robots");
    auto robot = std::make_unique<SimRobot>(id, bodyOf(id), m_config.wheels);
    robot->place(position, orientation);
    m_robots.push_back(std::move(robot));
    m_robotParsers.emplace_back();
    m_touching.assign(m_robots.size(), std::vector<bool>(m_robots.size(), false));
    m_ballTouching.assign(m_robots.size(), false);
    return *m_robots.back();
}

bool WorldSimulator::removeRobot(RobotId id)
{
    for (size_t i = 0; i < m_robots.size(); ++i) {
        if (m_robots[i]->id() == id) {
            m_robots.erase(m_robots.begin() + static_cast<long>(i));
            m_robotParsers.erase(m_robotParsers.begin() + static_cast<long>(i));
            m_touching.assign(m_robots.size(), std::vector<bool>(m_robots.size(), false));
            m_ballTouching.assign(m_robots.size(), false);
            return true;
        }
    }
    return false;
}

SimRobot *WorldSimulator::robot(RobotId id)
{
    for (auto &r : m_robots)
        if (r->id() == id)
            return r.get();
    return nullptr;
}

void WorldSimulator::placeRobot(RobotId id, const Eigen::Vector2d &position, double orientation)
{
    if (SimRobot *r = robot(id))
        r->place(position, orientation);
}

void WorldSimulator::placeBall(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity)
{
    m_ball.place(position, velocity);
    m_hasBall = true;
}

void WorldSimulator::step()
{
    const double dt = m_config.physicsStep_s;
    exchangeRadio();
    if (m_steps % static_cast<std::uint64_t>(m_stepsPerFirmwareTick) == 0) {
        for (auto &r : m_robots)
            r->firmwareStep();
    }
    for (auto &r : m_robots)
        r->bodyStep(dt);
    collideRobots();
    for (auto &r : m_robots)
        collideWalls(*r);
    if (m_hasBall) {
        for (size_t i = 0; i < m_robots.size(); ++i) {
            SimRobot &r = *m_robots[i];
            const bool kicked = r.interactWithBall(m_ball, dt, m_rng);
            const bool touching = collideBall(r) || r.ballAtDribbler(m_ball);
            if (kicked || (touching && !m_ballTouching[i])) {
                SimEvent e;
                e.kind = kicked ? SimEvent::Kind::Kick : SimEvent::Kind::BallTouch;
                e.robot = r.id();
                e.position_m = m_ball.position().head<2>();
                e.robotPosition_m = r.position();
                e.ballVelocity_mps = m_ball.velocity().head<2>();
                e.chip = kicked && m_ball.velocity().z() > 0.0;
                record(e);
            }
            m_ballTouching[i] = touching || kicked;
        }
        m_ball.step(dt, m_config.field.wallX(), m_config.field.wallY(), &m_goals);
    }
    ++m_steps;
}

void WorldSimulator::advance(double duration_s)
{
    const auto n = static_cast<std::uint64_t>(std::llround(duration_s / m_config.physicsStep_s));
    for (std::uint64_t i = 0; i < n; ++i)
        step();
}

void WorldSimulator::collideRobots()
{
    const double e = m_config.body.restitution;
    for (size_t i = 0; i < m_robots.size(); ++i) {
        for (size_t j = i + 1; j < m_robots.size(); ++j) {
            SimRobot &a = *m_robots[i], &b = *m_robots[j];
            const Eigen::Vector2d d = b.position() - a.position();
            const double dist = d.norm();
            const double minDist = a.body().radius_m + b.body().radius_m;
            const bool touching = dist < minDist;
            if (touching && !m_touching[i][j]) {
                ++m_robotCollisions;
                SimEvent contact;
                contact.kind = SimEvent::Kind::RobotContact;
                contact.robot = a.id();
                contact.other = b.id();
                contact.robotPosition_m = a.position();
                contact.otherPosition_m = b.position();
                contact.position_m = 0.5 * (a.position() + b.position());
                contact.velocity_mps = a.velocity();
                contact.otherVelocity_mps = b.velocity();
                record(contact);
            }
            m_touching[i][j] = touching;
            if (!touching)
                continue;
            const Eigen::Vector2d n = dist > 1e-12 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1.0, 0.0);
            const double ma = a.body().mass_kg, mb = b.body().mass_kg;
            // Separate in proportion to the other's mass, then exchange momentum along n.
            const double overlap = minDist - dist;
            a.setPosition(a.position() - n * overlap * mb / (ma + mb));
            b.setPosition(b.position() + n * overlap * ma / (ma + mb));
            const double vn = (b.velocity() - a.velocity()).dot(n);
            if (vn < 0.0) {
                const double impulse = -(1.0 + e) * vn / (1.0 / ma + 1.0 / mb);
                a.setVelocity(a.velocity() - n * impulse / ma);
                b.setVelocity(b.velocity() + n * impulse / mb);
            }
        }
    }
}

void WorldSimulator::collideWalls(SimRobot &r)
{
    const double e = m_config.body.restitution;
    Eigen::Vector2d p = r.position(), v = r.velocity();
    const double limX = m_config.field.wallX() - r.body().radius_m;
    const double limY = m_config.field.wallY() - r.body().radius_m;
    bool hit = false;
    if (std::abs(p.x()) > limX) {
        p.x() = std::copysign(limX, p.x());
        if (v.x() * p.x() > 0.0) {
            v.x() = -e * v.x();
            hit = true;
        }
    }
    if (std::abs(p.y()) > limY) {
        p.y() = std::copysign(limY, p.y());
        if (v.y() * p.y() > 0.0) {
            v.y() = -e * v.y();
            hit = true;
        }
    }
    // The goals' walls are higher than a robot: they stop it like the boundary does.
    Eigen::Vector2d pushed = p;
    if (m_goals.push(pushed, r.body().radius_m, e, {&v})) {
        hit = hit || (pushed - p).norm() > 1e-9;
        p = pushed;
    }
    m_wallCollisions += hit ? 1 : 0;
    r.setPosition(p);
    r.setVelocity(v);
}

bool WorldSimulator::collideBall(SimRobot &r)
{
    if (m_ball.position().z() > r.body().height_m + SimBall::kRadius_m)
        return false; // flying over
    // The robot is a circle with its front cut flat (where kicker and dribbler are).
    const Eigen::Vector2d heading(std::cos(r.orientation()), std::sin(r.orientation()));
    const Eigen::Vector2d d = m_ball.position().head<2>() - r.position();
    const double along = d.dot(heading);
    const double across = d.dot(Eigen::Vector2d(-heading.y(), heading.x()));
    const double front = r.body().frontDistance_m;
    const double chord = std::sqrt(std::max(0.0, r.body().radius_m * r.body().radius_m - front * front));
    Eigen::Vector2d n;
    double penetration;
    if (along > front && std::abs(across) <= chord) {
        n = heading;
        penetration = front + SimBall::kRadius_m - along;
    } else {
        const double dist = d.norm();
        if (dist < 1e-12)
            return true;
        n = d / dist;
        penetration = r.body().radius_m + SimBall::kRadius_m - dist;
    }
    // A touch starts a hair before the bodies overlap (the previous step pushed the ball out to contact).
    constexpr double kTouchMargin_m = 0.002;
    if (penetration <= -kTouchMargin_m)
        return false;
    if (penetration <= 0.0)
        return true;
    Eigen::Vector3d p = m_ball.position();
    p.head<2>() += n * penetration;
    m_ball.setPosition(p);
    // The robot is 50× heavier: the ball bounces off it as off a moving wall.
    constexpr double kBallRobotRestitution = 0.5;
    Eigen::Vector3d v = m_ball.velocity();
    const double vn = (v.head<2>() - r.velocity()).dot(n);
    if (vn < 0.0) {
        v.head<2>() -= (1.0 + kBallRobotRestitution) * vn * n;
        m_ball.setVelocity(v); // bounced: it rolls off (a kicked ball leaving the kicker keeps sliding)
    }
    return true;
}

void WorldSimulator::record(SimEvent e)
{
    e.sequence = m_eventCount++;
    e.time_s = time();
    m_events.push_back(e);
    while (m_events.size() > kEventHistory)
        m_events.pop_front();
}

std::vector<SimEvent> WorldSimulator::eventsSince(std::uint64_t sequence) const
{
    std::vector<SimEvent> out;
    for (auto it = m_events.rbegin(); it != m_events.rend() && it->sequence >= sequence; ++it)
        out.push_back(*it);
    std::reverse(out.begin(), out.end());
    return out;
}

void WorldSimulator::exchangeRadio()
{
    // Robots' outgoing bytes go on the air; due packets are handed over.
    for (size_t i = 0; i < m_robots.size(); ++i) {
        const std::vector<std::uint8_t> &bytes = m_robots[i]->takeRadio();
        if (!bytes.empty()) {
            RobotFrames handler(*this, m_robots[i]->id());
            m_robotParsers[i].feed(bytes.data(), bytes.size(), handler);
        }
    }
    for (RadioLinkModel::Packet &p : m_radio.due(time())) {
        if (p.destination == RadioLinkModel::kStation)
            m_toStation.insert(m_toStation.end(), p.bytes.begin(), p.bytes.end());
        else if (p.destination >= 0 && static_cast<size_t>(p.destination) < m_robots.size())
            m_robots[static_cast<size_t>(p.destination)]->deliverRadio(p.bytes.data(), p.bytes.size());
    }
}

void WorldSimulator::stationTransmit(const std::uint8_t *data, size_t length)
{
    m_stationParser.feed(data, length, *m_stationFrames);
}

std::vector<std::uint8_t> WorldSimulator::stationReceive()
{
    std::vector<std::uint8_t> out;
    out.swap(m_toStation);
    return out;
}

WorldTruth WorldSimulator::truth() const
{
    WorldTruth t;
    t.time_s = time();
    t.robots.reserve(m_robots.size());
    for (const auto &r : m_robots)
        t.robots.push_back(r->truth());
    if (m_hasBall)
        t.ball = m_ball.truth();
    return t;
}

} // namespace ssl::sim
