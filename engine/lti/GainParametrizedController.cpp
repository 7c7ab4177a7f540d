#include "lti/GainParametrizedController.h"

#include <algorithm>
#include <stdexcept>

namespace ssl::lti {

TransferFunction GainParametrizedController::transferFunction(double g1, double g2) const
{
    const Polynomial num = numeratorPerGain[0] * g1 + numeratorPerGain[1] * g2;
    return domain == Domain::Discrete ? TransferFunction::discrete(num, denominator, ts_s)
                                      : TransferFunction::continuous(num, denominator);
}

GainParametrizedController GainParametrizedController::continuousPi()
{
    GainParametrizedController c;
    c.name = "PI";
    c.gainNames = {"Kp", "Ki"};
    c.domain = Domain::Continuous;
    c.numeratorPerGain = {Polynomial::monomial(1), Polynomial::constant(1.0)};
    c.denominator = Polynomial::monomial(1);
    return c;
}

GainParametrizedController GainParametrizedController::incrementalPd(double ts_s)
{
    if (!(ts_s > 0.0))
        throw std::invalid_argument("incremental PD needs a positive sample time");
    GainParametrizedController c;
    c.name = "incremental PD";
    c.gainNames = {"Kp_dis", "Kd_dis"};
    c.domain = Domain::Discrete;
    c.ts_s = ts_s;
    c.numeratorPerGain = {Polynomial::monomial(1), Polynomial::fromDescending({1.0 / ts_s, -1.0 / ts_s})};
    c.denominator = Polynomial::fromDescending({1.0, -1.0});
    return c;
}

AffineCharacteristic AffineCharacteristic::ofLoop(const GainParametrizedController &controller,
                                                  const TransferFunction &plant)
{
    if ((controller.domain == Domain::Discrete) != plant.isDiscrete())
        throw std::invalid_argument("controller and plant must be in the same domain");
    AffineCharacteristic a;
    a.domain = controller.domain;
    a.base = controller.denominator * plant.denominator();
    a.perGain = {controller.numeratorPerGain[0] * plant.numerator(),
                 controller.numeratorPerGain[1] * plant.numerator()};
    return a;
}

Polynomial AffineCharacteristic::at(double g1, double g2) const
{
    return base + perGain[0] * g1 + perGain[1] * g2;
}

int AffineCharacteristic::degree() const
{
    return std::max({base.degree(), perGain[0].degree(), perGain[1].degree()});
}

} // namespace ssl::lti
