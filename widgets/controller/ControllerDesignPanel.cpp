#include "widgets/controller/ControllerDesignPanel.h"

#include "lti/StepCsv.h"
#include "lti/WheelMotorConfigFile.h"
#include "widgets/controller/GainEditor.h"
#include "widgets/plots/PlotBase.h"
#include "widgets/plots/PoleZeroPlot.h"
#include "widgets/plots/StabilityRegionPlot.h"
#include "widgets/plots/TimeSeriesData.h"

#include <qwt_plot_curve.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace ssl::widgets {

using namespace ssl::lti;

namespace {

constexpr double kMs = 1e3;    // editors show times in milliseconds
constexpr int kRegionSteps = 300; // per axis in the panel (the benchmark uses 400)

QDoubleSpinBox *spin(double min, double max, int decimals, const QString &suffix)
{
    auto *s = new QDoubleSpinBox;
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    return s;
}

std::shared_ptr<const TimeSeries> share(const TimeSeries &s)
{
    return std::make_shared<const TimeSeries>(s);
}

QString figure(double v, double scale = 1.0, int precision = 4)
{
    return std::isfinite(v) ? QString::number(v * scale, 'g', precision) : QStringLiteral("—");
}


} // namespace

ControllerDesignPanel::ControllerDesignPanel(QWidget *parent)
    : QWidget(parent)
{
    m_stepPlot = new PlotBase(tr("Step response"));
    m_stepPlot->setAxisTitles(tr("time (ms)"), tr("Hall frequency (Hz)"));
    m_regionPlot = new StabilityRegionPlot;
    m_poleZeroPlot = new PoleZeroPlot;
    m_metrics = new QTableWidget(0, 6);
    m_metrics->setHorizontalHeaderLabels(
        {tr("response"), tr("rise ms"), tr("peak ms"), tr("overshoot %"), tr("settling ms"), tr("final Hz")});
    m_metrics->setToolTip(tr("Rise: 10→90 % of the final value. Settling: last exit from a ±2 % band.\n"
                             "— : no such figure (no overshoot, not settled, or an unstable loop)."));
    m_metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_metrics->horizontalHeader()->setStretchLastSection(true);
    m_metrics->verticalHeader()->hide();
    m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_metrics->setSelectionMode(QAbstractItemView::NoSelection);

    auto *plots = new QWidget;
    auto *grid = new QGridLayout(plots);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(m_stepPlot, 0, 0);
    grid->addWidget(m_regionPlot, 0, 1);
    grid->addWidget(m_poleZeroPlot, 1, 0);
    auto *metricsBox = new QGroupBox(tr("Step metrics"));
    auto *metricsLayout = new QVBoxLayout(metricsBox);
    m_verdict = new QLabel;
    m_verdict->setWordWrap(true);
    metricsLayout->addWidget(m_verdict);
    metricsLayout->addWidget(m_metrics);
    grid->addWidget(metricsBox, 1, 1);
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(1, 1);

    auto *split = new QSplitter(Qt::Horizontal);
    split->addWidget(buildEditors());
    split->addWidget(plots);
    split->setStretchFactor(1, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(split);

    m_regionPlantBox->setEnabled(m_mode == Mode::IncrementalPd);
    connect(m_regionPlot, &StabilityRegionPlot::gainsDragged, this, [this](double g1, double g2) { setGains(g1, g2); });

    setConfig(m_config);
}

QWidget *ControllerDesignPanel::buildEditors()
{
    auto *panel = new QWidget;
    auto *v = new QVBoxLayout(panel);
    v->setContentsMargins(0, 0, 0, 0);

    auto *plant = new QGroupBox(tr("Plant (one wheel: duty → Hall Hz)"));
    auto *pf = new QFormLayout(plant);
    m_actuatorGain = spin(1e-6, 1e3, 5, tr(" V/step"));
    m_actuatorTau = spin(0.001, 1e4, 3, tr(" ms"));
    m_includeActuator = new QCheckBox(tr("actuator dynamics (3.3.4)"));
    m_motorGain = spin(1e-3, 1e6, 3, tr(" Hz/V"));
    m_motorTau = spin(0.01, 1e4, 2, tr(" ms"));
    m_delay = spin(0.0, 1000.0, 2, tr(" ms"));
    m_includeDelay = new QCheckBox(tr("include response delay"));
    m_ts = spin(0.01, 1000.0, 3, tr(" ms"));
    m_pwmSteps = new QSpinBox;
    m_pwmSteps->setRange(1, 1 << 20);
    m_pwmSteps->setKeyboardTracking(false);
    pf->addRow(tr("actuator gain"), m_actuatorGain);
    pf->addRow(tr("actuator τ"), m_actuatorTau);
    pf->addRow(QString(), m_includeActuator);
    pf->addRow(tr("motor gain"), m_motorGain);
    pf->addRow(tr("motor τ"), m_motorTau);
    pf->addRow(tr("response delay"), m_delay);
    pf->addRow(QString(), m_includeDelay);
    pf->addRow(tr("sample time Ts"), m_ts);
    pf->addRow(tr("PWM steps"), m_pwmSteps);
    v->addWidget(plant);

    auto *ctl = new QGroupBox(tr("Controller"));
    auto *cv = new QVBoxLayout(ctl);
    m_modeBox = new QComboBox;
    m_modeBox->addItem(tr("Continuous PI (Kp, Ki)"));
    m_modeBox->addItem(tr("Firmware incremental PD (Kp_dis, Kd_dis)"));
    cv->addWidget(m_modeBox);
    m_regionPlantBox = new QComboBox;
    m_regionPlantBox->addItem(tr("region on the exact ZOH plant"));
    m_regionPlantBox->addItem(tr("region on the first-order plant (thesis 3.39)"));
    cv->addWidget(m_regionPlantBox);
    m_gain1 = new GainEditor(QStringLiteral("Kp"));
    m_gain2 = new GainEditor(QStringLiteral("Ki"));
    cv->addWidget(m_gain1);
    cv->addWidget(m_gain2);
    auto *rf = new QFormLayout;
    m_reference = spin(-1e5, 1e5, 1, tr(" Hz"));
    m_reference->setValue(m_options.reference_Hz);
    rf->addRow(tr("speed step"), m_reference);
    cv->addLayout(rf);
    v->addWidget(ctl);

    auto *files = new QGroupBox(tr("Files"));
    auto *fg = new QGridLayout(files);
    auto button = [&](const QString &text, const QString &tip, void (ControllerDesignPanel::*slot)(), int row, int col) {
        auto *b = new QPushButton(text);
        b->setToolTip(tip);
        connect(b, &QPushButton::clicked, this, slot);
        fg->addWidget(b, row, col);
        return b;
    };
    button(tr("Open config…"), tr("Load a wheel motor JSON file"), &ControllerDesignPanel::openConfigDialog, 0, 0);
    button(tr("Save config…"), tr("Save plant and gains as JSON"), &ControllerDesignPanel::saveConfigDialog, 0, 1);
    button(tr("Import step CSV…"), tr("Overlay a measured step response and fit a model"),
           &ControllerDesignPanel::importStepCsvDialog, 1, 0);
    button(tr("Use fit as plant"), tr("Set motor gain, τ and delay from the fitted model"),
           &ControllerDesignPanel::useFitAsPlant, 1, 1);
    button(tr("Export plot…"), tr("Step plot as PNG, SVG or PDF"), &ControllerDesignPanel::exportPlotDialog, 2, 0);
    button(tr("Export data…"), tr("Step plot curves as CSV"), &ControllerDesignPanel::exportDataDialog, 2, 1);
    v->addWidget(files);

    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(m_status);
    v->addStretch(1);

    const auto changed = [this] {
        if (!m_updating)
            recompute();
    };
    for (QDoubleSpinBox *s : {m_actuatorGain, m_actuatorTau, m_motorGain, m_motorTau, m_delay, m_ts, m_reference})
        connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
    connect(m_pwmSteps, qOverload<int>(&QSpinBox::valueChanged), this, changed);
    connect(m_includeActuator, &QCheckBox::toggled, this, changed);
    connect(m_includeDelay, &QCheckBox::toggled, this, changed);
    connect(m_gain1, &GainEditor::valueChanged, this, changed);
    connect(m_gain2, &GainEditor::valueChanged, this, changed);
    connect(m_regionPlantBox, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(m_modeBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int index) { setMode(index == 0 ? Mode::ContinuousPi : Mode::IncrementalPd); });
    return panel;
}

void ControllerDesignPanel::setConfig(const WheelMotorConfig &config)
{
    m_config = config;
    writeEditors();
    recompute();
}

void ControllerDesignPanel::setMode(Mode mode)
{
    m_mode = mode;
    {
        const QSignalBlocker block(m_modeBox);
        m_modeBox->setCurrentIndex(mode == Mode::ContinuousPi ? 0 : 1);
    }
    m_regionPlantBox->setEnabled(mode == Mode::IncrementalPd);
    writeEditors();
    recompute();
}

void ControllerDesignPanel::setGains(double g1, double g2)
{
    if (m_mode == Mode::ContinuousPi) {
        m_config.kp = g1;
        m_config.ki = g2;
    } else {
        m_config.kpDis = g1;
        m_config.kdDis = g2;
    }
    m_updating = true;
    m_gain1->setValue(g1);
    m_gain2->setValue(g2);
    m_updating = false;
    recompute();
}

bool ControllerDesignPanel::currentGainsStable() const
{
    return m_mode == Mode::ContinuousPi ? m_result.continuous.stable : m_result.discrete.stable;
}

void ControllerDesignPanel::configureGainEditors()
{
    const bool pi = m_mode == Mode::ContinuousPi;
    const GainAxis &x = m_axisX, &y = m_axisY;
    m_gain1->setName(pi ? QStringLiteral("Kp") : QStringLiteral("Kp_dis"));
    m_gain2->setName(pi ? QStringLiteral("Ki") : QStringLiteral("Kd_dis"));
    m_gain1->setRange(x.min, x.max, pi ? 3 : 4);
    m_gain2->setRange(y.min, y.max, pi ? 2 : 6);
    m_gain1->setValue(pi ? m_config.kp : m_config.kpDis);
    m_gain2->setValue(pi ? m_config.ki : m_config.kdDis);
}

void ControllerDesignPanel::writeEditors()
{
    m_updating = true;
    m_actuatorGain->setValue(m_config.actuatorGain_VPerStep);
    m_actuatorTau->setValue(m_config.actuatorTau_s * kMs);
    m_includeActuator->setChecked(m_config.includeActuator);
    m_motorGain->setValue(m_config.motorGain_HzPerV);
    m_motorTau->setValue(m_config.motorTau_s * kMs);
    m_delay->setValue(m_config.responseDelay_s * kMs);
    m_includeDelay->setChecked(m_options.includeDelay);
    m_ts->setValue(m_config.ts_s * kMs);
    m_pwmSteps->setValue(m_config.pwmSteps);
    // Until the region is framed, the sliders use the default windows.
    const bool pi = m_mode == Mode::ContinuousPi;
    m_axisX = pi ? ControllerDesign::defaultKpAxis(kRegionSteps) : ControllerDesign::defaultKpDisAxis(m_config, kRegionSteps);
    m_axisY = pi ? ControllerDesign::defaultKiAxis(m_config, kRegionSteps)
                 : ControllerDesign::defaultKdDisAxis(m_config, kRegionSteps);
    configureGainEditors();
    m_updating = false;
}

void ControllerDesignPanel::readEditors()
{
    m_config.actuatorGain_VPerStep = m_actuatorGain->value();
    m_config.actuatorTau_s = m_actuatorTau->value() / kMs;
    m_config.includeActuator = m_includeActuator->isChecked();
    m_config.motorGain_HzPerV = m_motorGain->value();
    m_config.motorTau_s = m_motorTau->value() / kMs;
    m_config.responseDelay_s = m_delay->value() / kMs;
    m_config.ts_s = m_ts->value() / kMs;
    m_config.pwmSteps = m_pwmSteps->value();
    if (m_mode == Mode::ContinuousPi) {
        m_config.kp = m_gain1->value();
        m_config.ki = m_gain2->value();
    } else {
        m_config.kpDis = m_gain1->value();
        m_config.kdDis = m_gain2->value();
    }
    m_options.includeDelay = m_includeDelay->isChecked();
    m_options.reference_Hz = m_reference->value();
    m_firstOrderRegion = m_regionPlantBox->currentIndex() == 1;
}

void ControllerDesignPanel::recompute()
{
    readEditors();
    if (m_options.reference_Hz == 0.0)
        m_options.reference_Hz = 1.0;
    m_result = ControllerDesign::analyse(m_config, m_options);
    updateRegion();
    m_regionPlot->setMarker(m_gain1->value(), m_gain2->value(), currentGainsStable());
    updateStepPlot();
    const bool discrete = m_mode == Mode::IncrementalPd;
    m_poleZeroPlot->setRoots(discrete ? m_result.discrete.poles : m_result.continuous.poles,
                             discrete ? m_result.discrete.zeros : m_result.continuous.zeros, discrete);
    updateMetrics();
    Q_EMIT configChanged(m_config);
}

void ControllerDesignPanel::updateRegion()
{
    const bool delay = m_options.includeDelay && m_mode == Mode::IncrementalPd && !m_firstOrderRegion;
    if (m_regionPlantFor && m_regionPlantFor->samePlant(m_config) && m_regionModeFor == m_mode &&
        m_regionDelayFor == delay && m_regionFirstOrderFor == m_firstOrderRegion)
        return;
    StabilityMap map;
    if (m_mode == Mode::ContinuousPi) {
        m_axisX = ControllerDesign::defaultKpAxis(kRegionSteps);
        m_axisY = ControllerDesign::defaultKiAxis(m_config, kRegionSteps);
        map = sweepStability(ControllerDesign::continuousLoop(m_config), m_axisX, m_axisY);
    } else {
        const auto plant = m_firstOrderRegion ? ControllerDesign::DiscretePlant::FirstOrder
                                              : ControllerDesign::DiscretePlant::Exact;
        const AffineCharacteristic loop = ControllerDesign::discreteLoop(m_config, plant, delay);
        // A delay shrinks the region to a corner of the delay-free window: zoom onto it.
        std::tie(m_axisX, m_axisY) = ControllerDesign::frameStableRegion(
            loop, ControllerDesign::defaultKpDisAxis(m_config), ControllerDesign::defaultKdDisAxis(m_config),
            m_config.kpDis, m_config.kdDis, kRegionSteps);
        map = sweepStability(loop, m_axisX, m_axisY);
    }
    const auto shared = std::make_shared<const StabilityMap>(std::move(map));
    if (m_mode == Mode::ContinuousPi) {
        m_regionPlot->setMap(shared, QStringLiteral("Kp"), QStringLiteral("Ki"));
        m_regionPlot->setTitle(tr("Stable gains (Routh)"));
        m_regionPlot->setBoundaries(m_result.continuous.region);
    } else {
        m_regionPlot->setMap(shared, QStringLiteral("Kp_dis"), QStringLiteral("Kd_dis"));
        m_regionPlot->setTitle(m_firstOrderRegion ? tr("Stable gains (Jury, first-order plant)")
                                                  : tr("Stable gains (Jury, exact plant%1)")
                                                        .arg(delay ? tr(" + delay") : QString()));
        // The dashed lines are always eq. 3.47 (corrected) for the first-order plant.
        m_regionPlot->setBoundaries(m_result.discrete.firstOrderRegion);
    }
    // The sliders sweep the plotted window.
    m_updating = true;
    configureGainEditors();
    m_updating = false;
    m_regionPlantFor = m_config;
    m_regionModeFor = m_mode;
    m_regionDelayFor = delay;
    m_regionFirstOrderFor = m_firstOrderRegion;
}

void ControllerDesignPanel::updateStepPlot()
{
    const bool pi = m_mode == Mode::ContinuousPi;
    const ContinuousDesign &c = m_result.continuous;
    const DiscreteDesign &d = m_result.discrete;
    const QString clamp = m_options.includeDelay ? tr(", PWM clamp + delay") : tr(", PWM clamp");

    struct Shown
    {
        QString name;
        const TimeSeries *series;
        QColor color;
        bool dots;
        Qt::PenStyle style;
    };
    std::vector<Shown> shown{{tr("open loop"), &c.openLoopStep, QColor(120, 120, 120), false, Qt::DashLine}};
    if (pi) {
        shown.push_back({tr("PI closed loop (linear)"), &c.closedLoopStep, QColor(0, 90, 200), false, Qt::SolidLine});
        shown.push_back({tr("PI closed loop") + clamp, &c.saturatedStep, QColor(230, 120, 0), false, Qt::SolidLine});
    } else {
        shown.push_back({tr("firmware loop H(z)"), &d.linearStep, QColor(0, 90, 200), true, Qt::SolidLine});
        shown.push_back({tr("firmware loop simulated") + clamp, &d.simulatedStep, QColor(230, 120, 0), false,
                         Qt::SolidLine});
    }
    QStringList keep;
    for (const Shown &s : shown) {
        QwtPlotCurve *curve = m_stepPlot->curve(s.name, QPen(s.color, 1.6, s.style), s.dots);
        curve->setData(new TimeSeriesData(share(*s.series), kMs));
        keep << s.name;
    }
    if (m_measured) {
        QwtPlotCurve *m = m_stepPlot->curve(tr("measured"), QPen(QColor(0, 150, 0)), true);
        m->setData(new TimeSeriesData(m_measured, kMs));
        keep << tr("measured");
        if (m_fit && m_fit->model) {
            QwtPlotCurve *f = m_stepPlot->curve(tr("fitted model"), QPen(QColor(160, 0, 160), 1.6, Qt::DashDotLine));
            f->setData(new TimeSeriesData(share(m_fit->model->response(*m_measured, m_measuredInput)), kMs));
            keep << tr("fitted model");
        }
    }
    QwtPlotCurve *ref = m_stepPlot->curve(tr("reference"), QPen(Qt::black, 1.0, Qt::DotLine));
    ref->setSamples(QVector<QPointF>{{0.0, m_options.reference_Hz}, {m_options.horizon_s * kMs, m_options.reference_Hz}});
    keep << tr("reference");
    for (const QString &name : m_stepPlot->curveNames())
        if (!keep.contains(name))
            m_stepPlot->removeCurve(name);

    // Keep an unstable response from blowing the axis up to 1e30: clip to a
    // few times the reference so the divergence is visible but readable.
    const double r = std::abs(m_options.reference_Hz);
    m_stepPlot->setAxisScale(QwtPlot::xBottom, 0.0, m_options.horizon_s * kMs);
    double lo = 0.0, hi = 0.0;
    for (const QString &name : keep) {
        const QRectF bounds = m_stepPlot->curve(name)->boundingRect(); // TimeSeriesData keeps it
        if (bounds.isValid()) {
            lo = std::min(lo, bounds.top());
            hi = std::max(hi, bounds.bottom());
        }
    }
    m_stepPlot->setAxisScale(QwtPlot::yLeft, std::max(lo, -2.0 * r) * 1.05, std::min(hi, 3.0 * r) * 1.05 + 1e-9);
    m_stepPlot->replot();
}

void ControllerDesignPanel::updateMetrics()
{
    const ContinuousDesign &c = m_result.continuous;
    const DiscreteDesign &d = m_result.discrete;
    struct Row
    {
        QString name;
        const StepMetrics *m;
    };
    std::vector<Row> rows{{tr("open loop"), &c.openLoopMetrics}};
    if (m_mode == Mode::ContinuousPi) {
        rows.push_back({tr("PI, linear"), &c.closedLoopMetrics});
        rows.push_back({tr("PI, PWM clamp"), &c.saturatedMetrics});
    } else {
        rows.push_back({tr("firmware H(z)"), &d.linearMetrics});
        rows.push_back({tr("firmware simulated"), &d.simulatedMetrics});
    }
    m_metrics->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        const StepMetrics &m = *rows[static_cast<size_t>(i)].m;
        const QStringList cells{rows[static_cast<size_t>(i)].name, figure(m.riseTime_s, kMs), figure(m.peakTime_s, kMs),
                                figure(m.overshoot_pct, 1.0, 3), figure(m.settlingTime_s, kMs),
                                figure(m.steadyState, 1.0, 5)};
        for (int j = 0; j < cells.size(); ++j)
            m_metrics->setItem(i, j, new QTableWidgetItem(cells[j]));
    }
    const bool stable = currentGainsStable();
    const QString poles = m_mode == Mode::ContinuousPi ? tr("Routh: %1 sign change(s) in the first column")
                                                             .arg(c.routh.signChanges)
                                                       : tr("Jury: %1 of %2 conditions hold")
                                                             .arg(std::count_if(d.jury.conditions.begin(),
                                                                                d.jury.conditions.end(),
                                                                                [](const auto &j) { return j.satisfied; }))
                                                             .arg(d.jury.conditions.size());
    m_verdict->setText(stable ? tr("<b style='color:#070'>Closed loop stable.</b> %1").arg(poles)
                              : tr("<b style='color:#c00'>Closed loop UNSTABLE.</b> %1").arg(poles));
    if (m_fit && m_fit->model) {
        const FopdtModel &f = *m_fit->model;
        m_verdict->setText(m_verdict->text() +
                           tr("<br>Fit: K = %1 Hz/step, τ = %2 ms, delay = %3 ms, rmse %4 Hz")
                               .arg(figure(f.gain, 1.0, 4), figure(f.tau_s, kMs), figure(f.delay_s, kMs),
                                    figure(f.rmse, 1.0, 3)) +
                           (m_fit->warnings.isEmpty() ? QString() : QStringLiteral("<br>⚠ ") + m_fit->warnings.join("<br>⚠ ")));
    }
}

