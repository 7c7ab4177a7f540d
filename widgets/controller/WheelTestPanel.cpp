#include "widgets/controller/WheelTestPanel.h"

#include "loop/WheelStepCsv.h"
#include "lti/ControllerDesign.h"
#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/plots/PlotBase.h"
#include "widgets/plots/TimeSeriesData.h"

#include <qwt_plot_curve.h>

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace ssl::widgets {

using loop::GainsVerdict;
using loop::WheelStepStatus;

namespace {
constexpr double kMs = 1e3;
constexpr int kAllWheels = -1;
const QString kMeasured = QStringLiteral("measured");
const QString kFit = QStringLiteral("fit");
const QString kPredicted = QStringLiteral("predicted (design, as measured)");
const QString kPredictedLinear = QStringLiteral("H(z)");

std::shared_ptr<const lti::TimeSeries> share(const lti::TimeSeries &s)
{
    return std::make_shared<const lti::TimeSeries>(s);
}

QString ms(double s)
{
    return std::isfinite(s) ? QString::number(s * kMs, 'f', 1) + QStringLiteral(" ms") : QStringLiteral("–");
}

QString pct(double p)
{
    return std::isfinite(p) ? QString::number(p, 'f', 2) + QStringLiteral(" %") : QStringLiteral("–");
}
} // namespace

WheelTestPanel::WheelTestPanel(ControllerDesignPanel *design, QWidget *parent)
    : QWidget(parent)
    , m_design(design)
    , m_confirm([this](const QString &q) {
        return QMessageBox::question(this, tr("Step test"), q) == QMessageBox::Yes;
    })
{
    // Everything in a scroll area: the dock may be shorter than the panel.
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *content = new QWidget;
    scroll->setWidget(content);
    outer->addWidget(scroll);
    auto *layout = new QVBoxLayout(content);

    auto *test = new QGroupBox(tr("Step test (robot lifted)"));
    auto *form = new QFormLayout(test);
    m_robot = new QComboBox;
    m_robot->setObjectName(QStringLiteral("robot"));
    m_wheel = new QComboBox;
    m_wheel->setObjectName(QStringLiteral("wheel"));
    for (int w = 0; w < 4; ++w)
        m_wheel->addItem(tr("wheel %1").arg(w), w);
    m_wheel->addItem(tr("all four in turn"), kAllWheels);
    m_duty = new QSpinBox;
    m_duty->setRange(-600, 600);
    m_duty->setValue(300);
    m_duty->setSuffix(tr(" duty steps"));
    m_duration = new QSpinBox;
    m_duration->setRange(1, 1000);
    m_duration->setValue(300);
    m_duration->setSuffix(tr(" ms"));
    form->addRow(tr("Robot"), m_robot);
    form->addRow(tr("Wheel"), m_wheel);
    form->addRow(tr("Duty step"), m_duty);
    form->addRow(tr("Duration"), m_duration);
    auto *buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("Run step test…"));
    m_abort = new QPushButton(tr("Abort"));
    m_useFit = new QPushButton(tr("Use fit as plant"));
    buttons->addWidget(m_run);
    buttons->addWidget(m_abort);
    buttons->addWidget(m_useFit);
    form->addRow(buttons);
    m_progress = new QProgressBar;
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    form->addRow(tr("Samples"), m_progress);
    m_fitLabel = new QLabel(tr("No step test yet."));
    m_fitLabel->setWordWrap(true);
    m_fitLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(m_fitLabel);
    layout->addWidget(test);

    m_plot = new PlotBase(tr("Wheel step"));
    m_plot->setAxisTitles(tr("time [ms]"), tr("Hall frequency [Hz]"));
    m_plot->setMinimumHeight(260);
    layout->addWidget(m_plot, 1);

    auto *gains = new QGroupBox(tr("Gains (the design panel's Kp_dis, Kd_dis)"));
    auto *gl = new QVBoxLayout(gains);
    auto *gb = new QHBoxLayout;
    m_sendOne = new QPushButton(tr("Send to robot"));
    m_sendAll = new QPushButton(tr("Send to all"));
    gb->addWidget(m_sendOne);
    gb->addWidget(m_sendAll);
    gl->addLayout(gb);
    m_verdicts = new QTableWidget(0, 4);
    m_verdicts->setHorizontalHeaderLabels({tr("Robot"), tr("Firmware"), tr("Station (Jury)"), tr("gains_sequence")});
    m_verdicts->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_verdicts->verticalHeader()->hide();
    m_verdicts->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_verdicts->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_verdicts->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    gl->addWidget(m_verdicts);
    layout->addWidget(gains);

    auto *verify = new QGroupBox(tr("Verify: closed-loop speed step with the robot's gains"));
    auto *vl = new QVBoxLayout(verify);
    auto *vb = new QHBoxLayout;
    m_setpoint = new QDoubleSpinBox;
    m_setpoint->setRange(-540.0, 540.0);
    m_setpoint->setValue(200.0);
    m_setpoint->setSuffix(tr(" Hz"));
    m_verify = new QPushButton(tr("Run verification step…"));
    vb->addWidget(new QLabel(tr("Setpoint")));
    vb->addWidget(m_setpoint);
    vb->addWidget(m_verify);
    vl->addLayout(vb);
    m_verifyTable = new QTableWidget(3, 2);
    m_verifyTable->setHorizontalHeaderLabels({tr("Measured"), tr("Predicted")});
    m_verifyTable->setVerticalHeaderLabels({tr("Rise 10–90 %"), tr("Overshoot"), tr("Settling 2 %")});
    m_verifyTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_verifyTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_verifyTable->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_verifyTable->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    vl->addWidget(m_verifyTable);
    layout->addWidget(verify);

    m_status = new QLabel;
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    connect(m_run, &QPushButton::clicked, this, &WheelTestPanel::runStepTest);
    connect(m_abort, &QPushButton::clicked, this, &WheelTestPanel::abortTest);
    connect(m_useFit, &QPushButton::clicked, this, &WheelTestPanel::useFitAsPlant);
    connect(m_sendOne, &QPushButton::clicked, this, &WheelTestPanel::sendToRobot);
    connect(m_sendAll, &QPushButton::clicked, this, &WheelTestPanel::sendToAll);
    connect(m_verify, &QPushButton::clicked, this, &WheelTestPanel::runVerification);
    m_useFit->setEnabled(false);
    m_abort->setEnabled(false);
}

