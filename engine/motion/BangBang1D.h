#pragma once

#include <array>

namespace ssl::motion {

// A time-optimal 1-D move from (x0, v0) to rest at a target under
// |v| ≤ vMax, speeding up at most at aAcc and slowing down at most at aDec
// (bang-bang: at most four constant-acceleration phases). Handles any start:
// at rest, moving towards the target (triangle or trapezoid), moving away
// (brake to rest, then come back), too fast to stop in time (brake through
// the target, then come back) and faster than vMax (brake down to vMax).
// Position, velocity and acceleration at any t in closed form; for t past
// the end the profile rests on the target.
class BangBang1D
{
public:
    BangBang1D() = default; // at rest at 0
    BangBang1D(double x0, double v0, double target, double vMax, double aAcc, double aDec);

    // Just the duration of that move (no profile kept; for searches).
    static double duration(double x0, double v0, double target, double vMax, double aAcc, double aDec);

    double position(double t_s) const;
    double velocity(double t_s) const;
    double acceleration(double t_s) const;
    double totalTime() const { return m_total_s; }
    double target() const { return m_target; }
    int phaseCount() const { return m_count; }
    // Smallest and largest position over the whole profile (t ≥ 0).
    void range(double &lo, double &hi) const;

private:
    struct Phase
    {
        double duration_s;
        double acceleration; // signed, in the target's coordinates
    };
    using Phases = std::array<Phase, 4>;
    // The phases of the move (accelerations signed); returns their number.
    static int phases(double distance, double v0, double vMax, double aAcc, double aDec, Phases &out);

    struct Segment
    {
        double t0_s, x0, v0, a;
    };
    int find(double t_s) const;

    std::array<Segment, 4> m_segments{};
    int m_count = 0;
    double m_total_s = 0.0;
    double m_target = 0.0;
};

} // namespace ssl::motion
