#include "loop/CommandPredictor.h"

#include "core/Angle.h"

#include <algorithm>
#include <cmath>

namespace ssl::loop {

void CommandPredictor::recordCommand(RobotId robot, double sentAt_s, const Eigen::Vector2d &v, double omega)
{
    auto &h = m_history[robot];
    h.push_back({sentAt_s, v, omega});
    while (h.size() > 2 && h.front().at_s < sentAt_s - m_params.history_s)
        h.pop_front();
}

tracking::TrackedWorld CommandPredictor::predict(const tracking::TrackedWorld &tracked,
                                                 const tracking::TrackedWorld &extrapolated, double time_s) const
{
    tracking::TrackedWorld out = extrapolated;
    out.time_s = time_s;
    const double alphaPerStep = 1.0 - std::exp(-m_params.integrationStep_s / m_params.response_s);
    for (auto &r : out.robots) {
        const auto h = m_history.find(r.robot);
        const tracking::TrackedRobot *start = tracked.robot(r.robot);
        if (h == m_history.end() || h->second.empty() || !start)
            continue;
        const auto &sent = h->second;
        Eigen::Vector2d p = start->position_m, v = start->velocity_mps;
        double theta = start->orientation_rad, w = start->angularVelocity_radps;
        // Command in force at t: the last one sent before t − delay (none: keep the estimate).
        size_t k = 0;
        bool haveCommand = false;
        Eigen::Vector2d vc = v;
        double wc = w;
        for (double t = tracked.time_s; t < time_s - 1e-12;) {
            const double dt = std::min(m_params.integrationStep_s, time_s - t);
            while (k < sent.size() && sent[k].at_s + m_params.commandDelay_s <= t + 1e-12) {
                vc = sent[k].velocity;
                wc = sent[k].omega;
                haveCommand = true;
                ++k;
            }
            if (haveCommand) {
                const double a = dt == m_params.integrationStep_s ? alphaPerStep
                                                                  : 1.0 - std::exp(-dt / m_params.response_s);
                v += (vc - v) * a;
                w += (wc - w) * a;
            }
            p += v * dt;
            theta += w * dt;
            t += dt;
        }
        r.position_m = p;
        r.velocity_mps = v;
        r.orientation_rad = wrapAngle(theta);
        r.angularVelocity_radps = w;
    }
    return out;
}

} // namespace ssl::loop