void WheelTestPanel::setRobots(const std::vector<RobotId> &robots)
{
    const QString current = m_robot->currentText();
    QStringList names;
    for (RobotId r : robots)
        names << robotIdName(r);
    QStringList shown;
    for (int i = 0; i < m_robot->count(); ++i)
        shown << m_robot->itemText(i);
    if (names == shown)
        return;
    m_robot->clear();
    m_robot->addItems(names);
    const int keep = m_robot->findText(current);
    if (keep >= 0)
        m_robot->setCurrentIndex(keep);
}

void WheelTestPanel::setTest(RobotId robot, int wheel, int duty, int duration_ms)
{
    if (m_robot->findText(robotIdName(robot)) < 0)
        m_robot->addItem(robotIdName(robot));
    m_robot->setCurrentIndex(m_robot->findText(robotIdName(robot)));
    m_wheel->setCurrentIndex(m_wheel->findData(wheel));
    m_duty->setValue(duty);
    m_duration->setValue(duration_ms);
}

void WheelTestPanel::setVerifySetpoint(double hz)
{
    m_setpoint->setValue(hz);
}

std::optional<RobotId> WheelTestPanel::selectedRobot() const
{
    return parseRobotName(m_robot->currentText());
}

QString WheelTestPanel::fitText() const
{
    return m_fitLabel->text();
}

QString WheelTestPanel::statusText() const
{
    return m_status->text();
}

void WheelTestPanel::setStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c62828") : QString());
}

void WheelTestPanel::requestStep(RobotId robot, int wheel, std::optional<double> setpoint_hz)
{
    loop::WheelStepRequest r;
    r.robot = robot;
    r.wheel = wheel;
    r.dutySteps = m_duty->value();
    r.setpoint_hz = setpoint_hz;
    r.duration_s = m_duration->value() / kMs;
    r.robotLifted = true; // confirmed by the operator before
    Q_EMIT wheelRequest(r);
}

void WheelTestPanel::runStepTest()
{
    const auto robot = selectedRobot();
    if (!robot)
        return setStatus(tr("No robot reports: nothing to test."), true);
    if (m_duty->value() == 0)
        return setStatus(tr("A duty step of 0 does not move the wheel."), true);
    if (!m_confirm(tr("Is %1 lifted, its wheels free of the ground? The wheel will spin at duty %2 for %3 ms.")
                       .arg(robotIdName(*robot))
                       .arg(m_duty->value())
                       .arg(m_duration->value())))
        return setStatus(tr("Step test not started: the robot must be lifted."), true);
    const int wheel = m_wheel->currentData().toInt();
    m_queue.clear();
    m_roundFits.clear();
    if (wheel == kAllWheels)
        m_queue = {1, 2, 3};
    m_expectVerify = false;
    requestStep(*robot, wheel == kAllWheels ? 0 : wheel, std::nullopt);
}

