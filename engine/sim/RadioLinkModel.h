#pragma once

#include <cstdint>
#include <optional>
#include <deque>
#include <random>
#include <vector>

namespace ssl::sim {

struct RadioLinkParams
{
    double latency_s = 0.004;     // one way, mean
    double jitter_s = 0.001;      // uniform ± this around the mean
    double lossProbability = 0.0; // per packet, independent
    // Station → robot only, when set (a jammed or out-of-range downlink
    // while telemetry still gets through); unset: lossProbability.
    std::optional<double> commandLossProbability;
};

// The air between the station's radio module and the robots' ones: each
// packet arrives after latency ± jitter, or never. Packets to the same
// destination keep their order (a radio link does not reorder). Seeded, so
// a run is repeatable.
class RadioLinkModel
{
public:
    static constexpr int kStation = -1;

    RadioLinkModel(const RadioLinkParams &params = {}, std::uint64_t seed = 1);

    void setParams(const RadioLinkParams &params) { m_params = params; }
    const RadioLinkParams &params() const { return m_params; }

    // destination: a robot index, or kStation.
    void send(double now_s, int destination, std::vector<std::uint8_t> bytes);

    struct Packet
    {
        double deliverAt_s;
        int destination;
        std::vector<std::uint8_t> bytes;
    };
    // Packets whose time has come, in delivery order.
    std::vector<Packet> due(double now_s);

    std::uint64_t sent() const { return m_sent; }
    std::uint64_t lost() const { return m_lost; }

private:
    RadioLinkParams m_params;
    std::mt19937_64 m_rng;
    std::deque<Packet> m_inFlight; // ordered by deliverAt
    std::uint64_t m_sent = 0, m_lost = 0;
};

} // namespace ssl::sim
