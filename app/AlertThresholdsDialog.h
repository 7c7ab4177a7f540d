#pragma once

#include "AlertMonitor.h"

#include <QDialog>

#include <optional>

class QDoubleSpinBox;

namespace ssl::app {

// Settings → Alert thresholds: one spin box per limit of AlertThresholds.
class AlertThresholdsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit AlertThresholdsDialog(const AlertThresholds &thresholds, QWidget *parent = nullptr);
    AlertThresholds thresholds() const;
    // Runs the dialog; the edited thresholds, or nullopt when cancelled.
    static std::optional<AlertThresholds> edit(const AlertThresholds &thresholds, QWidget *parent);

private:
    QDoubleSpinBox *m_notSeen, *m_battery, *m_kicker, *m_loss, *m_telemetry, *m_rate, *m_referee;
};

} // namespace ssl::app
