#include "net/RefereeConversion.h"

#include <cmath>

namespace ssl::net {

namespace {
constexpr double kUsPerS = 1e6;
constexpr double kMmPerM = 1000.0;

RefereeTeamInfo teamFromProto(const Referee::TeamInfo &t)
{
    RefereeTeamInfo o;
    o.name = QString::fromStdString(t.name());
    o.score = static_cast<int>(t.score());
    o.redCards = static_cast<int>(t.red_cards());
    o.yellowCards = static_cast<int>(t.yellow_cards());
    for (std::uint32_t us : t.yellow_card_times())
        o.yellowCardTimesLeft_s.push_back(us / kUsPerS);
    o.timeouts = static_cast<int>(t.timeouts());
    o.timeoutTimeLeft_s = t.timeout_time() / kUsPerS;
    o.goalkeeper = static_cast<int>(t.goalkeeper());
    if (t.has_foul_counter())
        o.fouls = static_cast<int>(t.foul_counter());
    if (t.has_max_allowed_bots())
        o.maxAllowedBots = static_cast<int>(t.max_allowed_bots());
    return o;
}

void teamToProto(const RefereeTeamInfo &t, Referee::TeamInfo &o)
{
    auto u = [](int v) { return static_cast<std::uint32_t>(std::max(0, v)); };
    auto us = [](double s) { return static_cast<std::uint32_t>(std::max(0.0, std::round(s * kUsPerS))); };
    o.set_name(t.name.toStdString());
    o.set_score(u(t.score));
    o.set_red_cards(u(t.redCards));
    for (double s : t.yellowCardTimesLeft_s)
        o.add_yellow_card_times(us(s));
    o.set_yellow_cards(u(t.yellowCards));
    o.set_timeouts(u(t.timeouts));
    o.set_timeout_time(us(t.timeoutTimeLeft_s));
    o.set_goalkeeper(u(t.goalkeeper));
    if (t.fouls)
        o.set_foul_counter(u(*t.fouls));
    if (t.maxAllowedBots)
        o.set_max_allowed_bots(u(*t.maxAllowedBots));
}
} // namespace

RefereeState RefereeConversion::fromProto(const Referee &in)
{
    RefereeState s;
    s.packetTime_s = static_cast<double>(in.packet_timestamp()) / kUsPerS;
    s.stage = static_cast<RefereeState::Stage>(in.stage());
    if (in.has_stage_time_left())
        s.stageTimeLeft_s = in.stage_time_left() / kUsPerS;
    s.command = static_cast<RefereeState::Command>(in.command());
    s.commandCounter = in.command_counter();
    s.commandTime_s = static_cast<double>(in.command_timestamp()) / kUsPerS;
    s.yellow = teamFromProto(in.yellow());
    s.blue = teamFromProto(in.blue());
    if (in.has_designated_position())
        s.designatedPosition_m = Eigen::Vector2d(in.designated_position().x() / kMmPerM,
                                                 in.designated_position().y() / kMmPerM);
    if (in.has_blue_team_on_positive_half())
        s.blueTeamOnPositiveHalf = in.blue_team_on_positive_half();
    if (in.has_next_command())
        s.nextCommand = static_cast<RefereeState::Command>(in.next_command());
    if (in.has_current_action_time_remaining())
        s.currentActionTimeLeft_s = static_cast<double>(in.current_action_time_remaining()) / kUsPerS;
    s.statusMessage = QString::fromStdString(in.status_message());
    s.sourceIdentifier = QString::fromStdString(in.source_identifier());
    return s;
}

void RefereeConversion::toProto(const RefereeState &s, Referee &o)
{
    o.Clear();
    auto us64 = [](double t) { return static_cast<std::uint64_t>(std::max(0.0, std::round(t * kUsPerS))); };
    o.set_packet_timestamp(us64(s.packetTime_s));
    o.set_stage(static_cast<Referee::Stage>(s.stage));
    if (s.stageTimeLeft_s)
        o.set_stage_time_left(static_cast<std::int32_t>(std::round(*s.stageTimeLeft_s * kUsPerS)));
    o.set_command(static_cast<Referee::Command>(s.command));
    o.set_command_counter(s.commandCounter);
    o.set_command_timestamp(us64(s.commandTime_s));
    teamToProto(s.yellow, *o.mutable_yellow());
    teamToProto(s.blue, *o.mutable_blue());
    if (s.designatedPosition_m) {
        o.mutable_designated_position()->set_x(static_cast<float>(s.designatedPosition_m->x() * kMmPerM));
        o.mutable_designated_position()->set_y(static_cast<float>(s.designatedPosition_m->y() * kMmPerM));
    }
    if (s.blueTeamOnPositiveHalf)
        o.set_blue_team_on_positive_half(*s.blueTeamOnPositiveHalf);
    if (s.nextCommand)
        o.set_next_command(static_cast<Referee::Command>(*s.nextCommand));
    if (s.currentActionTimeLeft_s)
        o.set_current_action_time_remaining(static_cast<std::int64_t>(std::round(*s.currentActionTimeLeft_s * kUsPerS)));
    if (!s.statusMessage.isEmpty())
        o.set_status_message(s.statusMessage.toStdString());
    if (!s.sourceIdentifier.isEmpty())
        o.set_source_identifier(s.sourceIdentifier.toStdString());
}

bool RefereeConversion::parse(const QByteArray &bytes, RefereeState &out)
{
    Referee r;
    if (!r.ParsePartialFromArray(bytes.constData(), bytes.size()) || !r.IsInitialized()) // no libprotobuf log line per bad packet
        return false;
    out = fromProto(r);
    return true;
}

QByteArray RefereeConversion::serialize(const RefereeState &in)
{
    Referee r;
    toProto(in, r);
    const std::string b = r.SerializeAsString();
    return QByteArray(b.data(), static_cast<int>(b.size()));
}

} // namespace ssl::net
