#pragma once

#include "sim/Scenario.h"

#include <QString>

#include <optional>

namespace ssl::sim {

struct ScenarioLoad
{
    std::optional<Scenario> scenario;
    QString error; // names the file and the field
};

// Scenario JSON files (resources/scenarios/). Strict, like every config:
//   { "format": "ssl-station scenario", "version": 1, "name": "…", "description": "…",
//     "field": "thesis" | "division-b" | "division-a", "seed": 1,
//     "robots": [ { "team": "blue", "id": 0, "x_m": -1.0, "y_m": 0.0, "orientation_deg": 0 } ],
//     "ball": { "x_m": 0, "y_m": 0 },                                       (optional)
//     "radio": { "latency_ms": 4, "jitter_ms": 1, "loss": 0 },               (optional)
//     "vision": { "latency_ms": 0, "position_noise_mm": 2,
//                 "orientation_noise_deg": 0.5, "miss_probability": 0 },     (optional)
//     "wheels": { "response_delay_ms": 0 },                                  (optional)
//     "robot": { "mass_kg": 2.2, "inertia_lambda": 0.5,                      (optional, each)
//                "friction": 1.25, "top_speed_mps": 3.0,
//                "kick_speed_noise_mps": 0, "dribbler_max_accel_mps2": ∞ },
//     realism knobs (optional, each; README "Realism knobs"):
//     "vision": { …, "cameras": 1|2|4, "camera_overlap_mm": 300, "jitter_ms": 0,
//                 "edge_miss_probability": 0, "edge_width_mm": 300,
//                 "false_balls_per_s": 0, "camera_noise_mm": [2, 4] },
//     "ball_physics": { "rolling_deceleration_mps2": 0.5, "sliding_deceleration_mps2": 3 (0: none),
//                       "floor_restitution": 0.5, "wall_restitution": 0.6 },
//     "command_link": { "blue": { "delay_ms": 0, "jitter_ms": 0, "loss": 0 }, "yellow": { … } } }
class ScenarioFile
{
public:
    static ScenarioLoad load(const QString &path);
    static ScenarioLoad parse(const QByteArray &json, const QString &sourceName);
    // Built-in scenarios compiled into the binary: ":/scenarios/<name>.json".
    static QString builtInPath(const QString &name);
    // What a user typed: a built-in name ("thesis-testbed") or a file path
    // (anything with a '/' or ending in .json).
    static QString resolve(const QString &nameOrPath);
};

} // namespace ssl::sim
