#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace ssl::net {
class LogPlayer;
}

namespace ssl::widgets {

// Transport for a match log replay: timeline slider, play/pause, single
// step back/forward, speed, and the referee events to jump to. It drives a
// LogPlayer given to it; whoever feeds the engine takes the detections from
// that player. With autoAdvance on (default) the panel's own timer moves the
// player on wall-clock time; off, someone else calls advance() (the engine
// thread, through the log: source) and the panel's timer only follows the
// position.
class LogPlayerPanel : public QWidget
{
    Q_OBJECT
public:
    explicit LogPlayerPanel(QWidget *parent = nullptr);
    ~LogPlayerPanel() override;

    // Not owned: the caller keeps it alive while it is set.
    void setPlayer(net::LogPlayer *player);
    // Shared: the panel keeps it alive until the next setPlayer().
    void setPlayer(std::shared_ptr<net::LogPlayer> player);
    net::LogPlayer *player() const { return m_player; }
    void setAutoAdvance(bool on);

    // Moves the player by elapsed wall time (when playing) and updates the view.
    void tick(double elapsedWall_s);
    void refresh();

    // For tests and shortcuts.
    QPushButton *playButton() const { return m_play; }
    QPushButton *stepForwardButton() const { return m_stepForward; }
    QPushButton *stepBackButton() const { return m_stepBack; }
    QComboBox *speedBox() const { return m_speed; }
    QSlider *timeline() const { return m_timeline; }
    QListWidget *eventList() const { return m_events; }
    QString timeText() const;
    QString refereeText() const;

Q_SIGNALS:
    void positionChanged(double position_s);

private:
    void togglePlay();
    void onSliderMoved(int value_ms);
    void onEventActivated(int row);
    void rebuildEvents();

    net::LogPlayer *m_player = nullptr;
    std::shared_ptr<net::LogPlayer> m_keepAlive;
    bool m_autoAdvance = true;
    QPushButton *m_play = nullptr;
    QPushButton *m_stepBack = nullptr;
    QPushButton *m_stepForward = nullptr;
    QComboBox *m_speed = nullptr;
    QSlider *m_timeline = nullptr;
    QLabel *m_time = nullptr;
    QLabel *m_referee = nullptr;
    QLabel *m_status = nullptr;
    QListWidget *m_events = nullptr;
    QTimer m_timer;
    QElapsedTimer m_wall;
    bool m_updating = false;
};

} // namespace ssl::widgets
