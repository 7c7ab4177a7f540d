#include "lti/ControllerDesignReport.h"

#include <QJsonArray>
#include <QTextStream>

#include <cmath>

namespace ssl::lti {

namespace {

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonArray coefficients(const Polynomial &p)
{
    QJsonArray a;
    for (double c : p.descending())
        a.append(number(c));
    if (a.isEmpty())
        a.append(0.0);
    return a;
}

QJsonArray complexList(const std::vector<std::complex<double>> &values)
{
    QJsonArray a;
    for (const auto &v : values)
        a.append(QJsonArray{number(v.real()), number(v.imag())});
    return a;
}

QJsonObject tf(const TransferFunction &g)
{
    return {{"numerator", coefficients(g.numerator())}, {"denominator", coefficients(g.denominator())}};
}

QJsonObject metrics(const StepMetrics &m)
{
    return {{"rise_time_s", number(m.riseTime_s)},         {"peak_time_s", number(m.peakTime_s)},
            {"overshoot_pct", number(m.overshoot_pct)},     {"settling_time_s", number(m.settlingTime_s)},
            {"steady_state", number(m.steadyState)},         {"steady_state_error", number(m.steadyStateError)}};
}

QJsonArray halfPlanes(const std::vector<HalfPlane> &hp)
{
    QJsonArray a;
    for (const auto &h : hp)
        a.append(QJsonObject{{"c0", number(h.c0)},
                             {"c1", number(h.c1)},
                             {"c2", number(h.c2)},
                             {"condition", QString::fromStdString(h.source)}});
    return a;
}

QString fmt(double v, int precision = 4)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("—");
}

QString polyText(const Polynomial &p, QChar var)
{
    const auto d = p.descending();
    QString s;
    const int n = static_cast<int>(d.size()) - 1;
    for (int i = 0; i <= n; ++i) {
        const double c = d[static_cast<size_t>(i)];
        if (c == 0.0)
            continue;
        const int power = n - i;
        if (!s.isEmpty())
            s += c < 0 ? QStringLiteral(" - ") : QStringLiteral(" + ");
        else if (c < 0)
            s += QLatin1Char('-');
        const double a = std::abs(c);
        const bool showCoefficient = power == 0 || std::abs(a - 1.0) > 1e-12;
        if (showCoefficient)
            s += QString::number(a, 'g', 6);
        if (power >= 1)
            s += (showCoefficient ? QStringLiteral("·") : QString()) + var;
        if (power >= 2)
            s += QStringLiteral("^%1").arg(power);
    }
    return s.isEmpty() ? QStringLiteral("0") : s;
}

QString tfText(const TransferFunction &g)
{
    const QChar var = g.isDiscrete() ? QLatin1Char('z') : QLatin1Char('s');
    return QStringLiteral("(%1) / (%2)").arg(polyText(g.numerator(), var), polyText(g.denominator(), var));
}

QString complexText(const std::vector<std::complex<double>> &v)
{
    QStringList parts;
    for (const auto &c : v) {
        if (std::abs(c.imag()) < 1e-9 * std::max(1.0, std::abs(c.real())))
            parts << fmt(c.real(), 6);
        else
            parts << QStringLiteral("%1 %2 %3i").arg(fmt(c.real(), 6), c.imag() < 0 ? "-" : "+", fmt(std::abs(c.imag()), 6));
    }
    return parts.isEmpty() ? QStringLiteral("none") : parts.join(QStringLiteral(", "));
}

QString metricsText(const StepMetrics &m)
{
    return QStringLiteral("rise %1 ms, peak %2 ms, overshoot %3 %, settling (2 %) %4 ms, final %5")
        .arg(fmt(m.riseTime_s * 1e3), fmt(m.peakTime_s * 1e3), fmt(m.overshoot_pct, 3), fmt(m.settlingTime_s * 1e3),
             fmt(m.steadyState, 5));
}

} // namespace

