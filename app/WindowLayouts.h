#pragma once

#include <QObject>
#include <QString>

#include <array>

class QAction;
class QActionGroup;
class QDockWidget;
class QMainWindow;

namespace ssl::app {

// The window's layouts per task: which docks are open, where, and how big.
// One click (toolbar, Ctrl+1…5) arranges them; what the operator changes in
// a layout is kept (QMainWindow::saveState under layouts/<key> in QSettings)
// until "Reset layout" brings back the default. In Match and Formations the
// field view keeps at least kFieldShare of the window width.
class WindowLayouts : public QObject
{
    Q_OBJECT
public:
    enum class Task { Match, VisionTuning, ControllerDesign, Formations, LogReplay };
    static constexpr int kTaskCount = 5;
    // Share of the window's width the field keeps in Match and Formations.
    static constexpr double kFieldShare = 0.5;
    struct Docks
    {
        QDockWidget *robots = nullptr;
        QDockWidget *camera = nullptr;
        QDockWidget *controller = nullptr;
        QDockWidget *formation = nullptr;
        QDockWidget *log = nullptr;
        QDockWidget *simulator = nullptr; // the simulator dock: closed in every default layout
    };

    WindowLayouts(QMainWindow *window, Docks docks);

    static QString name(Task task);  // "Match", "Vision tuning", …
    static QString key(Task task);   // settings key: "match", "vision", …
    static Task taskOf(const QString &key, Task fallback = Task::Match);

    // Keeps the current layout's state, then shows the task's own (the
    // operator's saved one, or its default).
    void apply(Task task);
    // The current task's default arrangement, forgetting the saved one.
    void reset();
    // The current layout's state into the settings (on close, before a switch).
    void save() const;
    Task current() const { return m_current; }
    QAction *action(Task task) const { return m_actions[static_cast<std::size_t>(task)]; }
    QAction *resetAction() const { return m_reset; }

Q_SIGNALS:
    void applied(ssl::app::WindowLayouts::Task task);

private:
    void arrange(Task task);

    QMainWindow *m_window;
    Docks m_docks;
    Task m_current = Task::Match;
    bool m_applied = false;
    std::array<QAction *, kTaskCount> m_actions{};
    QActionGroup *m_group;
    QAction *m_reset;
};

} // namespace ssl::app
