#include "ControlCommand.h"

#include "lti/ControllerDesign.h"
#include "lti/ControllerDesignReport.h"
#include "lti/StepCsv.h"
#include "lti/StepIdentification.h"
#include "lti/WheelMotorConfigFile.h"

#include <QCommandLineParser>
#include <QJsonDocument>

#include <cmath>

namespace ssl::app {

using namespace ssl::lti;

namespace {

bool parseNumber(const QCommandLineParser &p, const QString &option, double &value, QTextStream &err)
{
    if (!p.isSet(option))
        return true;
    bool ok = false;
    const double v = p.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        err << "ssl-station control: --" << option << " needs a number, got \"" << p.value(option) << "\"\n";
        return false;
    }
    value = v;
    return true;
}

} // namespace

int ControlCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Analyse the speed controller of one robot wheel (thesis ch. 3): the continuous PI loop,\n"
                       "the firmware's incremental PD loop at Ts, step responses, poles, and stability regions;\n"
                       "optionally identify the plant from a measured step response (CSV: time_s,value)."));
    p.addHelpOption();
    p.addOptions({
        {"config", "Wheel motor configuration (default: the thesis's motor, built in).", "FILE"},
        {"kp", "Continuous PI proportional gain (overrides the file).", "X"},
        {"ki", "Continuous PI integral gain (overrides the file).", "Y"},
        {"kp-dis", "Firmware incremental PD Kp_dis (overrides the file).", "X"},
        {"kd-dis", "Firmware incremental PD Kd_dis (overrides the file).", "Y"},
        {"csv", "Measured step response to fit (time in s, or a t_ms header; Hall frequency).", "STEP.csv"},
        {"input-step", "Duty step that produced the CSV (default: the PWM range, as in Fig. 3.6).", "DUTY"},
        {"reference", "Speed step for the closed-loop responses, Hz (default 200).", "HZ"},
        {"horizon", "Length of the simulated responses, s (default 0.3).", "S"},
        {"with-delay", "Include the configured response delay in the simulations and the discrete model."},
        {"json", "Print one JSON object instead of text."},
    });
    if (!p.parse(args)) {
        err << "ssl-station control: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    if (!p.positionalArguments().isEmpty()) {
        err << "ssl-station control: unexpected argument \"" << p.positionalArguments().first() << "\"\n";
        return 2;
    }

    const QString configPath = p.isSet("config") ? p.value("config") : WheelMotorConfigFile::defaultPath();
    const WheelMotorConfigLoad load = WheelMotorConfigFile::load(configPath);
    if (!load.config) {
        err << "ssl-station control: " << load.error << "\n";
        return 1;
    }
    WheelMotorConfig config = *load.config;
    ControllerDesignOptions options;
    double inputStep = config.pwmSteps;
    if (!parseNumber(p, "kp", config.kp, err) || !parseNumber(p, "ki", config.ki, err) ||
        !parseNumber(p, "kp-dis", config.kpDis, err) || !parseNumber(p, "kd-dis", config.kdDis, err) ||
        !parseNumber(p, "reference", options.reference_Hz, err) || !parseNumber(p, "horizon", options.horizon_s, err) ||
        !parseNumber(p, "input-step", inputStep, err))
        return 2;
    if (!(options.horizon_s > 0.0) || options.horizon_s > 100.0) {
        err << "ssl-station control: --horizon must be in (0, 100] s\n";
        return 2;
    }
    if (options.reference_Hz == 0.0) {
        err << "ssl-station control: --reference must not be zero\n";
        return 2;
    }
    options.includeDelay = p.isSet("with-delay");

    std::optional<TimeSeries> measured;
    StepFit fit;
    if (p.isSet("csv")) {
        const StepCsvRead read = StepCsv::read(p.value("csv"));
        if (!read.series) {
            err << "ssl-station control: " << read.error << "\n";
            return 1;
        }
        measured = read.series;
        fit = StepIdentification::fitLeastSquares(*measured, inputStep);
        if (!fit.model) {
            err << "ssl-station control: " << p.value("csv") << ": cannot fit a model: " << fit.error << "\n";
            return 1;
        }
    }

    const ControllerDesignResult result = ControllerDesign::analyse(config, options);
    if (p.isSet("json")) {
        QJsonObject json = ControllerDesignReport::toJson(result);
        if (fit.model)
            json.insert("fit", ControllerDesignReport::fitToJson(fit, *measured, inputStep));
        out << QJsonDocument(json).toJson(QJsonDocument::Indented);
    } else {
        out << ControllerDesignReport::toText(result);
        if (fit.model)
            out << ControllerDesignReport::fitToText(fit, *measured, inputStep);
    }
    return 0;
}

} // namespace ssl::app
