#pragma once

#include "loop/WheelTestReport.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

namespace ssl::loop {

// A measured wheel step as the two-column CSV lti::StepCsv reads
// ("t_s,hall_hz"), with '#' header lines naming the robot, wheel, the step
// (duty or closed-loop setpoint), the date and the firmware protocol version.
class WheelStepCsv
{
public:
    static QByteArray format(const WheelStepStatus &step, const QDateTime &when);
    // Writes atomically; returns an error naming the file, or empty.
    static QString save(const WheelStepStatus &step, const QDateTime &when, const QString &path);
    // "blue3-wheel2-duty300-20261217T181500.csv": the file name the panel proposes.
    static QString defaultFileName(const WheelStepStatus &step, const QDateTime &when);
};

} // namespace ssl::loop
