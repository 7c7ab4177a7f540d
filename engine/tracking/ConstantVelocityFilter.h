#pragma once

#include "core/Angle.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>

namespace ssl::tracking {

// A fixed-size Kalman filter for N measured coordinates moving at constant
// velocity under white acceleration noise: state (p₁…p_N, v₁…v_N). The robot
// filter is N = 3 (x, y, θ), the ball filter N = 2 (x, y). Coordinates marked
// as angles have their innovations wrapped to (−π, π] and stay wrapped.
// All matrices are fixed-size Eigen: no allocation per update.
template <int N>
class ConstantVelocityFilter
{
public:
    using State = Eigen::Matrix<double, 2 * N, 1>;
    using Covariance = Eigen::Matrix<double, 2 * N, 2 * N>;
    using Measurement = Eigen::Matrix<double, N, 1>;

    // accelerationNoise[i]: spectral density q of coordinate i [unit²/s³];
    // measurementNoise[i]: 1σ of a measurement of coordinate i.
    ConstantVelocityFilter(const Measurement &accelerationNoise, const Measurement &measurementNoise,
                           std::array<bool, N> isAngle = {})
        : m_q(accelerationNoise)
        , m_isAngle(isAngle)
    {
        m_r.setZero();
        for (int i = 0; i < N; ++i)
            m_r(i, i) = measurementNoise[i] * measurementNoise[i];
    }

    // Starts at a measurement, at rest, with a wide velocity uncertainty.
    void initialise(const Measurement &z, double time_s, double velocityStd)
    {
        m_x.setZero();
        m_x.template head<N>() = z;
        m_p.setZero();
        for (int i = 0; i < N; ++i) {
            m_p(i, i) = m_r(i, i);
            m_p(N + i, N + i) = velocityStd * velocityStd;
        }
        m_time = time_s;
    }

    // Moves the estimate forward to time_s (never backward).
    void predict(double time_s)
    {
        const double dt = time_s - m_time;
        if (dt <= 0.0)
            return;
        m_x.template head<N>() += dt * m_x.template tail<N>();
        wrap(m_x);
        // P ← F P Fᵀ + Q with F = [I dt·I; 0 I], per-coordinate blocks.
        Covariance f = Covariance::Identity();
        f.template topRightCorner<N, N>().diagonal().setConstant(dt);
        m_p = f * m_p * f.transpose();
        const double dt2 = dt * dt;
        for (int i = 0; i < N; ++i) {
            m_p(i, i) += m_q[i] * dt2 * dt / 3.0;
            m_p(i, N + i) += m_q[i] * dt2 / 2.0;
            m_p(N + i, i) += m_q[i] * dt2 / 2.0;
            m_p(N + i, N + i) += m_q[i] * dt;
        }
        m_time = time_s;
    }

    // The measurement's innovation (wrapped), before update().
    Measurement innovation(const Measurement &z) const
    {
        Measurement y = z - m_x.template head<N>();
        for (int i = 0; i < N; ++i)
            if (m_isAngle[static_cast<size_t>(i)])
                y[i] = wrapAngle(y[i]);
        return y;
    }

    void update(const Measurement &z)
    {
        const Measurement y = innovation(z);
        const Eigen::Matrix<double, N, N> s = m_p.template topLeftCorner<N, N>() + m_r;
        const Eigen::Matrix<double, 2 * N, N> k = m_p.template leftCols<N>() * s.inverse();
        m_x += k * y;
        wrap(m_x);
        // Joseph-free form is fine here: H picks coordinates, P stays symmetric enough;
        // symmetrise to keep rounding from accumulating.
        m_p -= k * m_p.template topRows<N>();
        m_p = 0.5 * (m_p + m_p.transpose()).eval();
    }

    // State extrapolated to time_s without changing the filter.
    State predictedState(double time_s) const
    {
        State x = m_x;
        const double dt = time_s - m_time;
        if (dt > 0.0) {
            x.template head<N>() += dt * x.template tail<N>();
            wrap(x);
        }
        return x;
    }

    const State &state() const { return m_x; }
    const Covariance &covariance() const { return m_p; }
    double time() const { return m_time; }

    static double wrapAngle(double a) { return ssl::wrapAngle(a); }

private:
    void wrap(State &x) const
    {
        for (int i = 0; i < N; ++i)
            if (m_isAngle[static_cast<size_t>(i)])
                x[i] = wrapAngle(x[i]);
    }

    Measurement m_q;
    Eigen::Matrix<double, N, N> m_r;
    std::array<bool, N> m_isAngle;
    State m_x = State::Zero();
    Covariance m_p = Covariance::Identity();
    double m_time = 0.0;
};

} // namespace ssl::tracking
