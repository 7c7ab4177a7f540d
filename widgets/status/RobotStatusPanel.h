#pragma once

#include "loop/WorldSnapshot.h"

#include <QTimer>
#include <QWidget>

class QTableWidget;

namespace ssl::widgets {

// One row per robot: seen by vision / last seen, position, velocity, task,
// commanded vs measured wheel speeds, battery, radio packet loss, failsafe
// and Hall-fault flags, kicker charge, dribbler ball contact (a simulator
// reached over the league's simulation protocol reports it). Values older than kStale_s are
// greyed; faults are highlighted red. Refreshes from the latest snapshot on
// its own timer.
class RobotStatusPanel : public QWidget
{
    Q_OBJECT
public:
    static constexpr double kStale_s = 0.3;
    enum Column { Robot, Seen, Position, Velocity, Task, Motion, Wheels, Battery, Link, Failsafe, Hall, Kicker, Ball, ColumnCount };

    explicit RobotStatusPanel(QWidget *parent = nullptr);
    void setSnapshot(loop::WorldSnapshotPtr snapshot) { m_snapshot = std::move(snapshot); }
    QTableWidget *table() const { return m_table; }
    // Applies the latest snapshot now (the timer does it 10 times a second).
    void refresh();
    // Rows of robots with an alert flash: highlighted while `on`.
    void setFlashing(const std::vector<RobotId> &robots, bool on);
    bool flashShown(RobotId robot) const;

Q_SIGNALS:
    void robotActivated(ssl::RobotId robot);

private:
    QTableWidget *m_table;
    QTimer m_timer;
    loop::WorldSnapshotPtr m_snapshot;
    loop::WorldSnapshotPtr m_shown;
    std::vector<RobotId> m_rows;
    std::vector<RobotId> m_flashing;
    bool m_flashOn = false;
};

} // namespace ssl::widgets
