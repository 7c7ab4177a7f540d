#pragma once

#include "lti/TransferFunction.h"

#include <array>
#include <string>

namespace ssl::lti {

// A controller whose transfer function is linear in two gains:
//   C(x) = (g₁·N₁(x) + g₂·N₂(x)) / D(x).
// Both of the thesis's controllers have this shape, which makes the
// closed-loop characteristic polynomial affine in the gains (see
// AffineCharacteristic) and a 2-D stability sweep cheap.
struct GainParametrizedController
{
    std::string name;
    std::array<std::string, 2> gainNames;
    Domain domain = Domain::Continuous;
    double ts_s = 0.0;
    std::array<Polynomial, 2> numeratorPerGain;
    Polynomial denominator;

    TransferFunction transferFunction(double g1, double g2) const;

    // Continuous PI, C(s) = Kp + Ki/s = (Kp·s + Ki)/s (thesis eq. 3.11).
    static GainParametrizedController continuousPi();
    // The firmware's incremental PD (thesis eqs. 3.40–3.45):
    //   C(z) = C₁(z)·C₂(z) = (Kp_dis + Kd_dis (z−1)/(Ts z)) · z/(z−1)
    //        = (Kp_dis·z + Kd_dis (z−1)/Ts) / (z − 1).
    // It is a discrete PI with Kp = Kd_dis/Ts and Ki = Kp_dis/Ts.
    static GainParametrizedController incrementalPd(double ts_s);
};

// Characteristic polynomial P(g₁, g₂) = P₀ + g₁·P₁ + g₂·P₂ of a unity
// negative-feedback loop around plant N/D: P = D_c·D + (g₁N₁ + g₂N₂)·N.
struct AffineCharacteristic
{
    Domain domain = Domain::Continuous;
    Polynomial base;
    std::array<Polynomial, 2> perGain;

    static AffineCharacteristic ofLoop(const GainParametrizedController &controller,
                                       const TransferFunction &plant);
    Polynomial at(double g1, double g2) const;
    int degree() const;
};

} // namespace ssl::lti