void ControllerDesignPanel::setStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00000") : QString());
}

QString ControllerDesignPanel::statusText() const
{
    return m_status->text();
}

bool ControllerDesignPanel::loadConfig(const QString &path)
{
    const WheelMotorConfigLoad load = WheelMotorConfigFile::load(path);
    if (!load.config) {
        setStatus(tr("Not loaded, keeping the current values: %1").arg(load.error), true);
        return false;
    }
    setConfig(*load.config);
    m_configPath = path;
    setStatus(tr("Loaded %1").arg(QFileInfo(path).fileName()), false);
    return true;
}

bool ControllerDesignPanel::saveConfig(const QString &path)
{
    const QString error = WheelMotorConfigFile::save(m_config, path);
    if (error.isEmpty())
        m_configPath = path;
    setStatus(error.isEmpty() ? tr("Saved %1").arg(QFileInfo(path).fileName()) : error, !error.isEmpty());
    return error.isEmpty();
}

bool ControllerDesignPanel::importStepCsv(const QString &path)
{
    const StepCsvRead read = StepCsv::read(path);
    if (!read.series) {
        setStatus(tr("Not imported: %1").arg(read.error), true);
        return false;
    }
    StepFit fit = StepIdentification::fitLeastSquares(*read.series, m_config.pwmSteps);
    if (!fit.model) {
        setStatus(tr("Not imported: %1: %2").arg(path, fit.error), true);
        return false;
    }
    m_measured = share(*read.series);
    m_measuredInput = m_config.pwmSteps;
    m_fit = fit;
    // Show the whole record.
    m_options.horizon_s = std::max(0.3, m_measured->t.back());
    setStatus(tr("Imported %1 (%2 samples, input step %3 duty)")
                  .arg(QFileInfo(path).fileName())
                  .arg(m_measured->size())
                  .arg(m_measuredInput),
              false);
    recompute();
    return true;
}

