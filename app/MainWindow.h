#pragma once

#include "loop/Playbook.h"
#include "loop/WorldSnapshot.h"
#include "sim/Scenario.h"
#include "vision/CameraCalibration.h"
#include "vision/VisionConfig.h"

#include <map>
#include <memory>
#include <optional>

#include <QMainWindow>

class QLabel;
class QActionGroup;
class QComboBox;
class QDoubleSpinBox;
class QAction;
class QMenu;
class QDockWidget;
class QToolBar;

namespace ssl::widgets {
class CameraTuningPanel;
class ControllerDesignPanel;
class FieldView;
class AlertStrip;
class FormationPickerPanel;
class LogPlayerPanel;
class RefereePanel;
class RobotStatusPanel;
class SimulatorPanel;
class WheelTestPanel;
}

namespace ssl::app {

class AlertMonitor;
class EngineController;
struct GuiOptions;
class WindowLayouts;

// The station's window: the field view in the middle, panels in docks, the
// match controls in a toolbar (HALT on the space bar), and the loop's health
// in the status bar. It wires widgets to the EngineController; no logic of
// its own. It opens on the built-in simulator with the thesis's two robots
// patrolling, so a newcomer sees the whole loop working at once.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    // options: `ssl-station gui …`; what they set overrides the remembered
    // session (window, layouts, source, sink, team, files in use), which is
    // restored otherwise. Nothing remembered blocks the start: a file that
    // cannot be read is reported (startupProblems(), status bar, alert strip)
    // and skipped.
    explicit MainWindow(QWidget *parent = nullptr, const GuiOptions *options = nullptr);
    ~MainWindow() override;
    QStringList startupProblems() const { return m_startupProblems; }

    // The files the station works with, remembered per kind (calibrations per camera).
    enum class FileKind { Scenario, MotorConfig, Thresholds, Calibration, VisionConfig, Log };
    // Opens a file as the File menu does and remembers it (File → Open recent);
    // false with a message naming the file if it cannot be used.
    bool openFile(FileKind kind, const QString &path, QString *error = nullptr, int cameraId = -1);
    QMenu *recentFilesMenu() const { return m_recentMenu; }

    // Alerts from the snapshots (and the start's problems as notices) in the strip above the field.
    AlertMonitor *alerts() const { return m_alerts.get(); }
    widgets::AlertStrip *alertStrip() const { return m_alertStrip; }
    // Evaluated snapshots → strip, flashing rows and markers (a timer does it 4 times a second).
    void refreshAlerts();
    // Every action with a keyboard shortcut, as Help → Keyboard shortcuts lists them: HALT first.
    QList<QAction *> shortcutActions() const;
    QList<QToolBar *> toolBars() const;
    void setHighContrast(bool on);
    bool highContrast() const { return m_highContrast; }

    widgets::ControllerDesignPanel *controllerDesign() const { return m_controllerDesign; }
    widgets::WheelTestPanel *wheelTest() const { return m_wheelTest; }
    widgets::FieldView *fieldView() const { return m_fieldView; }
    widgets::RobotStatusPanel *robotStatus() const { return m_robotStatus; }
    widgets::CameraTuningPanel *cameraTuning() const { return m_cameraTuning; }
    widgets::FormationPickerPanel *formationPicker() const { return m_formationPicker; }
    widgets::LogPlayerPanel *logPlayer() const { return m_logPlayer; }
    QDockWidget *logPlayerDock() const { return m_logDock; }
    widgets::RefereePanel *refereePanel() const { return m_refereePanel; }
    QDockWidget *refereeDock() const { return m_refereeDock; }
    widgets::SimulatorPanel *simulatorPanel() const { return m_simulatorPanel; }
    QDockWidget *simulatorDock() const { return m_simulatorDock; }
    // A live match on the simulator (Match menu, `gui --match`): the station
    // plays its team with the Station playbook, an engine with `opponent` the other.
    void startMatch(loop::Playbook opponent, bool divisionA = false);
    QLabel *inputStatusLabel() const { return m_inputLabel; }
    QLabel *refereeStatusLabel() const { return m_refereeLabel; }
    QLabel *clockStatusLabel() const { return m_clockLabel; }
    // Restarts the loop on the current scenario with the simulator's
    // detections (0) or its cameras + vision (1).
    // The toolbar's choices; combo items carry these as their data.
    enum class SourceKind { SimDetections, SimCameras, Camera, SslVision, Log };
    enum class SinkKind { Simulator, None, GrSim, Radio, SimProtocol };
    void selectSource(SourceKind kind);
    // The team the station plays (toolbar, --team, scenario).
    void setOurTeam(Team team);
    // Planned trajectories or the thesis's go-to-point (the Motion menu, --motion).
    void setMotionMode(loop::MotionMode mode);
    // Who plays our robots (the Play menu, --playbook): the operator, the match AI, the baseline.
    void setPlaybook(loop::Playbook playbook);
    // `ssl-station gui …`: scenario, source, sink and referee in that order.
    // Returns what could not be done (each also shown in the status bar);
    // what failed keeps the window on what it had.
    QStringList apply(const GuiOptions &options);
    // Live or replayed sources without dialogs (the Source combo's dialogs end
    // here): PortFactory specs camera:SPEC (with calibration), ssl-vision[:A:P],
    // log:FILE. The sink stays unless it is the simulator, which becomes none.
    // False with a message if the spec is bad; the running loop keeps going.
    bool startLiveSource(const QString &spec, const QString &calibration = {}, QString *error = nullptr);
    // none, simulator, grsim[:A:P], sim-protocol[:A][@P], radio:PORT[@BAUD]; false (message) keeps the sink.
    bool selectSink(const QString &spec, QString *error = nullptr);
    EngineController *engine() const { return m_engine; }
    WindowLayouts *layouts() const { return m_layouts; }

