#pragma once

#include <QString>

namespace ssl::loop {

// What a robot has been asked to do, as the snapshot reports it (typed:
// nothing compares task names as strings).
enum class TaskKind { Idle, GoTo, Patrol, Trajectory, Manual, Formation };

inline QString taskName(TaskKind k)
{
    switch (k) {
    case TaskKind::Idle: return QStringLiteral("idle");
    case TaskKind::GoTo: return QStringLiteral("go to");
    case TaskKind::Patrol: return QStringLiteral("patrol");
    case TaskKind::Trajectory: return QStringLiteral("trajectory");
    case TaskKind::Manual: return QStringLiteral("manual");
    case TaskKind::Formation: return QStringLiteral("formation");
    }
    return QStringLiteral("idle");
}

} // namespace ssl::loop