void ControllerDesignPanel::setMeasuredStep(const TimeSeries &series, double inputStep, const StepFit &fit,
                                            const QString &name)
{
    if (series.empty())
        return;
    m_measured = share(series);
    m_measuredInput = inputStep;
    m_fit = fit;
    m_options.horizon_s = std::max(0.3, m_measured->t.back());
    setStatus(tr("Measured step %1 (%2 samples, input step %3 duty)").arg(name).arg(series.size()).arg(inputStep),
              false);
    recompute();
}

void ControllerDesignPanel::useFitAsPlant()
{
    if (!m_fit || !m_fit->model) {
        setStatus(tr("Import a measured step first."), true);
        return;
    }
    usePlantFit(*m_fit->model);
}

void ControllerDesignPanel::usePlantFit(const FopdtModel &f)
{
    m_config.motorGain_HzPerV = f.gain / m_config.actuatorGain_VPerStep;
    m_config.motorTau_s = f.tau_s;
    m_config.responseDelay_s = f.delay_s;
    setConfig(m_config);
    setStatus(tr("Plant set from the fit: K = %1 Hz/step, τ = %2 ms, delay = %3 ms")
                  .arg(figure(f.gain), figure(f.tau_s, kMs), figure(f.delay_s, kMs)),
              false);
}

