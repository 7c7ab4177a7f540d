#include "lti/TransferFunction.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ssl::lti {

TransferFunction::TransferFunction(Polynomial num, Polynomial den, Domain domain, double ts)
    : m_num(std::move(num))
    , m_den(std::move(den))
    , m_domain(domain)
    , m_ts(ts)
{
    if (m_den.isZero())
        throw std::invalid_argument("transfer function denominator is zero");
}

TransferFunction TransferFunction::continuous(Polynomial num, Polynomial den)
{
    return TransferFunction(std::move(num), std::move(den), Domain::Continuous, 0.0);
}

TransferFunction TransferFunction::discrete(Polynomial num, Polynomial den, double ts_s)
{
    if (!(ts_s > 0.0) || !std::isfinite(ts_s))
        throw std::invalid_argument("discrete transfer function needs a positive sample time");
    return TransferFunction(std::move(num), std::move(den), Domain::Discrete, ts_s);
}

TransferFunction TransferFunction::firstOrderLag(double gain, double tau_s)
{
    return continuous(Polynomial::constant(gain), Polynomial::fromDescending({tau_s, 1.0}));
}

std::complex<double> TransferFunction::operator()(std::complex<double> x) const
{
    return m_num(x) / m_den(x);
}

double TransferFunction::dcGain() const
{
    const double at = isDiscrete() ? 1.0 : 0.0;
    const double den = m_den(at);
    const double num = m_num(at);
    if (den == 0.0)
        return num == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                          : std::copysign(std::numeric_limits<double>::infinity(), num);
    return num / den;
}

TransferFunction TransferFunction::operator*(const TransferFunction &o) const
{
    requireCompatible(o);
    return sameKind(m_num * o.m_num, m_den * o.m_den);
}

TransferFunction TransferFunction::operator+(const TransferFunction &o) const
{
    requireCompatible(o);
    return sameKind(m_num * o.m_den + o.m_num * m_den, m_den * o.m_den);
}

TransferFunction TransferFunction::operator*(double k) const
{
    return sameKind(m_num * k, m_den);
}

TransferFunction TransferFunction::feedback(const TransferFunction &sensor, int sign) const
{
    requireCompatible(sensor);
    // G/(1 ∓ GH) = Ng·Dh / (Dg·Dh ∓ Ng·Nh)
    const Polynomial loop = m_num * sensor.m_num;
    const Polynomial den = sign < 0 ? m_den * sensor.m_den + loop : m_den * sensor.m_den - loop;
    return sameKind(m_num * sensor.m_den, den);
}

TransferFunction TransferFunction::feedback() const
{
    return feedback(sameKind(Polynomial::constant(1.0), Polynomial::constant(1.0)));
}

TransferFunction TransferFunction::normalized() const
{
    const double lead = m_den.leading();
    return sameKind(m_num * (1.0 / lead), m_den * (1.0 / lead));
}

TransferFunction TransferFunction::sameKind(Polynomial num, Polynomial den) const
{
    return TransferFunction(std::move(num), std::move(den), m_domain, m_ts);
}

void TransferFunction::requireCompatible(const TransferFunction &o) const
{
    if (m_domain != o.m_domain)
        throw std::invalid_argument("cannot combine a continuous and a discrete transfer function");
    if (isDiscrete() && std::abs(m_ts - o.m_ts) > 1e-12 * std::max(m_ts, o.m_ts))
        throw std::invalid_argument("cannot combine discrete transfer functions of different sample times");
}

} // namespace ssl::lti
