#include "sim/camera/SyntheticCamera.h"

#include "sim/camera/PixelFormatConverter.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ssl::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kHullPoints = 16;          // points on a robot's outline for its ROI
constexpr int kRoiMargin_px = 3;         // anti-aliasing ramp + rounding
constexpr double kBlurStep_px = 0.5;     // sub-exposure spacing of motion blur
constexpr int kMaxBlurSteps = 24;
constexpr double kBallShade = 0.22;      // sphere shading: rim this much darker than the centre
constexpr int kNoiseBanks = 3;
constexpr int kNoiseMargin_px = 32;      // random offset range into a bank
constexpr double kOccluderMinRadius = 0.025; // × image width
constexpr double kOccluderMaxRadius = 0.06;
constexpr double kOccluderDarkness = 75.0;   // grey level of an occluder (sleeve, cable)

// SplitMix64: well-mixed seeds from (seed, camera, frame, purpose).
std::uint64_t mix(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

std::uint64_t seedFor(std::uint64_t seed, int camera, std::uint64_t frame, std::uint64_t purpose)
{
    return mix(mix(mix(seed) ^ static_cast<std::uint64_t>(camera + 1)) ^ mix(frame) ^ purpose);
}

cv::Vec3f toVec(Bgr c) { return {float(c.b), float(c.g), float(c.r)}; }

// The carpets of CameraRealism::carpetVariant (BGR): the nominal green,
// then darker, bluer, yellower (olive) and a worn grey-green.
constexpr Bgr kCarpets[CameraRealism::kCarpetVariants] = {
    {45, 115, 35}, {28, 88, 22}, {72, 118, 38}, {38, 118, 72}, {72, 100, 76}};

// Value noise in [−1, 1] on a lattice `scale` apart, smoothly interpolated.
double valueNoise(const Eigen::Vector2d &p, double scale, std::uint64_t seed)
{
    const double x = p.x() / scale, y = p.y() / scale;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
    auto at = [&](std::int64_t i, std::int64_t j) {
        const std::uint64_t h = mix(mix(seed ^ static_cast<std::uint64_t>(i)) ^ static_cast<std::uint64_t>(j) * 0x9E37ull);
        return double(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    };
    auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
    const double tx = smooth(x - fx), ty = smooth(y - fy);
    const double a = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * tx;
    const double b = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * tx;
    return a + (b - a) * ty;
}
cv::Vec3f colorOf(RobotPatternColor c) { return toVec(nominalBgr(c)); }

// Coverage of a pixel by a shape whose signed distance (metres, < 0 inside)
// at the pixel centre is sd: a one-pixel linear ramp (exact for an edge
// along the pixel grid, symmetric so it does not bias centroids).
inline double ramp(double sd, double mpp) { return std::clamp(0.5 - sd / mpp, 0.0, 1.0); }

inline double boxSd(const Eigen::Vector2d &p, const Eigen::Vector2d &c, const Eigen::Vector2d &half)
{
    const Eigen::Vector2d q = (p - c).cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

inline double segmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

double arcDistance(const Eigen::Vector2d &p, const FieldGeometry::Arc &arc)
{
    const Eigen::Vector2d d = p - arc.center;
    const double span = arc.to_rad - arc.from_rad;
    if (span >= 2.0 * M_PI - 1e-9)
        return std::abs(d.norm() - arc.radius_m);
    double a = std::atan2(d.y(), d.x()) - arc.from_rad;
    a -= 2.0 * M_PI * std::floor(a / (2.0 * M_PI));
    if (a <= span)
        return std::abs(d.norm() - arc.radius_m);
    const Eigen::Vector2d e0 = arc.center + arc.radius_m * Eigen::Vector2d(std::cos(arc.from_rad), std::sin(arc.from_rad));
    const Eigen::Vector2d e1 = arc.center + arc.radius_m * Eigen::Vector2d(std::cos(arc.to_rad), std::sin(arc.to_rad));
    return std::min((p - e0).norm(), (p - e1).norm());
}

// Signed distance to the top plate in the robot frame: a circle with the
// flat front cut.
inline double plateSd(double x, double y, double radius, double cut)
{
    return std::max(std::hypot(x, y) - radius, x - cut);
}

// Signed distance to the plate swept along the segment qh → q0 (the robot's
// body between its top and the floor, as one pixel's ray crosses it). The
// function is convex along the segment, so its minimum is at an end, at the
// circle's closest approach, or where the circle and the cut cross.
double sweptPlateSd(double hx, double hy, double x0, double y0, double radius, double cut)
{
    double best = std::min(plateSd(hx, hy, radius, cut), plateSd(x0, y0, radius, cut));
    const double vx = x0 - hx, vy = y0 - hy;
    const double vv = vx * vx + vy * vy;
    if (vv < 1e-18)
        return best;
    auto at = [&](double t) {
        if (t > 0.0 && t < 1.0)
            best = std::min(best, plateSd(hx + t * vx, hy + t * vy, radius, cut));
    };
    at(-(hx * vx + hy * vy) / vv);
    // |q(t)|² = (q_x(t) − cut + radius)²
    const double k = hx - cut + radius;
    const double A = vy * vy, B = 2.0 * (hx * vx + hy * vy) - 2.0 * vx * k, C = hx * hx + hy * hy - k * k;
    if (std::abs(A) > 1e-18) {
        const double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
            const double sq = std::sqrt(disc);
            at((-B - sq) / (2.0 * A));
            at((-B + sq) / (2.0 * A));
        }
    } else if (std::abs(B) > 1e-18) {
        at(-C / B);
    }
    return best;
}

void checkFinite(const RobotTruth &r)
{
    if (!r.position_m.allFinite() || !std::isfinite(r.orientation_rad) || !r.velocity_mps.allFinite()
        || !std::isfinite(r.angularVelocity_radps) || !std::isfinite(r.height_m) || !std::isfinite(r.radius_m))
        throw std::invalid_argument("robot " + std::to_string(r.robot.id) + " of team "
                                    + teamName(r.robot.team).toStdString() + " has a non-finite pose");
    if (!(r.radius_m > 0.0) || !(r.height_m >= 0.0))
        throw std::invalid_argument("robot " + std::to_string(r.robot.id) + " of team "
                                    + teamName(r.robot.team).toStdString()
                                    + " needs a positive radius and a non-negative height");
}

void checkFinite(const BallTruth &b)
{
    if (!b.position_m.allFinite() || !b.velocity_mps.allFinite() || !std::isfinite(b.radius_m)
        || !(b.radius_m > 0.0))
        throw std::invalid_argument("the ball has a non-finite position or a non-positive radius");
}

} // namespace

struct SyntheticCamera::Drawable
{
    bool isBall = false;
    RobotTruth robot;
    BallTruth ball;
    std::vector<PatternDot> dots;
    double nadirDistance_m = 0.0;
};

SyntheticCamera::SyntheticCamera(int cameraId, const CameraModel &model, const Options &options)
    : m_id(cameraId), m_model(model), m_options(options)
{
    const FieldGeometry &f = m_options.field;
    if (!(f.length_m > 0.0) || !(f.width_m > 0.0) || !(f.lineWidth_m > 0.0) || !(f.boundaryWidth_m >= 0.0)
        || !(f.goalWidth_m > 0.0) || !(f.goalDepth_m >= 0.0) || !(f.goalHeight_m >= 0.0)
        || !(f.goalHeight_m < m_model.position().z()))
        throw std::invalid_argument("field geometry '" + f.name.toStdString()
                                    + "' is not renderable (non-positive size, line width or goal)");
    buildStatics();
}

std::vector<SyntheticCamera> SyntheticCamera::fromRig(const CameraRig &rig, const Options &options)
{
    std::vector<SyntheticCamera> cams;
    cams.reserve(rig.cameras().size());
    for (const CameraRig::Camera &c : rig.cameras())
        cams.emplace_back(c.id, c.model, options);
    return cams;
}

void SyntheticCamera::buildStatics()
{
    const FieldGeometry &f = m_options.field;
    m_rays = m_model.rayMap();
    m_segments = f.lineSegments();
    m_arcs = f.arcs();
    // Goal walls seen from above: back wall and two side walls, at goal height.
    m_goalWalls.clear();
    const double t = f.goalWallThickness_m, d = f.goalDepth_m, hw = 0.5 * f.goalWidth_m;
    for (double side : {-1.0, 1.0}) {
        m_goalWalls.push_back({{side * (f.halfLength() + d + 0.5 * t), 0.0}, {0.5 * t, hw + t}});
        for (double s : {-1.0, 1.0})
            m_goalWalls.push_back({{side * (f.halfLength() + 0.5 * d), s * (hw + 0.5 * t)}, {0.5 * d, 0.5 * t}});
    }

    const CameraRealism &re = m_options.realism;
    cv::RNG rng(seedFor(re.seed, m_id, 0, 0x5747));
    // Colour shift (white balance) per camera.
    const double cs = re.colorShift.effective();
    for (int c = 0; c < 3; ++c) {
        m_colorGain[c] = float(1.0 + cs * CameraRealism::kColorGainSpread * rng.uniform(-1.0, 1.0));
        m_colorOffset[c] = float(cs * CameraRealism::kColorOffset_dn * rng.uniform(-1.0, 1.0));
    }
    // Colour cast of the hall's light: the same for every camera.
    const double cc = re.colorCast.effective();
    if (cc > 0.0) {
        cv::RNG castRng(seedFor(re.seed, -1, 0, 0xCA57));
        for (int c = 0; c < 3; ++c)
            m_colorGain[c] *= float(1.0 + cc * CameraRealism::kColorCastSpread * castRng.uniform(-1.0, 1.0));
    }
    const int variants = CameraRealism::kCarpetVariants;
    m_carpet = toVec(kCarpets[((re.carpetVariant % variants) + variants) % variants]);
    // Illumination gain per pixel: a linear gradient over the field in a
    // random direction, times vignetting (quadratic in the distance from the
    // principal point, normalised to the farthest corner).
    const double lg = re.lightingGradient.effective(), vg = re.vignetting.effective();
    const double dir = rng.uniform(0.0, 2.0 * M_PI);
    const Eigen::Vector2d lightDir(std::cos(dir), std::sin(dir));
    const double fieldRadius = std::hypot(f.wallX(), f.wallY());
    const CameraIntrinsics &k = m_model.intrinsics();
    const double cornerR2 = std::max({k.cx_px * k.cx_px + k.cy_px * k.cy_px,
                                      std::pow(k.width_px - 1 - k.cx_px, 2) + k.cy_px * k.cy_px,
                                      k.cx_px * k.cx_px + std::pow(k.height_px - 1 - k.cy_px, 2),
                                      std::pow(k.width_px - 1 - k.cx_px, 2) + std::pow(k.height_px - 1 - k.cy_px, 2)});
    const Eigen::Vector3d C = m_model.position();
    m_gain.create(k.height_px, k.width_px, CV_32FC1);
    for (int v = 0; v < k.height_px; ++v) {
        float *g = m_gain.ptr<float>(v);
        const cv::Vec2f *ray = m_rays.ptr<cv::Vec2f>(v);
        for (int u = 0; u < k.width_px; ++u) {
            const Eigen::Vector2d p(C.x() + C.z() * ray[u][0], C.y() + C.z() * ray[u][1]);
            const double light = 1.0 + lg * CameraRealism::kLightingAmplitude
                                           * std::clamp(lightDir.dot(p) / fieldRadius, -1.0, 1.0);
            const double r2 = (std::pow(u - k.cx_px, 2) + std::pow(v - k.cy_px, 2)) / cornerR2;
            const double vignette = 1.0 - vg * CameraRealism::kVignettingAtCorner * r2;
            g[u] = float(std::max(0.0, light * vignette));
        }
    }
    m_background.create(k.height_px, k.width_px, CV_8UC3);
    renderBackgroundInto(m_background);

    // Noise bank: a few frames of Gaussian noise, larger than the image; each
    // frame adds one of them at a random offset (drawing 4 M normal samples
    // per frame would cost more than the whole render).
    m_noisePositive.clear();
    m_noiseNegative.clear();
    const double sigma = re.sensorNoise.effective() * CameraRealism::kNoiseSigma_dn;
    if (sigma > 0.0) {
        for (int b = 0; b < kNoiseBanks; ++b) {
            cv::Mat n(k.height_px + kNoiseMargin_px, k.width_px + kNoiseMargin_px, CV_32FC3);
            cv::RNG bankRng(seedFor(re.seed, m_id, std::uint64_t(b), 0x4E015E));
            bankRng.fill(n, cv::RNG::NORMAL, 0.0, sigma);
            cv::Mat pos, neg;
            cv::max(n, 0.0, pos);
            cv::max(-n, 0.0, neg);
            pos.convertTo(pos, CV_8UC3);
            neg.convertTo(neg, CV_8UC3);
            m_noisePositive.push_back(pos);
            m_noiseNegative.push_back(neg);
        }
    }
}

cv::Vec3f SyntheticCamera::finalColor(const cv::Vec3f &premul, float alpha, float gain) const
{
    return {gain * m_colorGain[0] * premul[0] + alpha * m_colorOffset[0],
            gain * m_colorGain[1] * premul[1] + alpha * m_colorOffset[1],
            gain * m_colorGain[2] * premul[2] + alpha * m_colorOffset[2]};
}

cv::Vec3f SyntheticCamera::backgroundColor(int u, int v) const
{
    const FieldGeometry &f = m_options.field;
    const Eigen::Vector3d C = m_model.position();
    const cv::Vec2f a = m_rays.at<cv::Vec2f>(v, u);
    // Footprint of the pixel on the floor, from the neighbouring rays.
    const int un = u + 1 < m_rays.cols ? u + 1 : u - 1, vn = v + 1 < m_rays.rows ? v + 1 : v - 1;
    const cv::Vec2f du = m_rays.at<cv::Vec2f>(v, un) - a, dv = m_rays.at<cv::Vec2f>(vn, u) - a;
    const double mpp0 = C.z() * std::sqrt(std::abs(double(du[0]) * dv[1] - double(du[1]) * dv[0]));
    const Eigen::Vector2d p(C.x() + C.z() * a[0], C.y() + C.z() * a[1]);

    cv::Vec3f col = colorOf(RobotPatternColor::Surround);
    const double carpet = ramp(boxSd(p, Eigen::Vector2d::Zero(), {f.wallX(), f.wallY()}), mpp0);
    if (carpet > 0.0)
        col += (carpetAt(p) - col) * float(carpet);

    double line = kInf;
    for (const auto &s : m_segments)
        line = std::min(line, segmentDistance(p, s.a, s.b));
    for (const auto &arc : m_arcs)
        line = std::min(line, arcDistance(p, arc));
    const double lineCov = ramp(line - 0.5 * f.lineWidth_m, mpp0);
    col += (colorOf(RobotPatternColor::FieldLine) - col) * float(lineCov);

    // Goal walls: their tops at goal height (parallax like everything else).
    const double hg = C.z() - f.goalHeight_m;
    const Eigen::Vector2d pg(C.x() + hg * a[0], C.y() + hg * a[1]);
    double goal = kInf;
    for (const Box &b : m_goalWalls)
        goal = std::min(goal, boxSd(pg, b.center, b.half));
    const double goalCov = ramp(goal, mpp0 * hg / C.z());
    col += (colorOf(RobotPatternColor::GoalWall) - col) * float(goalCov);
    return col;
}

cv::Vec3f SyntheticCamera::carpetAt(const Eigen::Vector2d &p) const
{
    const CameraRealism &re = m_options.realism;
    const double s = re.carpetTexture.effective();
    if (s <= 0.0)
        return m_carpet;
    // The carpet is one for the field: seeded without the camera.
    const std::uint64_t seed = mix(re.seed ^ 0xCA4BE7ull);
    const double t = 0.55 * valueNoise(p, CameraRealism::kCarpetPatch_m, seed)
                     + 0.45 * valueNoise(p, CameraRealism::kCarpetFleck_m, seed + 1);
    const double bright = 1.0 + s * CameraRealism::kCarpetTextureAmplitude * t;
    const double hue = 1.0 + s * CameraRealism::kCarpetHueWobble * valueNoise(p, CameraRealism::kCarpetFleck_m, seed + 2);
    return {float(m_carpet[0] * bright), float(m_carpet[1] * bright * hue), float(m_carpet[2] * bright)};
}

cv::Vec3f SyntheticCamera::dotColor(const RobotTruth &robot, RobotPatternColor color) const
{
    const cv::Vec3f nominal = colorOf(color);
    const double s = m_options.realism.markerVariation.effective();
    if (s <= 0.0)
        return nominal;
    // The robot's paint, the same in every camera: seeded by robot and colour, not camera.
    cv::RNG rng(seedFor(m_options.realism.seed, -1,
                        std::uint64_t(robot.robot.team == Team::Blue ? 0 : 16) + std::uint64_t(robot.robot.id),
                        0xD07C0000ull + std::uint64_t(color)));
    cv::Vec3f out;
    for (int c = 0; c < 3; ++c)
        out[c] = float(std::min(255.0, nominal[c] * (1.0 + s * CameraRealism::kMarkerColorSpread * rng.uniform(-1.0, 1.0))));
    return out;
}

void SyntheticCamera::renderBackgroundInto(cv::Mat &out) const
{
    for (int v = 0; v < out.rows; ++v) {
        cv::Vec3b *row = out.ptr<cv::Vec3b>(v);
        const float *g = m_gain.ptr<float>(v);
        for (int u = 0; u < out.cols; ++u) {
            const cv::Vec3f c = finalColor(backgroundColor(u, v), 1.0f, g[u]);
            row[u] = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                               cv::saturate_cast<uchar>(c[2]));
        }
    }
}

