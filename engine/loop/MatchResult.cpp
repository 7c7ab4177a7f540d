#include "loop/MatchResult.h"

#include <QJsonArray>

namespace ssl::loop {

int MatchResult::fouls(Team t, const QString &kind) const
{
    const auto &f = team(t).fouls;
    const auto it = f.find(kind);
    return it == f.end() ? 0 : it->second;
}

QJsonObject MatchResult::toJson() const
{
    const auto perTeam = [&](auto value) {
        return QJsonObject{{"blue", value(blue)}, {"yellow", value(yellow)}};
    };
    const auto foulsOf = [](const TeamMatchResult &t) {
        QJsonObject o;
        for (const auto &[k, n] : t.fouls)
            o.insert(k, n);
        return o;
    };
    const auto setPiecesOf = [](const TeamMatchResult &t) {
        QJsonObject o;
        for (const auto &[k, c] : t.setPieces)
            o.insert(k, QJsonObject{{"awarded", c.awarded}, {"taken", c.taken}, {"timed_out", c.timedOut}, {"goals", c.goals}});
        return o;
    };
    QJsonArray log;
    for (const MatchIncident &i : incidents) {
        QJsonObject o{{"time_s", i.time_s}, {"kind", i.kind}, {"command", i.command},
                      {"x_m", i.position_m.x()}, {"y_m", i.position_m.y()}};
        if (i.duration_s > 0.0)
            o.insert("duration_s", i.duration_s);
        if (i.team)
            o.insert("team", teamName(*i.team));
        if (i.robot)
            o.insert("robot", i.robot->id);
        log.append(o);
    }
    QJsonArray times;
    for (double t : placementTimes_s)
        times.append(t);
    return QJsonObject{
        {"division", division},
        {"seed", static_cast<double>(seed)},
        {"duration_s", duration_s},
        {"simulated_s", simulated_s},
        {"wall_s", wall_s},
        {"finished", finished},
        {"playbooks", perTeam([](const TeamMatchResult &t) { return playbookName(t.playbook); })},
        {"score", perTeam([](const TeamMatchResult &t) { return t.score; })},
        {"possession", perTeam([](const TeamMatchResult &t) { return t.possession; })},
        {"shots", perTeam([](const TeamMatchResult &t) { return t.shots; })},
        {"passes", perTeam([](const TeamMatchResult &t) {
             return QJsonObject{{"attempted", t.passesAttempted}, {"completed", t.passesCompleted}};
         })},
        {"fouls", perTeam(foulsOf)},
        {"set_pieces", perTeam(setPiecesOf)},
        {"ball_placement",
         QJsonObject{{"attempts", placementAttempts},
                     {"successes", placementSuccesses},
                     {"unfinished", placementUnfinished},
                     {"median_s", placementMedian_s},
                     {"times_s", times},
                     {"by_team", perTeam([](const TeamMatchResult &t) {
                          return QJsonObject{{"attempts", t.placementAttempts},
                                             {"successes", t.placementSuccesses},
                                             {"unfinished", t.placementUnfinished}};
                      })}}},
        {"referee_commands", commands},
        {"strategy_ms", QJsonObject{{"p50", strategyP50_ms}, {"p99", strategyP99_ms},
                                    {"blue_p99", strategyBlueP99_ms}, {"yellow_p99", strategyYellowP99_ms},
                                    {"clock", "thread_cpu"}}},
        {"strategy_wall_ms", QJsonObject{{"p50", strategyWallP50_ms}, {"p99", strategyWallP99_ms}}},
        {"stalls", QJsonObject{{"count", stalls}, {"longest_still_s", longestStill_s}}},
        {"incidents", log},
    };
}

} // namespace ssl::loop
