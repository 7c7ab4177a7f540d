#pragma once

#include "lti/Polynomial.h"

#include <complex>
#include <vector>

namespace ssl::lti {

enum class Domain { Continuous, Discrete };

// A rational SISO transfer function N/D in s (continuous) or z (discrete,
// with its sample time). Operations between the two domains, or between
// discrete functions of different sample times, throw std::invalid_argument.
class TransferFunction
{
public:
    TransferFunction() = default; // 0 / 1 in s
    static TransferFunction continuous(Polynomial num, Polynomial den);
    static TransferFunction discrete(Polynomial num, Polynomial den, double ts_s);
    // First-order lag K / (τ s + 1).
    static TransferFunction firstOrderLag(double gain, double tau_s);

    const Polynomial &numerator() const { return m_num; }
    const Polynomial &denominator() const { return m_den; }
    Domain domain() const { return m_domain; }
    bool isDiscrete() const { return m_domain == Domain::Discrete; }
    double sampleTime() const { return m_ts; } // 0 for continuous

    std::complex<double> operator()(std::complex<double> x) const;
    // G(0) in s, G(1) in z. Infinite for a pole at that point.
    double dcGain() const;
    std::vector<std::complex<double>> poles() const { return m_den.roots(); }
    std::vector<std::complex<double>> zeros() const { return m_num.roots(); }
    bool isProper() const { return m_num.degree() <= m_den.degree(); }
    bool isStrictlyProper() const { return m_num.degree() < m_den.degree(); }

    TransferFunction operator*(const TransferFunction &o) const; // series
    TransferFunction operator+(const TransferFunction &o) const; // parallel
    TransferFunction operator*(double k) const;
    // This function in the forward path, `sensor` in the return path:
    // G / (1 + G·H) for negative feedback (sign = −1), G / (1 − G·H) for positive.
    TransferFunction feedback(const TransferFunction &sensor, int sign = -1) const;
    TransferFunction feedback() const; // unity negative feedback

    // Denominator scaled to a leading coefficient of one.
    TransferFunction normalized() const;

private:
    TransferFunction(Polynomial num, Polynomial den, Domain domain, double ts);
    TransferFunction sameKind(Polynomial num, Polynomial den) const;
    void requireCompatible(const TransferFunction &o) const;

    Polynomial m_num;
    Polynomial m_den = Polynomial::constant(1.0);
    Domain m_domain = Domain::Continuous;
    double m_ts = 0.0;
};

} // namespace ssl::lti