bool ControllerDesignPanel::exportPlot(const QString &path)
{
    const QString error = m_stepPlot->exportImage(path);
    setStatus(error.isEmpty() ? tr("Exported %1").arg(QFileInfo(path).fileName()) : error, !error.isEmpty());
    return error.isEmpty();
}

bool ControllerDesignPanel::exportData(const QString &path)
{
    const QString error = m_stepPlot->exportCsv(path);
    setStatus(error.isEmpty() ? tr("Exported %1").arg(QFileInfo(path).fileName()) : error, !error.isEmpty());
    return error.isEmpty();
}

void ControllerDesignPanel::openConfigDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open wheel motor configuration"), QString(),
                                                      tr("JSON (*.json);;All files (*)"));
    if (!path.isEmpty())
        loadConfig(path);
}

void ControllerDesignPanel::saveConfigDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save wheel motor configuration"),
                                                      QStringLiteral("wheel-motor.json"), tr("JSON (*.json)"));
    if (!path.isEmpty())
        saveConfig(path);
}

void ControllerDesignPanel::importStepCsvDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import measured step response"), QString(),
                                                      tr("CSV (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        importStepCsv(path);
}

void ControllerDesignPanel::exportPlotDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export step plot"), QStringLiteral("step-response.png"),
                                                      tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
    if (!path.isEmpty())
        exportPlot(path);
}

void ControllerDesignPanel::exportDataDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export step data"), QStringLiteral("step-response.csv"),
                                                      tr("CSV (*.csv)"));
    if (!path.isEmpty())
        exportData(path);
}

} // namespace ssl::widgets
