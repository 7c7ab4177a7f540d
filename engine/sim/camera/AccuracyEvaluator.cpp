#include "sim/camera/AccuracyEvaluator.h"

#include "core/Angle.h"
#include <algorithm>
#include <cmath>

namespace ssl::sim {

bool AccuracyEvaluator::counted(const ObjectTruth &t) const
{
    if (t.occluded)
        return false;
    const double m = m_options.margin_px;
    if (m_options.width_px <= 0)
        return true;
    return t.pixel.x() >= m && t.pixel.y() >= m && t.pixel.x() <= m_options.width_px - 1 - m &&
           t.pixel.y() <= m_options.height_px - 1 - m;
}

void AccuracyEvaluator::add(const DetectionFrame &d, const std::vector<ObjectTruth> &truth)
{
    ++m_counts.frames;
    for (const ObjectTruth &t : truth) {
        if (!counted(t))
            continue;
        if (t.kind == ObjectTruth::Kind::Robot) {
            ++m_counts.robotFrames;
            const RobotDetection *best = nullptr;
            double bestDist = m_options.matchDistance_m;
            for (const RobotDetection &r : d.robots) {
                const double dist = (r.position_m - t.position_m).norm();
                if (r.robot == t.robot && dist <= bestDist)
                    best = &r, bestDist = dist;
            }
            if (!best)
                continue;
            ++m_counts.robotsCorrect;
            m_robotPos_mm.push_back(1e3 * bestDist);
            const double e = wrapAngle(best->orientation_rad - t.orientation_rad);
            m_orient_deg.push_back(std::abs(e) * 180.0 / M_PI);
        } else {
            ++m_counts.ballFrames;
            double bestDist = m_options.matchDistance_m;
            bool found = false;
            for (const BallDetection &b : d.balls) {
                const double dist = (b.position_m - t.position_m).norm();
                if (dist <= bestDist)
                    bestDist = dist, found = true;
            }
            if (found) {
                ++m_counts.ballsFound;
                m_ballPos_mm.push_back(1e3 * bestDist);
            }
        }
    }
    for (const RobotDetection &r : d.robots) {
        bool near = false;
        for (const ObjectTruth &t : truth)
            near = near || (t.kind == ObjectTruth::Kind::Robot &&
                            (t.position_m - r.position_m).norm() <= m_options.phantomDistance_m);
        if (!near)
            ++m_counts.phantomRobots;
    }
    for (const BallDetection &b : d.balls) {
        bool near = false;
        for (const ObjectTruth &t : truth)
            near = near || (t.kind == ObjectTruth::Kind::Ball &&
                            (t.position_m - b.position_m).norm() <= m_options.phantomDistance_m);
        if (!near)
            ++m_counts.phantomBalls;
    }
}

double AccuracyEvaluator::quantile(std::vector<double> values, double q)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * double(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

AccuracyEvaluator::Summary AccuracyEvaluator::summary() const
{
    Summary s = m_counts;
    std::vector<double> all = m_robotPos_mm;
    all.insert(all.end(), m_ballPos_mm.begin(), m_ballPos_mm.end());
    s.positionMedian_mm = quantile(all, 0.5);
    s.positionP99_mm = quantile(all, 0.99);
    s.robotPositionMedian_mm = quantile(m_robotPos_mm, 0.5);
    s.robotPositionP99_mm = quantile(m_robotPos_mm, 0.99);
    s.ballPositionMedian_mm = quantile(m_ballPos_mm, 0.5);
    s.ballPositionP99_mm = quantile(m_ballPos_mm, 0.99);
    s.orientationMedian_deg = quantile(m_orient_deg, 0.5);
    s.orientationP99_deg = quantile(m_orient_deg, 0.99);
    s.idAccuracy = s.robotFrames ? double(s.robotsCorrect) / double(s.robotFrames) : 0.0;
    s.phantoms = s.phantomRobots + s.phantomBalls;
    return s;
}

} // namespace ssl::sim