double SyntheticCamera::metresPerPixel(const Eigen::Vector2d &pixel, double height_m) const
{
    const int u = std::clamp(int(std::lround(pixel.x())), 0, m_rays.cols - 2);
    const int v = std::clamp(int(std::lround(pixel.y())), 0, m_rays.rows - 2);
    const cv::Vec2f a = m_rays.at<cv::Vec2f>(v, u);
    const cv::Vec2f du = m_rays.at<cv::Vec2f>(v, u + 1) - a, dv = m_rays.at<cv::Vec2f>(v + 1, u) - a;
    const double depth = m_model.position().z() - height_m;
    return depth * std::sqrt(std::abs(double(du[0]) * dv[1] - double(du[1]) * dv[0]));
}

std::vector<SyntheticCamera::Drawable> SyntheticCamera::drawables(const WorldTruth &world) const
{
    std::vector<Drawable> out;
    const Eigen::Vector2d nadir = m_model.position().head<2>();
    for (const RobotTruth &r : world.robots) {
        checkFinite(r);
        const PatternScheme scheme = r.robot.team == Team::Blue ? m_options.blueScheme : m_options.yellowScheme;
        Drawable d;
        d.robot = r;
        d.dots = RobotPattern::forRobot(scheme, r.robot).dots();
        d.nadirDistance_m = (r.position_m - nadir).norm();
        out.push_back(std::move(d));
    }
    if (world.ball) {
        checkFinite(*world.ball);
        Drawable d;
        d.isBall = true;
        d.ball = *world.ball;
        d.nadirDistance_m = (world.ball->position_m.head<2>() - nadir).norm();
        out.push_back(std::move(d));
    }
    // Painter's order: farthest from the camera's nadir first. A nearer
    // object's body can hide a farther one (the body wall a camera sees
    // faces the nadir), never the other way round.
    std::stable_sort(out.begin(), out.end(),
                     [](const Drawable &a, const Drawable &b) { return a.nadirDistance_m > b.nadirDistance_m; });
    return out;
}