QJsonObject ControllerDesignReport::toJson(const ControllerDesignResult &r)
{
    const ContinuousDesign &c = r.continuous;
    const DiscreteDesign &d = r.discrete;
    QJsonObject json;
    json["config"] = QJsonObject{{"kp", r.config.kp},
                                 {"ki", r.config.ki},
                                 {"kp_dis", r.config.kpDis},
                                 {"kd_dis", r.config.kdDis},
                                 {"include_actuator", r.config.includeActuator},
                                 {"reference_hz", r.options.reference_Hz},
                                 {"delay_included", r.options.includeDelay},
                                 {"response_delay_s", r.config.responseDelay_s}};
    json["plant"] = tf(c.plant);
    QJsonObject open = tf(c.loopGain);
    open["note"] = QStringLiteral("loop gain C(s)G(s)");
    json["open_loop"] = open;
    QJsonObject closed = tf(c.closedLoop);
    closed["poles"] = complexList(c.poles);
    closed["zeros"] = complexList(c.zeros);
    closed["stable"] = c.stable;
    json["closed_loop"] = closed;
    json["step"] = metrics(c.closedLoopMetrics);
    json["open_loop_step"] = metrics(c.openLoopMetrics);
    json["saturated_step"] = metrics(c.saturatedMetrics);
    json["routh_region"] = QJsonObject{{"conditions", halfPlanes(c.region)},
                                       {"kp_min", number(c.regionEdges.g1Min)},
                                       {"ki_min", number(c.regionEdges.g2Min)},
                                       {"ki_max_at_kp0", number(c.regionEdges.g2MaxAtG1Zero)},
                                       {"ki_max_slope", number(c.regionEdges.g2MaxSlope)}};

    QJsonObject disc{{"ts_s", d.ts_s},
                     {"delay_s", d.delay_s},
                     {"plant_num", coefficients(d.plant.numerator())},
                     {"plant_den", coefficients(d.plant.denominator())},
                     {"controller_num", coefficients(d.controller.numerator())},
                     {"controller_den", coefficients(d.controller.denominator())},
                     {"closed_loop_num", coefficients(d.closedLoop.numerator())},
                     {"closed_loop_den", coefficients(d.closedLoop.denominator())},
                     {"poles", complexList(d.poles)},
                     {"zeros", complexList(d.zeros)},
                     {"stable", d.stable},
                     {"step", metrics(d.linearMetrics)},
                     {"simulated_step", metrics(d.simulatedMetrics)}};
    json["discrete"] = disc;
    json["jury_region"] = QJsonObject{{"plant_num", coefficients(d.firstOrderPlant.numerator())},
                                      {"plant_den", coefficients(d.firstOrderPlant.denominator())},
                                      {"conditions", halfPlanes(d.firstOrderRegion)},
                                      {"kp_min", number(d.firstOrderEdges.g1Min)},
                                      {"kp_max", number(d.firstOrderEdges.g1Max)},
                                      {"kd_min", number(d.firstOrderEdges.g2Min)},
                                      {"kd_max_at_kp0", number(d.firstOrderEdges.g2MaxAtG1Zero)},
                                      {"kd_max_slope", number(d.firstOrderEdges.g2MaxSlope)}};
    return json;
}

QJsonObject ControllerDesignReport::fitToJson(const StepFit &fit, const TimeSeries &data, double inputStep)
{
    QJsonObject o;
    if (!fit.model)
        return QJsonObject{{"error", fit.error}};
    const FopdtModel &m = *fit.model;
    o["gain"] = number(m.gain);
    o["tau_s"] = number(m.tau_s);
    o["delay_s"] = number(m.delay_s);
    o["offset"] = number(m.offset);
    o["rmse"] = number(m.rmse);
    o["r2"] = number(m.r2);
    o["samples"] = static_cast<int>(data.size());
    o["input_step"] = inputStep;
    o["warnings"] = QJsonArray::fromStringList(fit.warnings);
    const StepFit rule = StepIdentification::fitSixtyThreePercent(data, inputStep);
    if (rule.model)
        o["rule_63pct"] = QJsonObject{{"gain", number(rule.model->gain)},
                                      {"tau_s", number(rule.model->tau_s)},
                                      {"rmse", number(rule.model->rmse)}};
    return o;
}

