#pragma once

#include "lti/ControllerDesign.h"
#include "lti/StepIdentification.h"

#include <QJsonObject>
#include <QString>

namespace ssl::lti {

// The controller design as JSON (for `ssl-station control --json` and
// scripts) and as a readable report. Polynomials are written in descending
// powers; complex numbers as [re, im]; NaN (a figure that does not exist) as null.
class ControllerDesignReport
{
public:
    static QJsonObject toJson(const ControllerDesignResult &result);
    static QString toText(const ControllerDesignResult &result);
    static QJsonObject fitToJson(const StepFit &fit, const TimeSeries &data, double inputStep);
    static QString fitToText(const StepFit &fit, const TimeSeries &data, double inputStep);
};

} // namespace ssl::lti