    // Loads a scenario file and restarts the loop on it; false (and a
    // message) if the file is bad, keeping the running one.
    bool openScenario(const QString &path, QString *error = nullptr);
    void startDemo();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    // The Play menu's check mark follows the engine's playbook (no engine call).
    void showPlaybook(loop::Playbook playbook);
    // Keeps the window inside the screen's available area (and the field
    // view's minimum at its share of the screen).
    void fitToScreen();
    void buildAlerts();
    void showShortcuts();
    void editAlertThresholds();
    void restoreSession(const GuiOptions *options);
    void saveSession() const;
    void rememberFile(FileKind kind, const QString &path, int cameraId = -1);
    void rebuildRecentMenu();
    // Thresholds, vision config and calibrations in use, for a source just started.
    void reapplyVisionFiles();
    int shownCamera() const;
    void buildMenus();
    void buildToolbar();
    void buildStatusBar();
    void onSnapshot(const loop::WorldSnapshotPtr &snapshot);
    void showFormationProgress(const ai::FormationExecution::Status &formation);
    void buildCameraDock();
    void buildFormationDock();
    void buildLogDock();
    void buildRefereeDock();
    void buildSimulatorDock();
    void showSimulatorTarget(); // built-in, external or no simulator, for the simulator dock
    void showMatchState();
    void refreshCameraView();
    void widenCameraDock();
    void restart(const sim::Scenario &scenario);

    EngineController *m_engine;
    QStringList m_startupProblems;
    std::unique_ptr<AlertMonitor> m_alerts;
    widgets::AlertStrip *m_alertStrip = nullptr;
    QStringList m_notices; // shown in the strip until cleared
    bool m_flashPhase = false;
    bool m_highContrast = false;
    QAction *m_highContrastAction = nullptr;
    QList<QAction *> m_toolbarActions; // in toolbar order, HALT first
    QMenu *m_recentMenu = nullptr;
    std::optional<vision::VisionConfig> m_visionConfig;
    std::map<int, vision::CameraCalibration> m_calibrations; // loaded from files, by camera
    QString m_liveCalibration; // the camera: source's calibration file
    WindowLayouts *m_layouts = nullptr;
    QToolBar *m_layoutBar = nullptr;
    widgets::FieldView *m_fieldView;
    widgets::RobotStatusPanel *m_robotStatus;
    widgets::ControllerDesignPanel *m_controllerDesign;
    widgets::WheelTestPanel *m_wheelTest;
    widgets::CameraTuningPanel *m_cameraTuning = nullptr;
    widgets::FormationPickerPanel *m_formationPicker = nullptr;
    QComboBox *m_cameraBox = nullptr;
    QDockWidget *m_cameraDock = nullptr;
    QDockWidget *m_formationDock = nullptr;
    widgets::LogPlayerPanel *m_logPlayer = nullptr;
    widgets::RefereePanel *m_refereePanel = nullptr;
    QDockWidget *m_refereeDock = nullptr;
    widgets::SimulatorPanel *m_simulatorPanel = nullptr;
    QDockWidget *m_simulatorDock = nullptr;
    QDockWidget *m_logDock = nullptr;
    QAction *m_drawAction = nullptr;
    bool m_demo = false;
    // The engine's formation progress, as last shown in the status bar.
    ai::FormationExecution::State m_formationShown = ai::FormationExecution::State::None;
    int m_formationInPlace = -1;
    QComboBox *m_sourceBox = nullptr;
    QComboBox *m_sinkBox = nullptr;
    QComboBox *m_teamBox = nullptr;
    QActionGroup *m_motionGroup = nullptr;
    QActionGroup *m_playbookGroup = nullptr;
    QAction *m_pauseAction = nullptr;
    QDoubleSpinBox *m_speedBox = nullptr;
    QLabel *m_rateLabel = nullptr;
    QLabel *m_loopLabel = nullptr;
    QLabel *m_latencyLabel = nullptr;
    QLabel *m_modeLabel = nullptr;
    QLabel *m_playLabel = nullptr; // the match AI's playbook and play
    QLabel *m_refereeLabel = nullptr;
    QLabel *m_inputLabel = nullptr; // network inputs: accepted / rejected datagrams
    QLabel *m_clockLabel = nullptr; // SSL-Vision cameras' clocks against ours

    QAction *m_refereeAction = nullptr;
    SourceKind m_shownSource = SourceKind::SimDetections; // what the Source combo showed before the last choice
    SinkKind m_shownSink = SinkKind::Simulator;
    // Selects the item whose data is `data`, without its signal.
    void setComboSilently(QComboBox *box, int itemData);
    void showSinkSpec(const QString &spec);
};

} // namespace ssl::app
