#pragma once

#include "loop/WorldSnapshot.h"

#include <QMainWindow>

class QLabel;
class QComboBox;
class QDoubleSpinBox;
class QAction;

namespace ssl::widgets {
class ControllerDesignPanel;
class FieldView;
class RobotStatusPanel;
}

namespace ssl::app {

class EngineController;

// The station's window: the field view in the middle, panels in docks, the
// match controls in a toolbar (HALT on the space bar), and the loop's health
// in the status bar. It wires widgets to the EngineController; no logic of
// its own. It opens on the built-in simulator with the thesis's two robots
// patrolling, so a newcomer sees the whole loop working at once.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    widgets::ControllerDesignPanel *controllerDesign() const { return m_controllerDesign; }
    widgets::FieldView *fieldView() const { return m_fieldView; }
    widgets::RobotStatusPanel *robotStatus() const { return m_robotStatus; }
    EngineController *engine() const { return m_engine; }

    // Loads a scenario file and restarts the loop on it; false (and a
    // message) if the file is bad, keeping the running one.
    bool openScenario(const QString &path, QString *error = nullptr);
    void startDemo();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildMenus();
    void buildToolbar();
    void buildStatusBar();
    void onSnapshot(const loop::WorldSnapshotPtr &snapshot);

    EngineController *m_engine;
    widgets::FieldView *m_fieldView;
    widgets::RobotStatusPanel *m_robotStatus;
    widgets::ControllerDesignPanel *m_controllerDesign;
    QComboBox *m_sourceBox = nullptr;
    QComboBox *m_sinkBox = nullptr;
    QAction *m_pauseAction = nullptr;
    QDoubleSpinBox *m_speedBox = nullptr;
    QLabel *m_rateLabel = nullptr;
    QLabel *m_loopLabel = nullptr;
    QLabel *m_latencyLabel = nullptr;
    QLabel *m_modeLabel = nullptr;
};

} // namespace ssl::app
