#pragma once

#include "lti/ControllerDesign.h"
#include "lti/StepIdentification.h"
#include "lti/TimeSeries.h"
#include "lti/WheelMotorConfig.h"

#include <QWidget>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace ssl::widgets {

class GainEditor;
class PlotBase;
class PoleZeroPlot;
class StabilityRegionPlot;

// Designs a wheel's speed controller (thesis ch. 3): edit the plant and the
// gains, see step responses, the stability region (drag the gains in it),
// the pole-zero map and the step metrics. All numbers come from
// lti::ControllerDesign; this class only shows them.
class ControllerDesignPanel : public QWidget
{
    Q_OBJECT
public:
    enum class Mode { ContinuousPi, IncrementalPd };

    explicit ControllerDesignPanel(QWidget *parent = nullptr);

    void setConfig(const lti::WheelMotorConfig &config);
    const lti::WheelMotorConfig &config() const { return m_config; }
    const lti::ControllerDesignResult &result() const { return m_result; }

    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    // The gains of the current mode: (Kp, Ki) or (Kp_dis, Kd_dis).
    void setGains(double g1, double g2);
    bool currentGainsStable() const;

    // File actions; each returns false and shows the reason in the status line
    // (and keeps the last good state) when it fails.
    bool loadConfig(const QString &path);
    bool saveConfig(const QString &path);
    bool importStepCsv(const QString &path);
    // A measured step from elsewhere (the robot's step test) with its fit.
    void setMeasuredStep(const lti::TimeSeries &series, double inputStep, const lti::StepFit &fit,
                         const QString &name);
    // The plant from a fit: K → motor gain (actuator gain kept), τ, delay.
    void usePlantFit(const lti::FopdtModel &fit);
    // The motor configuration file last loaded or saved (empty: none yet).
    QString configPath() const { return m_configPath; }
    bool exportPlot(const QString &path);   // the step plot, .png/.svg/.pdf
    bool exportData(const QString &path);   // the step plot's curves, .csv
    QString statusText() const;

    StabilityRegionPlot *regionPlot() const { return m_regionPlot; }
    PlotBase *stepPlot() const { return m_stepPlot; }
    PoleZeroPlot *poleZeroPlot() const { return m_poleZeroPlot; }
    QTableWidget *metricsTable() const { return m_metrics; }
    GainEditor *gainEditor(int index) const { return index == 0 ? m_gain1 : m_gain2; }

Q_SIGNALS:
    void configChanged(const lti::WheelMotorConfig &config);

public Q_SLOTS:
    void openConfigDialog();
    void saveConfigDialog();
    void importStepCsvDialog();
    void exportPlotDialog();
    void exportDataDialog();
    void useFitAsPlant();

private:
    QWidget *buildEditors();
    void readEditors();
    void writeEditors();
    void configureGainEditors();
    void recompute();
    void updateRegion();
    void updateStepPlot();
    void updateMetrics();
    void setStatus(const QString &text, bool error);

    lti::WheelMotorConfig m_config;
    lti::ControllerDesignOptions m_options;
    lti::ControllerDesignResult m_result;
    Mode m_mode = Mode::ContinuousPi;
    bool m_firstOrderRegion = false;

    // The region depends only on the plant: recomputed when that changes.
    std::optional<lti::WheelMotorConfig> m_regionPlantFor;
    Mode m_regionModeFor = Mode::ContinuousPi;
    bool m_regionDelayFor = false;
    bool m_regionFirstOrderFor = false;

    lti::GainAxis m_axisX, m_axisY; // the region plot's window, also the sliders' ranges
    std::shared_ptr<const lti::TimeSeries> m_measured;
    std::optional<lti::StepFit> m_fit;
    double m_measuredInput = 600.0;
    QString m_configPath;

    QDoubleSpinBox *m_actuatorGain, *m_actuatorTau, *m_motorGain, *m_motorTau, *m_delay, *m_ts;
    QSpinBox *m_pwmSteps;
    QCheckBox *m_includeActuator, *m_includeDelay;
    QComboBox *m_modeBox, *m_regionPlantBox;
    QDoubleSpinBox *m_reference;
    GainEditor *m_gain1, *m_gain2;
    QLabel *m_status;
    QLabel *m_verdict;

    PlotBase *m_stepPlot;
    StabilityRegionPlot *m_regionPlot;
    PoleZeroPlot *m_poleZeroPlot;
    QTableWidget *m_metrics;
    bool m_updating = false;
};

} // namespace ssl::widgets
