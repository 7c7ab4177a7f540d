#include "sim/CameraSplitDetector.h"

#include "core/Angle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ssl::sim {

namespace {
constexpr double kMaxKnob_s = 10.0;
constexpr double kMaxRate_hz = 1000.0;
} // namespace

bool CameraSplitDetector::validate(const DetectionNoise &noise, const VisionRealism &r, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (r.cameras != 1 && r.cameras != 2 && r.cameras != 4)
        return fail(QStringLiteral("vision cameras must be 1, 2 or 4, not %1").arg(r.cameras));
    if (!(noise.position_m >= 0.0) || !(noise.orientation_rad >= 0.0))
        return fail(QStringLiteral("vision noise must be ≥ 0"));
    if (!(noise.missProbability >= 0.0 && noise.missProbability <= 1.0))
        return fail(QStringLiteral("vision miss probability must be in [0, 1]"));
    if (!(r.edgeMissProbability >= 0.0 && r.edgeMissProbability <= 1.0))
        return fail(QStringLiteral("vision edge miss probability must be in [0, 1]"));
    if (!(noise.latency_s >= 0.0 && noise.latency_s <= kMaxKnob_s) || !(r.jitter_s >= 0.0 && r.jitter_s <= kMaxKnob_s))
        return fail(QStringLiteral("vision latency and jitter must be in [0, 10] s"));
    if (!(r.overlap_m >= 0.0) || !(r.edgeWidth_m >= 0.0))
        return fail(QStringLiteral("camera overlap and edge width must be ≥ 0"));
    if (!(r.falseBallRate_hz >= 0.0 && r.falseBallRate_hz <= kMaxRate_hz))
        return fail(QStringLiteral("false ball rate must be in [0, 1000] per second"));
    for (double s : r.cameraNoise_m)
        if (!(s >= 0.0))
            return fail(QStringLiteral("per-camera noise must be ≥ 0"));
    return true;
}

CameraSplitDetector::CameraSplitDetector(const FieldGeometry &field, const DetectionNoise &noise,
                                         const VisionRealism &realism, std::uint64_t seed)
    : m_field(field)
    , m_rng(seed)
{
    setNoise(noise, realism);
}

void CameraSplitDetector::setNoise(const DetectionNoise &noise, const VisionRealism &realism)
{
    QString why;
    if (!validate(noise, realism, &why))
        throw std::invalid_argument(why.toStdString());
    m_noise = noise;
    m_realism = realism;
    const double wx = m_field.wallX(), wy = m_field.wallY(), o = realism.overlap_m;
    std::vector<View> views;
    if (realism.cameras == 1) {
        views.push_back({{-wx, -wy}, {wx, wy}});
    } else if (realism.cameras == 2) {
        views.push_back({{-wx, -wy}, {o, wy}});
        views.push_back({{-o, -wy}, {wx, wy}});
    } else {
        for (int sy : {-1, 1})
            for (int sx : {-1, 1})
                views.push_back({{sx < 0 ? -wx : -o, sy < 0 ? -wy : -o}, {sx < 0 ? o : wx, sy < 0 ? o : wy}});
    }
    if (views.size() != m_views.size()) {
        m_frameNumbers.assign(views.size(), 0);
        m_lastSent.assign(views.size(), -1e300);
    }
    m_views = std::move(views);
}

double CameraSplitDetector::noiseOf(int camera) const
{
    const auto c = static_cast<size_t>(camera);
    return c < m_realism.cameraNoise_m.size() ? m_realism.cameraNoise_m[c] : m_noise.position_m;
}

bool CameraSplitDetector::sees(int camera, const Eigen::Vector2d &p) const
{
    const View &v = view(camera);
    return p.x() >= v.min_m.x() && p.x() <= v.max_m.x() && p.y() >= v.min_m.y() && p.y() <= v.max_m.y();
}

bool CameraSplitDetector::nearEdge(int camera, const Eigen::Vector2d &p) const
{
    const View &v = view(camera);
    const double d = std::min({p.x() - v.min_m.x(), v.max_m.x() - p.x(), p.y() - v.min_m.y(), v.max_m.y() - p.y()});
    return d < m_realism.edgeWidth_m;
}

std::vector<DetectionFrame> CameraSplitDetector::detect(const WorldTruth &truth)
{
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<DetectionFrame> frames;
    for (int c = 0; c < cameraCount(); ++c) {
        const auto ci = static_cast<size_t>(c);
        DetectionFrame f;
        f.cameraId = c;
        f.frameNumber = m_frameNumbers[ci]++;
        f.captureTime_s = truth.time_s;
        const double jitter = m_realism.jitter_s * (2.0 * unit(m_rng) - 1.0);
        f.sentTime_s = std::max(truth.time_s + std::max(0.0, m_noise.latency_s + jitter), m_lastSent[ci]);
        m_lastSent[ci] = f.sentTime_s;
        const double sigma = noiseOf(c);
        // Every number is drawn whether or not the object is seen, so one
        // object's misses do not change the noise the others get.
        auto missed = [&](const Eigen::Vector2d &p) {
            const double u = unit(m_rng), e = unit(m_rng);
            return u < m_noise.missProbability || (nearEdge(c, p) && e < m_realism.edgeMissProbability);
        };
        for (const RobotTruth &r : truth.robots) {
            const bool miss = missed(r.position_m);
            const double nx = gauss(m_rng), ny = gauss(m_rng), na = gauss(m_rng);
            if (miss || !sees(c, r.position_m))
                continue;
            RobotDetection d;
            d.robot = r.robot;
            d.position_m = r.position_m + sigma * Eigen::Vector2d(nx, ny);
            d.orientation_rad = wrapAngle(r.orientation_rad + m_noise.orientation_rad * na);
            d.height_m = r.height_m;
            f.robots.push_back(d);
        }
        if (truth.ball) {
            const Eigen::Vector2d p = truth.ball->position_m.head<2>();
            const bool miss = missed(p);
            const double nx = gauss(m_rng), ny = gauss(m_rng);
            if (!miss && sees(c, p)) {
                BallDetection b;
                b.position_m = p + sigma * Eigen::Vector2d(nx, ny);
                b.height_m = truth.ball->position_m.z();
                f.balls.push_back(b);
            }
        }
        // False balls: a Poisson process per camera, one frame's share of it.
        if (m_realism.falseBallRate_hz > 0.0 && m_previousCapture_s) {
            const double dt = std::max(0.0, truth.time_s - *m_previousCapture_s);
            std::poisson_distribution<int> count(m_realism.falseBallRate_hz * dt);
            const int n = count(m_rng);
            const View &v = view(c);
            for (int k = 0; k < n; ++k) {
                BallDetection b;
                b.position_m = {v.min_m.x() + unit(m_rng) * (v.max_m.x() - v.min_m.x()),
                                v.min_m.y() + unit(m_rng) * (v.max_m.y() - v.min_m.y())};
                b.height_m = 0.0;
                b.confidence = 0.5;
                f.balls.push_back(b);
            }
        }
        frames.push_back(std::move(f));
    }
    m_previousCapture_s = truth.time_s;
    return frames;
}

} // namespace ssl::sim
