#pragma once

#include "ai/formation/FormationIntent.h"
#include "ai/formation/FormationPreview.h"
#include "ai/formation/FormationRobot.h"
#include "ai/formation/FormationTrajectoryPlanner.h"

#include <QMetaType>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace ssl::widgets {

// Picks a formation (thesis 5.3): the robots (from setRobots), the shape
// (line, circle, a template file, or custom points the field view provides),
// the methods to compare and the constraints. Every checked method is solved
// and planned at once; the table shows their metrics and previewsChanged()
// hands the targets and assignments to the field view. Execute emits the
// FormationIntent (robots, shape, method, constraints) for the engine, which
// plans it from the tracked state and executes it; Cancel emits
// cancelRequested(). The panel computes nothing itself: its previews come
// from ai::FormationSetup, the function the engine runs too.
// Every change re-solves all checked methods (the grids take tens of ms): feed
// setRobots() when the operator opens the panel or asks for a refresh, not at
// the camera rate.
class FormationPickerPanel : public QWidget
{
    Q_OBJECT
public:
    using Shape = ai::FormationKind;

    explicit FormationPickerPanel(QWidget *parent = nullptr);

    void setShape(Shape shape);
    Shape shape() const;
    // Loads a template file; false (and a status message, last template kept) on error.
    bool loadTemplate(const QString &path);
    void setCustomPoints(const ai::Points2 &points_m);
    void setSelectedRobots(const std::vector<int> &ids);
    // The team whose robots setRobots() offers (the station's own).
    void setTeam(Team team) { m_team = team; }
    std::vector<int> selectedRobots() const;
    void setMinSpacing(double metres);
    void setMethodChecked(const QString &method, bool checked);
    void setChosenMethod(const QString &method);
    QString chosenMethod() const;

    const std::vector<ai::FormationPreview> &previews() const { return m_previews; }
    QTableWidget *metricsTable() const { return m_table; }
    QString statusText() const;

public Q_SLOTS:
    void setRobots(const std::vector<ssl::ai::FormationRobot> &robots);
    void recompute();
    void execute();
    void cancel();
    void loadTemplateDialog();

Q_SIGNALS:
    void previewsChanged(const std::vector<ssl::ai::FormationPreview> &previews);
    void executeRequested(const ssl::ai::FormationIntent &intent);
    void cancelRequested();

private:
    void rebuildRobotList();
    void rebuildMethods();
    void showStatus(const QString &text, bool error);
    QStringList methodNames() const;
    ai::FormationIntent currentIntent(const std::string &method) const;

    std::vector<ai::FormationRobot> m_robots;
    Team m_team = Team::Blue;
    ai::Points2 m_templatePoints;
    bool m_templateScaling = true;
    QString m_templateName;
    ai::Points2 m_customPoints;
    std::vector<ai::FormationPreview> m_previews;
    ai::FormationTrajectoryPlanner::Limits m_limits;

    QListWidget *m_robotList = nullptr;
    QComboBox *m_shape = nullptr;
    QLabel *m_templateLabel = nullptr;
    QPushButton *m_loadTemplate = nullptr;
    QWidget *m_methodBox = nullptr;
    std::vector<QCheckBox *> m_methodChecks;
    QDoubleSpinBox *m_minSpacing = nullptr;
    QDoubleSpinBox *m_maxSpeed = nullptr;
    QDoubleSpinBox *m_maxAcceleration = nullptr;
    QTableWidget *m_table = nullptr;
    QComboBox *m_chosen = nullptr;
    QPushButton *m_execute = nullptr;
    QPushButton *m_cancel = nullptr;
    QLabel *m_status = nullptr;
    bool m_updating = false;
};

} // namespace ssl::widgets

Q_DECLARE_METATYPE(std::vector<ssl::ai::FormationRobot>)
Q_DECLARE_METATYPE(std::vector<ssl::ai::FormationPreview>)
Q_DECLARE_METATYPE(ssl::ai::FormationIntent)
