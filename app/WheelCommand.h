#pragma once

#include "Subcommand.h"

#include <memory>
#include <vector>

namespace ssl::app {

// `ssl-station wheel step|gains …`: the wheel-controller workflow of thesis
// ch. 3 from the command line (WheelStepCommand, WheelGainsCommand).
class WheelCommand : public Subcommand
{
public:
    WheelCommand();
    QString name() const override { return QStringLiteral("wheel"); }
    QString summary() const override { return QStringLiteral("Wheel step test and gains (identify, load, verify)"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;

private:
    std::vector<std::unique_ptr<Subcommand>> m_actions;
};

} // namespace ssl::app
