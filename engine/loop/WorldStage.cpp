#include "loop/WorldStage.h"

#include <algorithm>
#include <limits>

namespace ssl::loop {

namespace {
// Frame rate is measured over this window of engine-clock time.
constexpr double kRateWindow_s = 1.0;
constexpr double kMinDt_s = 1e-3;
constexpr double kMaxDt_s = 0.1;
constexpr double kFirstDt_s = 1.0 / 60.0;

CommandPredictor::Params predictorParams(const EngineConfig &c)
{
    return {c.commandDelay_s, c.robotResponse_s};
}
} // namespace

WorldStage::WorldStage(const EngineConfig &config)
    : m_config(config)
    , m_tracker(config.tracker)
    , m_predictor(predictorParams(config))
{
}

void WorldStage::setConfig(const EngineConfig &config)
{
    m_config = config;
    m_tracker.setConfig(config.tracker);
    m_predictor.setParams(predictorParams(config));
}

FieldSide WorldStage::ourSide(const EngineConfig &config, const std::optional<net::RefereeState> &referee)
{
    if (referee && referee->blueTeamOnPositiveHalf) {
        const bool bluePositive = *referee->blueTeamOnPositiveHalf;
        const bool weAreBlue = config.ourTeam == Team::Blue;
        return bluePositive == weAreBlue ? FieldSide::Positive : FieldSide::Negative;
    }
    return config.ourSide;
}

World WorldStage::step(Input in)
{
    World w;
    w.time_s = in.takenAt_s;
    w.field = in.field;
    w.ourTeam = m_config.ourTeam;
    w.mode = in.mode;
    w.robotSpec = m_config.robot;
    if (in.referee)
        w.referee = *in.referee;
    w.ourSide = ourSide(m_config, w.referee);

    double latestCapture = -std::numeric_limits<double>::infinity();
    for (const auto &f : in.frames)
        latestCapture = std::max(latestCapture, f.captureTime_s);
    const std::size_t count = in.frames.size();
    m_tracker.update(std::move(in.frames));
    m_tracker.expire(in.takenAt_s);
    m_framesUsed += count;
    for (std::size_t i = 0; i < count; ++i)
        m_frameTimes.push_back(in.takenAt_s);
    while (!m_frameTimes.empty() && m_frameTimes.front() < in.takenAt_s - kRateWindow_s)
        m_frameTimes.pop_front();

    // Every robot on its state predicted to the moment the command takes effect.
    w.captureTime_s = latestCapture;
    w.horizon_s = std::max(0.0, in.expectedLatency_s + m_config.commandDelay_s);
    w.tracked = m_tracker.world(latestCapture);
    w.predicted = m_predictor.predict(w.tracked, m_tracker.world(latestCapture + w.horizon_s), latestCapture + w.horizon_s);
    w.dt_s = m_lastCycleTime >= 0.0 ? std::clamp(in.takenAt_s - m_lastCycleTime, kMinDt_s, kMaxDt_s) : kFirstDt_s;
    m_lastCycleTime = in.takenAt_s;
    return w;
}

void WorldStage::recordCommand(RobotId robot, double sentAt_s, const Eigen::Vector2d &fieldVelocity_mps,
                               double omega_radps)
{
    // Only our robots are commanded, so only they get command-based prediction.
    if (robot.team == m_config.ourTeam)
        m_predictor.recordCommand(robot, sentAt_s, fieldVelocity_mps, omega_radps);
}

void WorldStage::reset()
{
    m_tracker.clear();
    m_predictor.clear();
    m_frameTimes.clear();
    m_lastCycleTime = -1.0;
}

double WorldStage::frameRate_hz() const
{
    return static_cast<double>(m_frameTimes.size()) / kRateWindow_s;
}

} // namespace ssl::loop
