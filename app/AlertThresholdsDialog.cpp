#include "AlertThresholdsDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

namespace ssl::app {

AlertThresholdsDialog::AlertThresholdsDialog(const AlertThresholds &t, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Alert thresholds"));
    auto *form = new QFormLayout(this);
    auto spin = [this](double value, double lo, double hi, double step, const QString &suffix) {
        auto *box = new QDoubleSpinBox(this);
        box->setRange(lo, hi);
        box->setSingleStep(step);
        box->setDecimals(step < 0.1 ? 2 : 1);
        box->setSuffix(suffix);
        box->setValue(value);
        return box;
    };
    m_notSeen = spin(t.notSeen_s, 0.05, 10.0, 0.05, tr(" s"));
    m_battery = spin(t.lowBattery_V, 0.0, 30.0, 0.1, tr(" V"));
    m_kicker = spin(t.kickerCharge_s, 0.5, 60.0, 0.5, tr(" s"));
    m_loss = spin(100.0 * t.radioLoss, 0.0, 100.0, 1.0, tr(" %"));
    m_telemetry = spin(t.noTelemetry_s, 0.1, 30.0, 0.1, tr(" s"));
    m_rate = spin(t.minFrameRate_hz, 0.0, 500.0, 1.0, tr(" frames/s"));
    m_referee = spin(t.refereeSilence_s, 0.1, 30.0, 0.1, tr(" s"));
    form->addRow(tr("Robot not seen for more than"), m_notSeen);
    form->addRow(tr("Battery under"), m_battery);
    form->addRow(tr("Kicker not ready for more than"), m_kicker);
    form->addRow(tr("Radio loss above"), m_loss);
    form->addRow(tr("No telemetry for more than"), m_telemetry);
    form->addRow(tr("Vision frame rate under"), m_rate);
    form->addRow(tr("Referee silent for more than"), m_referee);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

AlertThresholds AlertThresholdsDialog::thresholds() const
{
    AlertThresholds t;
    t.notSeen_s = m_notSeen->value();
    t.lowBattery_V = m_battery->value();
    t.kickerCharge_s = m_kicker->value();
    t.radioLoss = m_loss->value() / 100.0;
    t.noTelemetry_s = m_telemetry->value();
    t.minFrameRate_hz = m_rate->value();
    t.refereeSilence_s = m_referee->value();
    return t;
}

std::optional<AlertThresholds> AlertThresholdsDialog::edit(const AlertThresholds &thresholds, QWidget *parent)
{
    AlertThresholdsDialog dialog(thresholds, parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return dialog.thresholds();
}

} // namespace ssl::app