void WheelTestPanel::abortTest()
{
    m_queue.clear();
    Q_EMIT wheelRequest(loop::WheelTestAbort{});
}

void WheelTestPanel::runVerification()
{
    const auto robot = selectedRobot();
    if (!robot)
        return setStatus(tr("No robot reports: nothing to verify."), true);
    const int wheel = std::max(0, m_wheel->currentData().toInt());
    if (!m_confirm(tr("Is %1 lifted? Wheel %2 will run a closed-loop step to %3 Hz.")
                       .arg(robotIdName(*robot))
                       .arg(wheel)
                       .arg(m_setpoint->value())))
        return setStatus(tr("Verification not started: the robot must be lifted."), true);
    m_queue.clear();
    m_expectVerify = true;
    requestStep(*robot, wheel, m_setpoint->value());
}

void WheelTestPanel::useFitAsPlant()
{
    if (!m_fit)
        return setStatus(tr("Run a step test first."), true);
    m_design->usePlantFit(*m_fit);
    setStatus(m_design->statusText(), false);
}

void WheelTestPanel::sendGains(std::vector<RobotId> robots)
{
    loop::WheelGainsRequest g;
    g.robots = std::move(robots);
    g.kpDis = m_design->config().kpDis;
    g.kdDis = m_design->config().kdDis;
    Q_EMIT wheelRequest(g);
}

void WheelTestPanel::sendToRobot()
{
    const auto robot = selectedRobot();
    if (!robot)
        return setStatus(tr("No robot reports: nowhere to send the gains."), true);
    sendGains({*robot});
}

void WheelTestPanel::sendToAll()
{
    sendGains({});
}

void WheelTestPanel::setReport(const loop::WheelTestReportPtr &report)
{
    if (!report || report->revision == m_revision)
        return;
    m_revision = report->revision;
    if (!report->refusal.isEmpty())
        setStatus(report->refusal, true);
    if (report->step.state != WheelStepStatus::State::Idle)
        showStep(report->step);
    if (report->gains)
        showVerdicts(*report->gains);
}

void WheelTestPanel::showStep(const WheelStepStatus &s)
{
    m_progress->setValue(static_cast<int>(std::lround(100.0 * s.progress())));
    m_run->setEnabled(!(s.state == WheelStepStatus::State::Running));
    m_abort->setEnabled(s.state == WheelStepStatus::State::Running);
    auto *measured = m_plot->curve(kMeasured, QPen(QColor(0x1565c0), 1.5));
    measured->setData(new TimeSeriesData(share(s.samples), kMs));
    if (s.state == WheelStepStatus::State::Running) {
        m_plot->removeCurve(kFit);
        m_plot->replot();
        setStatus(s.message, false);
        return;
    }
    if (s.sequence == m_handledSequence) {
        m_plot->replot();
        return;
    }
    m_handledSequence = s.sequence;
    setStatus(s.message, s.state != WheelStepStatus::State::Done);
    if (s.state != WheelStepStatus::State::Done) {
        m_queue.clear();
        m_plot->replot();
        return;
    }
    saveRecord(s);
    if (s.closedLoop()) {
        showVerification(s);
        m_plot->replot();
        return;
    }
    m_plot->removeCurve(kPredicted);
    m_plot->removeCurve(kPredictedLinear);
    if (s.fit && s.fit->model) {
        const lti::FopdtModel &f = *s.fit->model;
        m_fit = f;
        m_roundFits.push_back(f);
        m_useFit->setEnabled(true);
        m_plot->curve(kFit, QPen(QColor(0xef6c00), 1.5, Qt::DashLine))
            ->setData(new TimeSeriesData(share(f.response(s.samples, s.dutySteps)), kMs));
        QString text = tr("Wheel %1: K = %2 Hz/step, τ = %3, delay = %4, rmse = %5 Hz")
                           .arg(s.wheel)
                           .arg(f.gain, 0, 'f', 4)
                           .arg(ms(f.tau_s), ms(f.delay_s))
                           .arg(f.rmse, 0, 'f', 2);
        if (s.fit63 && s.fit63->model)
            text += tr("; 63 % rule: K = %1, τ = %2").arg(s.fit63->model->gain, 0, 'f', 4).arg(ms(s.fit63->model->tau_s));
        if (m_roundFits.size() > 1) {
            // All four in turn: the plant is their mean.
            lti::FopdtModel mean;
            for (const auto &r : m_roundFits) {
                mean.gain += r.gain / static_cast<double>(m_roundFits.size());
                mean.tau_s += r.tau_s / static_cast<double>(m_roundFits.size());
                mean.delay_s += r.delay_s / static_cast<double>(m_roundFits.size());
            }
            m_fit = mean;
            text += tr("\nMean of %1 wheels: K = %2 Hz/step, τ = %3, delay = %4")
                        .arg(m_roundFits.size())
                        .arg(mean.gain, 0, 'f', 4)
                        .arg(ms(mean.tau_s), ms(mean.delay_s));
        }
        m_fitLabel->setText(text);
        m_design->setMeasuredStep(s.samples, s.dutySteps, *s.fit,
                                  tr("%1 wheel %2").arg(robotIdName(s.robot)).arg(s.wheel));
    } else {
        m_fitLabel->setText(tr("No fit: %1").arg(s.fit ? s.fit->error : QString()));
    }
    m_plot->replot();
    if (!m_queue.empty()) {
        const int next = m_queue.front();
        m_queue.erase(m_queue.begin());
        requestStep(s.robot, next, std::nullopt);
    }
}

