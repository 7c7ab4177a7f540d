#include "WindowLayouts.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QMainWindow>
#include <QSettings>
#include <QTimer>

namespace ssl::app {

namespace {
constexpr int kStateVersion = 1; // QMainWindow::saveState's version tag for our layouts
// Default dock sizes as shares of the window.
constexpr double kCameraShare = 0.55;
constexpr double kControllerShare = 0.62;
constexpr double kFormationShare = 0.42; // < 1 − WindowLayouts::kFieldShare
constexpr double kRobotsShare = 0.24;     // of the height, under the field
constexpr double kLogShare = 0.30;

QString settingsKey(WindowLayouts::Task task)
{
    return QStringLiteral("layouts/") + WindowLayouts::key(task);
}
} // namespace

WindowLayouts::WindowLayouts(QMainWindow *window, Docks docks)
    : QObject(window)
    , m_window(window)
    , m_docks(docks)
    , m_group(new QActionGroup(this))
    , m_reset(new QAction(tr("Reset layout"), this))
{
    static_assert(kFormationShare < 1.0 - kFieldShare, "the formation dock leaves the field its share");
    // Right docks take the full height; the bottom area sits under the field only.
    m_window->setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    m_window->setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    for (int i = 0; i < kTaskCount; ++i) {
        const auto task = static_cast<Task>(i);
        auto *a = new QAction(name(task), this);
        a->setObjectName(QStringLiteral("layout_") + key(task));
        a->setCheckable(true);
        a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
        a->setToolTip(tr("Arrange the window for %1 (%2)").arg(name(task).toLower(), a->shortcut().toString(QKeySequence::NativeText)));
        m_group->addAction(a);
        connect(a, &QAction::triggered, this, [this, task] { apply(task); });
        m_actions[static_cast<std::size_t>(i)] = a;
    }
    m_reset->setObjectName(QStringLiteral("layout_reset"));
    m_reset->setShortcut(QKeySequence(tr("Ctrl+Shift+0")));
    m_reset->setToolTip(tr("Back to this layout's default arrangement (Ctrl+Shift+0)"));
    connect(m_reset, &QAction::triggered, this, &WindowLayouts::reset);
}

QString WindowLayouts::name(Task task)
{
    switch (task) {
    case Task::Match: return tr("Match");
    case Task::VisionTuning: return tr("Vision tuning");
    case Task::ControllerDesign: return tr("Controller design");
    case Task::Formations: return tr("Formations");
    case Task::LogReplay: return tr("Log replay");
    }
    return {};
}

QString WindowLayouts::key(Task task)
{
    switch (task) {
    case Task::Match: return QStringLiteral("match");
    case Task::VisionTuning: return QStringLiteral("vision");
    case Task::ControllerDesign: return QStringLiteral("controller");
    case Task::Formations: return QStringLiteral("formations");
    case Task::LogReplay: return QStringLiteral("replay");
    }
    return {};
}

WindowLayouts::Task WindowLayouts::taskOf(const QString &k, Task fallback)
{
    for (int i = 0; i < kTaskCount; ++i)
        if (key(static_cast<Task>(i)) == k)
            return static_cast<Task>(i);
    return fallback;
}

void WindowLayouts::save() const
{
    if (!m_applied)
        return;
    QSettings settings;
    settings.setValue(settingsKey(m_current), m_window->saveState(kStateVersion));
    settings.setValue(QStringLiteral("layouts/current"), key(m_current));
}

void WindowLayouts::apply(Task task)
{
    save();
    m_current = task;
    m_applied = true;
    action(task)->setChecked(true);
    const QByteArray state = QSettings().value(settingsKey(task)).toByteArray();
    if (state.isEmpty() || !m_window->restoreState(state, kStateVersion))
        arrange(task);
    QSettings().setValue(QStringLiteral("layouts/current"), key(task));
    Q_EMIT applied(task);
}

void WindowLayouts::reset()
{
    QSettings().remove(settingsKey(m_current));
    m_applied = true;
    arrange(m_current);
    Q_EMIT applied(m_current);
}

void WindowLayouts::arrange(Task task)
{
    const Docks &d = m_docks;
    for (QDockWidget *dock : {d.robots, d.camera, d.controller, d.formation, d.log, d.simulator}) {
        if (!dock)
            continue;
        dock->setFloating(false);
        dock->hide();
    }
    auto place = [this](QDockWidget *dock, Qt::DockWidgetArea area) {
        m_window->addDockWidget(area, dock); // moves it out of any tab group
        dock->show();
    };
    QDockWidget *side = nullptr;
    double sideShare = 0.0;
    double robotsShare = kRobotsShare;
    switch (task) {
    case Task::Match:
        place(d.robots, Qt::BottomDockWidgetArea);
        break;
    case Task::VisionTuning:
        place(d.camera, Qt::RightDockWidgetArea);
        place(d.robots, Qt::BottomDockWidgetArea);
        side = d.camera;
        sideShare = kCameraShare;
        break;
    case Task::ControllerDesign:
        place(d.controller, Qt::RightDockWidgetArea);
        place(d.robots, Qt::BottomDockWidgetArea);
        side = d.controller;
        sideShare = kControllerShare;
        break;
    case Task::Formations:
        place(d.formation, Qt::RightDockWidgetArea);
        place(d.robots, Qt::BottomDockWidgetArea);
        side = d.formation;
        sideShare = kFormationShare;
        break;
    case Task::LogReplay:
        // The transport and the robots share the space under the field as tabs.
        place(d.robots, Qt::BottomDockWidgetArea);
        place(d.log, Qt::BottomDockWidgetArea);
        m_window->tabifyDockWidget(d.robots, d.log);
        d.log->raise();
        robotsShare = kLogShare;
        break;
    }
    // Sizes once now and once more when the window has been laid out (a
    // window not shown yet takes its docks' hints first).
    auto resize = [this, side, sideShare, robotsShare] {
        if (side && side->isVisible())
            m_window->resizeDocks({side}, {static_cast<int>(sideShare * m_window->width())}, Qt::Horizontal);
        if (m_docks.robots->isVisible())
            m_window->resizeDocks({m_docks.robots}, {static_cast<int>(robotsShare * m_window->height())}, Qt::Vertical);
    };
    resize();
    QTimer::singleShot(0, this, resize);
}

} // namespace ssl::app