QString ControllerDesignReport::toText(const ControllerDesignResult &r)
{
    QString s;
    QTextStream o(&s);
    const ContinuousDesign &c = r.continuous;
    const DiscreteDesign &d = r.discrete;
    o << "Wheel speed loop (thesis ch. 3), duty steps -> Hall frequency (Hz)\n\n";
    o << "Plant G(s)            = " << tfText(c.plant) << "\n";
    o << "PI                    Kp = " << r.config.kp << ", Ki = " << r.config.ki << "\n";
    o << "Loop gain C(s)G(s)    = " << tfText(c.loopGain) << "\n";
    o << "Closed loop H(s)      = " << tfText(c.closedLoop) << "\n";
    o << "  poles               " << complexText(c.poles) << "\n";
    o << "  zeros               " << complexText(c.zeros) << "\n";
    o << "  stable (Routh)      " << (c.stable ? "yes" : "no") << "\n";
    if (!c.region.empty())
        o << "  Routh region        " << fmt(c.regionEdges.g2Min) << " < Ki < " << fmt(c.regionEdges.g2MaxAtG1Zero, 6)
          << " + " << fmt(c.regionEdges.g2MaxSlope, 6) << "*Kp\n";
    o << "Step " << r.options.reference_Hz << " Hz, open loop:     " << metricsText(c.openLoopMetrics) << "\n";
    o << "Step, closed loop (linear):   " << metricsText(c.closedLoopMetrics) << "\n";
    o << "Step, closed loop, PWM clamp" << (r.options.includeDelay ? " + delay" : "") << ": "
      << metricsText(c.saturatedMetrics) << "\n\n";
    o << "Digital loop, Ts = " << d.ts_s * 1e3 << " ms" << (d.delay_s > 0 ? QStringLiteral(", delay %1 ms").arg(d.delay_s * 1e3) : QString()) << "\n";
    o << "Plant G(z) (exact ZOH) = " << tfText(d.plant) << "\n";
    o << "First-order G(z)       = " << tfText(d.firstOrderPlant) << "\n";
    o << "Incremental PD        Kp_dis = " << r.config.kpDis << ", Kd_dis = " << r.config.kdDis << "\n";
    o << "C(z)                  = " << tfText(d.controller) << "\n";
    o << "Closed loop H(z)      = " << tfText(d.closedLoop) << "\n";
    o << "  poles               " << complexText(d.poles) << "\n";
    o << "  stable (Jury)       " << (d.stable ? "yes" : "no") << "\n";
    if (!d.firstOrderRegion.empty())
        o << "  Jury region (first-order plant): Kp_dis > " << fmt(d.firstOrderEdges.g1Min) << ", "
          << fmt(d.firstOrderEdges.g2Min) << " < Kd_dis < " << fmt(d.firstOrderEdges.g2MaxAtG1Zero) << " + ("
          << fmt(d.firstOrderEdges.g2MaxSlope) << ")*Kp_dis\n";
    o << "Step, H(z):                   " << metricsText(d.linearMetrics) << "\n";
    o << "Step, simulated firmware loop: " << metricsText(d.simulatedMetrics) << "\n";
    return s;
}

QString ControllerDesignReport::fitToText(const StepFit &fit, const TimeSeries &data, double inputStep)
{
    QString s;
    QTextStream o(&s);
    o << "\nIdentified from " << data.size() << " samples (input step " << inputStep << "):\n";
    if (!fit.model) {
        o << "  no model: " << fit.error << "\n";
        return s;
    }
    const FopdtModel &m = *fit.model;
    o << "  least squares  K = " << fmt(m.gain, 5) << ", tau = " << fmt(m.tau_s * 1e3, 5) << " ms, delay = "
      << fmt(m.delay_s * 1e3, 4) << " ms, rmse = " << fmt(m.rmse, 4) << ", R^2 = " << fmt(m.r2, 5) << "\n";
    const StepFit rule = StepIdentification::fitSixtyThreePercent(data, inputStep);
    if (rule.model)
        o << "  63 % rule      K = " << fmt(rule.model->gain, 5) << ", tau = " << fmt(rule.model->tau_s * 1e3, 5)
          << " ms (no delay), rmse = " << fmt(rule.model->rmse, 4) << "\n";
    for (const auto &w : fit.warnings)
        o << "  warning: " << w << "\n";
    return s;
}

} // namespace ssl::lti
