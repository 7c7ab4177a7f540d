#include "sim/RadioLinkModel.h"

#include <algorithm>

namespace ssl::sim {

RadioLinkModel::RadioLinkModel(const RadioLinkParams &params, std::uint64_t seed)
    : m_params(params)
    , m_rng(seed)
{
}

void RadioLinkModel::send(double now_s, int destination, std::vector<std::uint8_t> bytes)
{
    ++m_sent;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // Draw both numbers every time so the loss setting does not shift the jitter sequence.
    const double lossDraw = unit(m_rng);
    const double jitterDraw = unit(m_rng);
    const double loss = destination != kStation && m_params.commandLossProbability ? *m_params.commandLossProbability
                                                                                   : m_params.lossProbability;
    if (lossDraw < loss) {
        ++m_lost;
        return;
    }
    double at = now_s + std::max(0.0, m_params.latency_s + (2.0 * jitterDraw - 1.0) * m_params.jitter_s);
    // No overtaking on one link.
    for (auto it = m_inFlight.rbegin(); it != m_inFlight.rend(); ++it) {
        if (it->destination == destination) {
            at = std::max(at, it->deliverAt_s);
            break;
        }
    }
    const auto pos = std::upper_bound(m_inFlight.begin(), m_inFlight.end(), at,
                                      [](double t, const Packet &p) { return t < p.deliverAt_s; });
    m_inFlight.insert(pos, Packet{at, destination, std::move(bytes)});
}

std::vector<RadioLinkModel::Packet> RadioLinkModel::due(double now_s)
{
    std::vector<Packet> out;
    while (!m_inFlight.empty() && m_inFlight.front().deliverAt_s <= now_s + 1e-12) {
        out.push_back(std::move(m_inFlight.front()));
        m_inFlight.pop_front();
    }
    return out;
}

} // namespace ssl::sim
