#include "loop/WheelStepCsv.h"

#include "lti/StepCsv.h"

#include "firmware/protocol/Message.h"

#include <QSaveFile>

namespace ssl::loop {

QByteArray WheelStepCsv::format(const WheelStepStatus &s, const QDateTime &when)
{
    QByteArray out;
    out += "# ssl-station wheel step test\n";
    out += "# robot: " + robotIdName(s.robot).toUtf8() + "\n";
    out += "# wheel: " + QByteArray::number(s.wheel) + "\n";
    if (s.closedLoop())
        out += "# closed loop, setpoint_hz: " + QByteArray::number(*s.setpoint_hz, 'g', 6) + "\n";
    else
        out += "# duty_steps: " + QByteArray::number(s.dutySteps) + "\n";
    out += "# date: " + when.toUTC().toString(Qt::ISODate).toUtf8() + "\n";
    out += "# firmware: protocol version " + QByteArray::number(fw::kProtocolVersion) + "\n";
    out += "# samples: " + QByteArray::number(s.receivedSamples) + " of " + QByteArray::number(s.totalSamples) +
           ", every 1 ms from the step\n";
    out += lti::StepCsv::format(s.samples, QStringLiteral("hall_hz"));
    return out;
}

QString WheelStepCsv::save(const WheelStepStatus &step, const QDateTime &when, const QString &path)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return QStringLiteral("%1: %2").arg(path, f.errorString());
    f.write(format(step, when));
    if (!f.commit())
        return QStringLiteral("%1: %2").arg(path, f.errorString());
    return {};
}

QString WheelStepCsv::defaultFileName(const WheelStepStatus &s, const QDateTime &when)
{
    const QString what = s.closedLoop() ? QStringLiteral("closed%1hz").arg(std::lround(*s.setpoint_hz))
                                        : QStringLiteral("duty%1").arg(s.dutySteps);
    return QStringLiteral("%1-wheel%2-%3-%4.csv")
        .arg(robotIdName(s.robot))
        .arg(s.wheel)
        .arg(what, when.toUTC().toString(QStringLiteral("yyyyMMdd'T'HHmmss")));
}

} // namespace ssl::loop