void WheelTestPanel::saveRecord(const WheelStepStatus &s)
{
    QString folder = m_folder;
    if (folder.isEmpty() && !m_design->configPath().isEmpty() && !m_design->configPath().startsWith(QLatin1Char(':')))
        folder = QFileInfo(m_design->configPath()).absolutePath();
    if (folder.isEmpty())
        folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/wheel-tests");
    QDir().mkpath(folder);
    const QDateTime now = QDateTime::currentDateTimeUtc();
    const QString path = QDir(folder).filePath(loop::WheelStepCsv::defaultFileName(s, now));
    const QString error = loop::WheelStepCsv::save(s, now, path);
    if (!error.isEmpty())
        return setStatus(tr("Not saved: %1").arg(error), true);
    m_lastCsv = path;
    setStatus(s.message + tr(" — saved %1").arg(QDir::toNativeSeparators(path)), false);
}

void WheelTestPanel::showVerdicts(const loop::WheelGainsStatus &g)
{
    lti::WheelMotorConfig plant = m_design->config();
    plant.kpDis = g.kpDis;
    plant.kdDis = g.kdDis;
    const bool station = lti::ControllerDesign::analyse(plant).discrete.stable;
    m_verdicts->setRowCount(static_cast<int>(g.robots.size()));
    for (int i = 0; i < static_cast<int>(g.robots.size()); ++i) {
        const GainsVerdict &v = g.robots[static_cast<size_t>(i)];
        m_verdicts->setItem(i, 0, new QTableWidgetItem(robotIdName(v.robot)));
        m_verdicts->setItem(i, 1, new QTableWidgetItem(loop::verdictName(v.state)));
        m_verdicts->setItem(i, 2, new QTableWidgetItem(station ? tr("stable") : tr("unstable")));
        m_verdicts->setItem(i, 3, new QTableWidgetItem(QString::number(v.reportedSequence)));
        const bool disagree = (v.state == GainsVerdict::State::Accepted && !station) ||
                              (v.state == GainsVerdict::State::Rejected && station);
        if (disagree)
            for (int c = 1; c < 3; ++c)
                m_verdicts->item(i, c)->setBackground(QColor(0xffcdd2));
    }
}

void WheelTestPanel::showVerification(const WheelStepStatus &s)
{
    const lti::ClosedLoopVerification v =
        lti::verifyClosedLoopStep(s.samples, m_design->config(), *s.setpoint_hz, true);
    m_lastVerification = v;
    m_plot->removeCurve(kFit);
    m_plot->curve(kPredicted, QPen(QColor(0x2e7d32), 1.5, Qt::DashLine))
        ->setData(new TimeSeriesData(share(v.predictedMeasured), kMs));
    m_plot->curve(kPredictedLinear, QPen(QColor(0x9e9e9e), 1.0, Qt::DotLine))
        ->setData(new TimeSeriesData(share(v.predictedLinear), kMs));
    const auto row = [&](int r, const QString &measured, const QString &predicted) {
        m_verifyTable->setItem(r, 0, new QTableWidgetItem(measured));
        m_verifyTable->setItem(r, 1, new QTableWidgetItem(predicted));
    };
    row(0, ms(v.measuredMetrics.riseTime_s), ms(v.predictedMetrics.riseTime_s));
    row(1, pct(v.measuredMetrics.overshoot_pct), pct(v.predictedMetrics.overshoot_pct));
    row(2, ms(v.measuredMetrics.settlingTime_s), ms(v.predictedMetrics.settlingTime_s));
    m_fitLabel->setText(tr("Closed loop to %1 Hz: overshoot %2 points from the prediction, settling ×%3")
                            .arg(*s.setpoint_hz)
                            .arg(v.overshootDifference_pts, 0, 'f', 2)
                            .arg(v.settlingRatio, 0, 'f', 3));
}

} // namespace ssl::widgets
