#pragma once

#include "loop/WheelTestReport.h"
#include "loop/WheelTestRequest.h"
#include "lti/ClosedLoopVerification.h"

#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QTableWidget;

namespace ssl::widgets {

class ControllerDesignPanel;
class PlotBase;

// The wheel workflow of thesis ch. 3 on a robot, next to the controller
// design panel: a step test on one wheel (or all four in turn) of a lifted
// robot with a progress bar and the response plotted as the chunks arrive,
// the fit at once, "Use fit as plant" into the design panel, the measured
// step saved as CSV next to the motor configuration, "Send to robot" / "to
// all" with the firmware's verdict next to the station's own Jury check and
// the gains_sequence the robot reports, and a closed-loop verification step
// plotted over the design's prediction with rise, overshoot and settling.
// Requests go out as wheelRequest (to Engine::wheelTest); reports come in
// through setReport. The numbers come from the engine and lti.
class WheelTestPanel : public QWidget
{
    Q_OBJECT
public:
    // Asks the operator; true = go. The window shows a dialog, tests answer.
    using Confirm = std::function<bool(const QString &question)>;

    explicit WheelTestPanel(ControllerDesignPanel *design, QWidget *parent = nullptr);

    void setConfirm(Confirm confirm) { m_confirm = std::move(confirm); }
    // Robots that report (from the snapshots).
    void setRobots(const std::vector<RobotId> &robots);
    // Where CSV records go (the motor configuration's folder).
    void setRecordFolder(const QString &folder) { m_folder = folder; }
    QString lastCsvPath() const { return m_lastCsv; }

    // The step/verify plot, the verdict table and the figures, for tests.
    PlotBase *plot() const { return m_plot; }
    QTableWidget *verdicts() const { return m_verdicts; }
    QTableWidget *verification() const { return m_verifyTable; }
    QProgressBar *progress() const { return m_progress; }
    QString fitText() const;
    QString statusText() const;

public Q_SLOTS:
    void setReport(const ssl::loop::WheelTestReportPtr &report);
    void runStepTest();   // asks for the confirmation first
    void abortTest();
    void useFitAsPlant(); // into the design panel
    void sendToRobot();
    void sendToAll();
    void runVerification(); // closed-loop step with the robot's gains
    // Widget settings, for tests and scripts.
    void setTest(RobotId robot, int wheel /* -1: all four */, int duty, int duration_ms);
    void setVerifySetpoint(double hz);

Q_SIGNALS:
    void wheelRequest(const ssl::loop::WheelRequest &request);

private:
    std::optional<RobotId> selectedRobot() const;
    void requestStep(RobotId robot, int wheel, std::optional<double> setpoint_hz);
    void showStep(const loop::WheelStepStatus &step);
    void showVerdicts(const loop::WheelGainsStatus &gains);
    void showVerification(const loop::WheelStepStatus &step);
    void sendGains(std::vector<RobotId> robots);
    void saveRecord(const loop::WheelStepStatus &step);
    void setStatus(const QString &text, bool error);

    ControllerDesignPanel *m_design;
    Confirm m_confirm;
    QString m_folder;
    QString m_lastCsv;
    std::uint64_t m_revision = 0;
    std::uint16_t m_handledSequence = 0; // the step whose end was handled
    // All four in turn: wheels still to run; fits of this round.
    std::vector<int> m_queue;
    std::vector<lti::FopdtModel> m_roundFits;
    std::optional<lti::FopdtModel> m_fit; // for "Use fit as plant"
    bool m_expectVerify = false;
    std::optional<lti::ClosedLoopVerification> m_lastVerification;

    QComboBox *m_robot, *m_wheel;
    QSpinBox *m_duty, *m_duration;
    QDoubleSpinBox *m_setpoint;
    QPushButton *m_run, *m_abort, *m_useFit, *m_sendOne, *m_sendAll, *m_verify;
    QProgressBar *m_progress;
    PlotBase *m_plot;
    QLabel *m_fitLabel, *m_status;
    QTableWidget *m_verdicts, *m_verifyTable;
};

} // namespace ssl::widgets