void SyntheticCamera::drawObject(cv::Mat &frame, const Drawable &d, double exposure_s, bool topLayer)
{
    const Eigen::Vector3d C = m_model.position();
    // Motion over the exposure (centred on the capture time).
    const Eigen::Vector3d velocity = d.isBall ? d.ball.velocity_mps
                                              : Eigen::Vector3d(d.robot.velocity_mps.x(), d.robot.velocity_mps.y(), 0.0);
    const double height = d.isBall ? d.ball.position_m.z() : d.robot.height_m;
    const Eigen::Vector3d center = d.isBall ? d.ball.position_m
                                            : Eigen::Vector3d(d.robot.position_m.x(), d.robot.position_m.y(), height);
    const double radius = d.isBall ? d.ball.radius_m : d.robot.radius_m;
    const auto centerPx = m_model.project(center);
    if (!centerPx)
        return;
    const double mpp = metresPerPixel(*centerPx, std::min(height, C.z() - 0.1));
    const double smear_m = exposure_s * (velocity.norm() + (d.isBall ? 0.0 : std::abs(d.robot.angularVelocity_radps) * radius));
    const int steps = std::clamp(1 + int(std::ceil(smear_m / mpp / kBlurStep_px)), 1, kMaxBlurSteps);

    // ROI: the object's outline (top and floor for a robot, the bounding
    // cube for the ball) at both ends of the exposure.
    double minU = kInf, minV = kInf, maxU = -kInf, maxV = -kInf;
    for (double te : {-0.5 * exposure_s, 0.5 * exposure_s}) {
        const Eigen::Vector3d c = center + (steps > 1 ? te : 0.0) * velocity;
        std::vector<Eigen::Vector3d> hull;
        if (d.isBall) {
            for (int i = 0; i < 8; ++i)
                hull.push_back(c + radius * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
        } else {
            for (int i = 0; i < kHullPoints; ++i) {
                const double a = 2.0 * M_PI * i / kHullPoints;
                const Eigen::Vector2d o = radius / std::cos(M_PI / kHullPoints) * Eigen::Vector2d(std::cos(a), std::sin(a));
                hull.push_back({c.x() + o.x(), c.y() + o.y(), height});
                hull.push_back({c.x() + o.x(), c.y() + o.y(), 0.0});
            }
        }
        for (const Eigen::Vector3d &p : hull) {
            if (const auto px = m_model.project(p)) {
                minU = std::min(minU, px->x());
                maxU = std::max(maxU, px->x());
                minV = std::min(minV, px->y());
                maxV = std::max(maxV, px->y());
            }
        }
    }
    if (!(minU <= maxU))
        return;
    const int u0 = std::max(0, int(std::floor(minU)) - kRoiMargin_px);
    const int v0 = std::max(0, int(std::floor(minV)) - kRoiMargin_px);
    const int u1 = std::min(frame.cols - 1, int(std::ceil(maxU)) + kRoiMargin_px);
    const int v1 = std::min(frame.rows - 1, int(std::ceil(maxV)) + kRoiMargin_px);
    if (u0 > u1 || v0 > v1)
        return;
    const int roiW = u1 - u0 + 1, roiH = v1 - v0 + 1;
    m_accumulator.assign(size_t(roiW) * size_t(roiH), cv::Vec4f(0.f, 0.f, 0.f, 0.f));

    const cv::Vec3f topCol = colorOf(RobotPatternColor::RobotTop), sideCol = colorOf(RobotPatternColor::RobotSide);
    std::vector<cv::Vec3f> dotCol;
    for (const PatternDot &dot : d.dots)
        dotCol.push_back(dotColor(d.robot, dot.color));
    const cv::Vec3f ballCol = colorOf(RobotPatternColor::BallOrange);
    const double cut = RobotPattern::kFrontCutDistance_m * radius / RobotPattern::kTopRadius_m;

    for (int k = 0; k < steps; ++k) {
        const double te = steps > 1 ? exposure_s * (double(k) / (steps - 1) - 0.5) : 0.0;
        const Eigen::Vector3d c = center + te * velocity;
        if (d.isBall) {
            const Eigen::Vector3d w = c - C;
            for (int v = v0; v <= v1; ++v) {
                const cv::Vec2f *ray = m_rays.ptr<cv::Vec2f>(v);
                cv::Vec4f *acc = &m_accumulator[size_t(v - v0) * size_t(roiW)];
                for (int u = u0; u <= u1; ++u) {
                    const Eigen::Vector3d dir(ray[u][0], ray[u][1], -1.0);
                    const double along = w.dot(dir);
                    if (along <= 0.0)
                        continue;
                    const double dist = w.cross(dir).norm() / dir.norm();
                    const double cov = ramp(dist - radius, mpp);
                    if (cov <= 0.0)
                        continue;
                    const double rel = std::min(dist / radius, 1.0);
                    const float shade = float(cov * (1.0 - kBallShade * rel * rel));
                    cv::Vec4f &a = acc[u - u0];
                    a[0] += shade * ballCol[0];
                    a[1] += shade * ballCol[1];
                    a[2] += shade * ballCol[2];
                    a[3] += float(cov);
                }
            }
        } else {
            const double th = d.robot.orientation_rad + te * d.robot.angularVelocity_radps;
            const double cs = std::cos(th), sn = std::sin(th);
            const double depthTop = C.z() - height, depthFloor = C.z();
            for (int v = v0; v <= v1; ++v) {
                const cv::Vec2f *ray = m_rays.ptr<cv::Vec2f>(v);
                cv::Vec4f *acc = &m_accumulator[size_t(v - v0) * size_t(roiW)];
                for (int u = u0; u <= u1; ++u) {
                    const double ax = ray[u][0], ay = ray[u][1];
                    // Where the ray meets the top plane, in the robot frame.
                    const double hxw = C.x() + depthTop * ax - c.x(), hyw = C.y() + depthTop * ay - c.y();
                    const double hx = cs * hxw + sn * hyw, hy = -sn * hxw + cs * hyw;
                    const double sdTop = plateSd(hx, hy, radius, cut);
                    const double covTop = ramp(sdTop, mpp);
                    cv::Vec4f &a = acc[u - u0];
                    if (!topLayer) {
                        // The body: the plate swept from the top down to the
                        // floor along the ray (it includes the top's own
                        // footprint, which the top layer paints over).
                        double covSide = covTop;
                        if (covTop < 1.0 && height > 0.0) {
                            const double fxw = C.x() + depthFloor * ax - c.x(), fyw = C.y() + depthFloor * ay - c.y();
                            const double fx = cs * fxw + sn * fyw, fy = -sn * fxw + cs * fyw;
                            covSide = ramp(sweptPlateSd(hx, hy, fx, fy, radius, cut), mpp);
                        }
                        if (covSide <= 0.0)
                            continue;
                        for (int ch = 0; ch < 3; ++ch)
                            a[ch] += float(covSide * sideCol[ch]);
                        a[3] += float(covSide);
                        continue;
                    }
                    if (covTop <= 0.0)
                        continue;
                    cv::Vec3f col = topCol;
                    for (size_t i = 0; i < d.dots.size(); ++i) {
                        const PatternDot &dot = d.dots[i];
                        const double dc = ramp(std::hypot(hx - dot.offset_m.x(), hy - dot.offset_m.y()) - dot.radius_m, mpp);
                        if (dc > 0.0)
                            col += (dotCol[i] - col) * float(dc);
                    }
                    for (int ch = 0; ch < 3; ++ch)
                        a[ch] += float(covTop * col[ch]);
                    a[3] += float(covTop);
                }
            }
        }
    }

    // Average over the exposure and composite over what is already there.
    const float inv = 1.0f / float(steps);
    for (int v = v0; v <= v1; ++v) {
        cv::Vec3b *row = frame.ptr<cv::Vec3b>(v);
        const float *g = m_gain.ptr<float>(v);
        const cv::Vec4f *acc = &m_accumulator[size_t(v - v0) * size_t(roiW)];
        for (int u = u0; u <= u1; ++u) {
            const cv::Vec4f &a = acc[u - u0];
            if (a[3] <= 0.0f)
                continue;
            const float alpha = std::min(1.0f, a[3] * inv);
            const cv::Vec3f obj = finalColor(cv::Vec3f(a[0], a[1], a[2]) * inv, alpha, g[u]);
            cv::Vec3b &px = row[u];
            for (int ch = 0; ch < 3; ++ch)
                px[ch] = cv::saturate_cast<uchar>(float(px[ch]) * (1.0f - alpha) + obj[ch]);
        }
    }
}

void SyntheticCamera::addNoise(cv::Mat &frame, std::uint64_t frameNumber) const
{
    if (m_noisePositive.empty())
        return;
    cv::RNG rng(seedFor(m_options.realism.seed, m_id, frameNumber, 0xA015E));
    const int bank = rng.uniform(0, kNoiseBanks);
    const cv::Rect roi(rng.uniform(0, kNoiseMargin_px), rng.uniform(0, kNoiseMargin_px), frame.cols, frame.rows);
    cv::add(frame, m_noisePositive[size_t(bank)](roi), frame);
    cv::subtract(frame, m_noiseNegative[size_t(bank)](roi), frame);
}

bool SyntheticCamera::ballHiddenByRobot(const BallTruth &ball, const WorldTruth &world) const
{
    const Eigen::Vector3d C = m_model.position();
    const Eigen::Vector3d &b = ball.position_m;
    for (const RobotTruth &r : world.robots) {
        if (!(b.z() < r.height_m))
            continue;
        // The sight line from the camera to the ball centre, where it is
        // below the robot's top: from z = height down to the ball.
        const double s = (C.z() - r.height_m) / (C.z() - b.z());
        const Eigen::Vector2d top = C.head<2>() + s * (b.head<2>() - C.head<2>());
        const double cs = std::cos(r.orientation_rad), sn = std::sin(r.orientation_rad);
        const Eigen::Vector2d ht = top - r.position_m, hb = b.head<2>() - r.position_m;
        const double cut = RobotPattern::kFrontCutDistance_m * r.radius_m / RobotPattern::kTopRadius_m;
        if (sweptPlateSd(cs * ht.x() + sn * ht.y(), -sn * ht.x() + cs * ht.y(), cs * hb.x() + sn * hb.y(),
                         -sn * hb.x() + cs * hb.y(), r.radius_m, cut)
            < 0.0)
            return true;
    }
    return false;
}

std::vector<ObjectTruth> SyntheticCamera::groundTruth(const WorldTruth &world) const
{
    std::vector<ObjectTruth> out;
    for (const RobotTruth &r : world.robots) {
        checkFinite(r);
        const auto px = m_model.project({r.position_m.x(), r.position_m.y(), r.height_m});
        if (!px || !m_model.inImage(*px))
            continue;
        ObjectTruth t;
        t.kind = ObjectTruth::Kind::Robot;
        t.robot = r.robot;
        t.pixel = *px;
        t.position_m = r.position_m;
        t.height_m = r.height_m;
        t.orientation_rad = r.orientation_rad;
        out.push_back(t);
    }
    if (world.ball) {
        checkFinite(*world.ball);
        const auto px = m_model.project(world.ball->position_m);
        if (px && m_model.inImage(*px)) {
            ObjectTruth t;
            t.kind = ObjectTruth::Kind::Ball;
            t.pixel = *px;
            t.position_m = world.ball->position_m.head<2>();
            t.height_m = world.ball->position_m.z();
            t.occluded = ballHiddenByRobot(*world.ball, world);
            out.push_back(t);
        }
    }
    return out;
}

CameraFrame SyntheticCamera::renderImpl(const WorldTruth &world, std::uint64_t frameNumber, bool useCache)
{
    CameraFrame frame;
    frame.cameraId = m_id;
    frame.frameNumber = frameNumber;
    frame.captureTime_s = world.time_s;
    frame.truth = groundTruth(world); // validates the world first
    const std::vector<Drawable> objects = drawables(world);

    cv::Mat bgr;
    if (useCache) {
        m_background.copyTo(bgr);
    } else {
        bgr.create(m_background.size(), CV_8UC3);
        renderBackgroundInto(bgr);
    }
    const double exposure = m_options.realism.motionBlur.effective() * CameraRealism::kExposure_s;
    // Layers: robot bodies and balls below the robots' tops (painter's
    // order, farthest from the nadir first), then the robot tops (nothing
    // low can cover them: a dribbled ball under the front stays hidden),
    // then balls in the air above the tops.
    double topHeight = 0.0;
    for (const RobotTruth &r : world.robots)
        topHeight = std::max(topHeight, r.height_m);
    auto high = [&](const Drawable &d) { return d.isBall && d.ball.position_m.z() - d.ball.radius_m > topHeight; };
    for (const Drawable &d : objects)
        if (!high(d))
            drawObject(bgr, d, exposure, false);
    for (const Drawable &d : objects)
        if (!d.isBall)
            drawObject(bgr, d, exposure, true);
    for (const Drawable &d : objects)
        if (high(d))
            drawObject(bgr, d, exposure, false);

    // Occasional occluder over a random spot (often an object).
    cv::RNG rng(seedFor(m_options.realism.seed, m_id, frameNumber, 0x0CC1));
    const double pOcc = std::min(1.0, m_options.realism.occlusion.effective() * CameraRealism::kOcclusionProbability);
    if (pOcc > 0.0 && rng.uniform(0.0, 1.0) < pOcc) {
        cv::Point2f c(float(rng.uniform(0.0, double(bgr.cols))), float(rng.uniform(0.0, double(bgr.rows))));
        if (!frame.truth.empty()) {
            const ObjectTruth &t = frame.truth[size_t(rng.uniform(0, int(frame.truth.size())))];
            c = cv::Point2f(float(t.pixel.x() + rng.uniform(-8.0, 8.0)), float(t.pixel.y() + rng.uniform(-8.0, 8.0)));
        }
        const double scale = bgr.cols;
        const cv::Size2f axes(float(scale * rng.uniform(kOccluderMinRadius, kOccluderMaxRadius)),
                              float(scale * rng.uniform(0.5 * kOccluderMinRadius, kOccluderMinRadius)));
        const cv::RotatedRect ellipse(c, cv::Size2f(2.f * axes.width, 2.f * axes.height), float(rng.uniform(0.0, 180.0)));
        const float g = m_gain.at<float>(std::clamp(int(c.y), 0, bgr.rows - 1), std::clamp(int(c.x), 0, bgr.cols - 1));
        const cv::Vec3f col = finalColor(cv::Vec3f::all(float(kOccluderDarkness)), 1.0f, g);
        cv::ellipse(bgr, ellipse, cv::Scalar(col[0], col[1], col[2]), cv::FILLED, cv::LINE_AA);
        const double ang = ellipse.angle * M_PI / 180.0;
        for (ObjectTruth &t : frame.truth) {
            const double dx = t.pixel.x() - c.x, dy = t.pixel.y() - c.y;
            const double x = std::cos(ang) * dx + std::sin(ang) * dy, y = -std::sin(ang) * dx + std::cos(ang) * dy;
            if (std::pow(x / axes.width, 2) + std::pow(y / axes.height, 2) <= 1.0)
                t.occluded = true;
        }
    }
    // The hall's daylight at this moment and the exposure: on the light, so before the
    // sensor's noise and the clip at 255 (cv::multiply saturates).
    if (m_options.realism.daylight.effective() > 0.0 || m_exposure != 1.0 || m_balanceBlue != 1.0 || m_balanceRed != 1.0) {
        const cv::Vec3f g = daylightGain(m_options.realism, world.time_s) * float(m_exposure);
        cv::multiply(bgr, cv::Scalar(g[0] * m_balanceBlue, g[1], g[2] * m_balanceRed), bgr);
    }
    addNoise(bgr, frameNumber);
    frame.exposure = m_exposure;
    frame.balanceBlue = m_balanceBlue;
    frame.balanceRed = m_balanceRed;

    frame.format = useCache ? m_options.format : PixelFormat::Bgr;
    frame.image = frame.format == PixelFormat::Bgr ? bgr : PixelFormatConverter::fromBgr(bgr, frame.format);
    return frame;
}

namespace {
// The daylight's random parameters, from the seed alone (not the camera: one hall).
struct Daylight
{
    double sign = 1.0, period1_s = 0.0, period2_s = 0.0, castPeriod_s = 0.0;
    double cast[3] = {0.0, 0.0, 0.0};
};
Daylight daylightOf(const CameraRealism &re)
{
    cv::RNG rng(seedFor(re.seed, -2, 0, 0xDA7117));
    Daylight d;
    d.sign = rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    d.period1_s = rng.uniform(CameraRealism::kDaylightMinPeriod_s, CameraRealism::kDaylightMaxPeriod_s);
    d.period2_s = rng.uniform(CameraRealism::kDaylightMinPeriod_s, CameraRealism::kDaylightMaxPeriod_s);
    d.castPeriod_s = rng.uniform(CameraRealism::kDaylightMinPeriod_s, CameraRealism::kDaylightMaxPeriod_s);
    for (double &c : d.cast)
        c = rng.uniform(-1.0, 1.0);
    return d;
}
} // namespace

double SyntheticCamera::daylightLevel(const CameraRealism &re, double t_s)
{
    const double s = re.daylight.effective();
    if (s <= 0.0)
        return 1.0;
    const Daylight d = daylightOf(re);
    // Weights 0.6 + 0.4: the sum stays within ±1, and both sines start at 0 (level 1 at t = 0).
    const double wave = 0.6 * std::sin(2.0 * M_PI * t_s / d.period1_s) + 0.4 * std::sin(2.0 * M_PI * t_s / d.period2_s);
    return std::max(0.0, 1.0 + s * CameraRealism::kDaylightLevelSpread * d.sign * wave);
}

cv::Vec3f SyntheticCamera::daylightGain(const CameraRealism &re, double t_s)
{
    const double s = re.daylight.effective();
    if (s <= 0.0)
        return {1.f, 1.f, 1.f};
    const Daylight d = daylightOf(re);
    const double level = daylightLevel(re, t_s);
    const double wave = std::sin(2.0 * M_PI * t_s / d.castPeriod_s);
    cv::Vec3f g;
    for (int c = 0; c < 3; ++c)
        g[c] = float(level * (1.0 + s * CameraRealism::kDaylightCastSpread * d.cast[c] * wave));
    return g;
}

void SyntheticCamera::setExposure(double factor)
{
    m_exposure = std::isfinite(factor) ? std::clamp(factor, kMinExposure, kMaxExposure) : 1.0;
}

void SyntheticCamera::setWhiteBalance(double blue, double red)
{
    m_balanceBlue = std::isfinite(blue) ? std::clamp(blue, kMinBalance, kMaxBalance) : 1.0;
    m_balanceRed = std::isfinite(red) ? std::clamp(red, kMinBalance, kMaxBalance) : 1.0;
}

CameraFrame SyntheticCamera::render(const WorldTruth &world, std::uint64_t frameNumber)
{
    return renderImpl(world, frameNumber, true);
}

CameraFrame SyntheticCamera::renderWithoutCache(const WorldTruth &world, std::uint64_t frameNumber)
{
    return renderImpl(world, frameNumber, false);
}

} // namespace ssl::sim
