#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station wheel gains`: sends speed-controller gains (Kp_dis, Kd_dis)
// to one robot or all, and reports each robot's verdict (its own Jury check)
// with the gains_sequence it reports, next to the station's Jury check.
class WheelGainsCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("gains"); }
    QString summary() const override { return QStringLiteral("Send speed-controller gains to robots"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
