#include "vision/OnlineColorUpdate.h"

#include "core/RobotPattern.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace ssl::vision {

namespace {

// Only a robot this sure of its pattern lends its dots (a wrong id would name the wrong colours).
constexpr double kMinRobotConfidence = 0.5;
// The inner part of a dot (its edge mixes with the robot's top), of its radius.
constexpr double kDotInterior = 0.6;
constexpr double kMinInterior_px = 0.75; // at least the centre pixel and its 4 neighbours
// A ball confirmed by the previous frame: seen there this close (6 m/s at 60 Hz is 0.1 m).
constexpr double kBallTrack_m = 0.15;
constexpr double kMinBallConfidence = 0.5;
// The carpet lattice skips this far around every robot and ball seen (their tops, bodies, shadows).
constexpr double kRobotClearance_m = 0.12;
constexpr double kBallClearance_m = 0.08;

double median(std::vector<double> &v)
{
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// Pixel radius of a length on a plane at `height` around `pixel` (the calibration's footprint).
double radius_px(const CameraCalibration &cal, const Eigen::Vector2d &pixel, double height_m, double radius_m)
{
    const double foot = cal.pixelFootprint_m2(pixel, height_m);
    return foot > 0.0 ? radius_m / std::sqrt(foot) : 0.0;
}

// A colour normalised with factor `from`, as it would be with factor `to` (BGR all scaled alike:
// Y and the chroma's distance from 128 scale together).
OnlineColorUpdate::Ycc rescale(const OnlineColorUpdate::Ycc &c, double ratio)
{
    auto sat = [](double v) { return std::uint8_t(std::clamp(std::lround(v), 0L, 255L)); };
    return {{sat(c[0] * ratio), sat(128.0 + (c[1] - 128.0) * ratio), sat(128.0 + (c[2] - 128.0) * ratio)}};
}

} // namespace

void OnlineColorUpdate::reset(const ColorThresholds &base)
{
    m_base = base;
    m_offset.assign(base.classes.size(), {{0, 0, 0}});
    m_widen.assign(base.classes.size(), Widening{});
    m_reference.clear();
    m_referenceCarpetY.reset();
    m_gainLevel = 0;
    m_window.clear();
    const bool enabled = m_status.enabled;
    const int frames = m_status.frames;
    const double mean = m_status.meanPerFrame_ms, rebuild = m_status.rebuild_ms;
    m_status = {};
    m_status.enabled = enabled;
    m_status.frames = frames; // the cost is per frame since enabled, across resets
    m_status.meanPerFrame_ms = mean;
    m_status.rebuild_ms = rebuild;
    for (const ColorClass &c : base.classes) {
        OnlineUpdateStatus::ClassMove m;
        m.name = c.name;
        m_status.classes.push_back(m);
    }
}

ColorClass OnlineColorUpdate::movedClass(std::size_t k, const std::array<int, 3> &offset) const
{
    return movedClass(k, offset, k < m_widen.size() ? m_widen[k] : Widening{});
}

ColorClass OnlineColorUpdate::movedClass(std::size_t k, const std::array<int, 3> &offset, const Widening &w) const
{
    ColorClass c = m_base.classes[k];
    for (std::size_t ch = 0; ch < 3; ++ch) {
        c.low[ch] = std::uint8_t(std::clamp(int(c.low[ch]) + offset[ch] - w.low[ch], 0, 255));
        c.high[ch] = std::uint8_t(std::clamp(int(c.high[ch]) + offset[ch] + w.high[ch], 0, 255));
    }
    return c;
}

ColorThresholds OnlineColorUpdate::current() const
{
    ColorThresholds t = m_base;
    for (std::size_t k = 0; k < t.classes.size() && k < m_offset.size(); ++k)
        t.classes[k] = movedClass(k, m_offset[k]);
    if (m_gainLevel != 0) {
        const double g = std::pow(1.0 + BrightnessModel::kLevelStep, m_gainLevel);
        std::array<double, BrightnessModel::kTerms> c{};
        int w = m_base.brightness.width(), h = m_base.brightness.height();
        if (m_base.brightness.isIdentity()) {
            c[0] = 1.0; // a constant model: the hand-made file's identity times the gain
            w = m_window.empty() ? 0 : m_window.back().width;
            h = m_window.empty() ? 0 : m_window.back().height;
        } else {
            c = m_base.brightness.coefficients();
        }
        for (double &v : c)
            v *= g;
        t.brightness = BrightnessModel::fromCoefficients(c, w, h);
    }
    return t;
}

double OnlineColorUpdate::shareInside(const std::vector<Ycc> &carpet, const std::array<std::uint8_t, 3> &low,
                                      const std::array<std::uint8_t, 3> &high)
{
    if (carpet.empty())
        return 0.0;
    std::size_t in = 0;
    for (const Ycc &c : carpet)
        in += c[0] >= low[0] && c[0] <= high[0] && c[1] >= low[1] && c[1] <= high[1] && c[2] >= low[2] && c[2] <= high[2];
    return double(in) / double(carpet.size());
}

OnlineColorUpdate::Samples OnlineColorUpdate::sample(const cv::Mat &image, ImageFormat format,
                                                     const BrightnessModel::Tiles *gain,
                                                     const DetectionFrame &d, const CameraCalibration &cal,
                                                     const VisionConfig &config, double exposure,
                                                     const std::array<double, 2> &balance) const
{
    Samples s;
    s.gain = std::pow(1.0 + BrightnessModel::kLevelStep, m_gainLevel);
    s.exposure = exposure;
    s.raw.exposure = exposure;
    s.raw.balance = balance;
    s.width = image.cols;
    s.height = image.rows;
    if (!cal.isValid() || image.empty())
        return s;
    const int W = image.cols, H = image.rows;
    // Where to look: (pixel, class index) pairs, then one conversion for all.
    std::vector<cv::Point> where;
    std::vector<int> whose; // index into s.dots, or −1 for the carpet
    auto disc = [&](const Eigen::Vector2d &c, double r, int cls, std::uint32_t key) {
        if (cls < 0)
            return;
        const int x0 = std::max(0, int(std::floor(c.x() - r))), x1 = std::min(W - 1, int(std::ceil(c.x() + r)));
        const int y0 = std::max(0, int(std::floor(c.y() - r))), y1 = std::min(H - 1, int(std::ceil(c.y() + r)));
        const int index = int(s.dots.size());
        Dot dot;
        dot.classIndex = cls;
        dot.key = key;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if ((x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()) <= r * r)
                    where.emplace_back(x, y), whose.push_back(index), ++dot.pixels;
        if (dot.pixels > 0)
            s.dots.push_back(dot);
    };
    auto classOf = [&](RobotPatternColor c) -> int {
        switch (c) {
        case RobotPatternColor::Blue: return m_base.indexOf(classnames::blue());
        case RobotPatternColor::Yellow: return m_base.indexOf(classnames::yellow());
        case RobotPatternColor::Pink: return m_base.indexOf(classnames::pink());
        case RobotPatternColor::Green: return m_base.indexOf(classnames::green());
        case RobotPatternColor::Purple: return m_base.indexOf(classnames::purple());
        case RobotPatternColor::BallOrange: return m_base.indexOf(classnames::ball());
        default: return -1;
        }
    };
    const double h = config.robotHeight_m;
    // Keep-out discs for the carpet lattice (pixel centre, radius²).
    std::vector<std::pair<Eigen::Vector2d, double>> keepOut;
    for (const RobotDetection &r : d.robots) {
        if (const auto px = cal.fieldToPixel({r.position_m.x(), r.position_m.y(), h})) {
            const double rr = radius_px(cal, *px, h, kRobotClearance_m);
            keepOut.emplace_back(*px, rr * rr);
        }
        if (r.confidence < kMinRobotConfidence || !r.hasOrientation)
            continue;
        const PatternScheme scheme = r.robot.team == Team::Blue ? config.blueScheme : config.yellowScheme;
        const double cs = std::cos(r.orientation_rad), sn = std::sin(r.orientation_rad);
        auto dot = [&](const Eigen::Vector2d &offset, double radius_m, RobotPatternColor color, int which) {
            const int cls = classOf(color);
            if (cls < 0)
                return;
            const Eigen::Vector2d p = r.position_m + Eigen::Vector2d(cs * offset.x() - sn * offset.y(),
                                                                     sn * offset.x() + cs * offset.y());
            const auto px = cal.fieldToPixel({p.x(), p.y(), h});
            if (!px)
                return;
            disc(*px, std::max(kMinInterior_px, kDotInterior * radius_px(cal, *px, h, radius_m)), cls,
                 dotKey(r.robot, which));
        };
        dot(Eigen::Vector2d::Zero(), RobotPattern::kSslCenterDotRadius_m, RobotPattern::teamColor(r.robot.team), 0);
        if (scheme == PatternScheme::Thesis) {
            dot({RobotPattern::kThesisFrontPatchX_m, 0.0}, RobotPattern::kThesisFrontPatchRadius_m,
                RobotPatternColor::Purple, 1);
        } else if (r.robot.id >= 0 && r.robot.id < RobotPattern::kSslPatternCount) {
            const auto colors = RobotPattern::sslCornerColors(r.robot.id);
            for (int k = 0; k < 4; ++k)
                dot(RobotPattern::sslCornerOffset(RobotPattern::Corner(k)), RobotPattern::kSslMarkerDotRadius_m,
                    colors[std::size_t(k)], 1 + k);
        }
    }
    for (const BallDetection &b : d.balls) {
        const double rb = radius_px(cal, b.pixel, config.ballRadius_m, config.ballRadius_m);
        const double rk = radius_px(cal, b.pixel, config.ballRadius_m, kBallClearance_m);
        keepOut.emplace_back(b.pixel, rk * rk);
        // Confirmed: the only ball now, and seen in the frame before close by.
        if (d.balls.size() == 1 && b.confidence >= kMinBallConfidence && m_lastBall
            && (m_lastBall->position_m - b.position_m).norm() < kBallTrack_m && rb > 0.0)
            disc(b.pixel, std::max(kMinInterior_px, kDotInterior * rb), classOf(RobotPatternColor::BallOrange), kBallKey);
    }
    for (int y = kCarpetStep_px / 2; y < H; y += kCarpetStep_px)
        for (int x = kCarpetStep_px / 2; x < W; x += kCarpetStep_px) {
            bool clear = true;
            for (const auto &[c, r2] : keepOut)
                clear = clear && (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()) > r2;
            if (clear)
                where.emplace_back(x, y), whose.push_back(-1);
        }
    if (where.empty())
        return s;

    // The pixels as the segmenter sees them (normalised), then YCrCb exactly as the look-up table was made.
    const int n = int(where.size());
    cv::Mat ycc;
    // Raw (not normalised): luma per pixel, and the brightest channel per pixel.
    std::vector<double> rawY(static_cast<std::size_t>(n)), rawMax(static_cast<std::size_t>(n));
    std::vector<cv::Vec3b> rawBgr(static_cast<std::size_t>(n));
    if (format == ImageFormat::Yuyv) {
        cv::Mat pairs(1, 2 * n, CV_8UC2), bgr, rawPairs(1, 2 * n, CV_8UC2), rawPairsBgr;
        auto *o = pairs.ptr<std::uint8_t>(0);
        auto *ro = rawPairs.ptr<std::uint8_t>(0);
        for (int i = 0; i < n; ++i) {
            const cv::Point &p = where[std::size_t(i)];
            const std::uint8_t *row = image.ptr<std::uint8_t>(p.y);
            std::uint8_t Y = row[2 * p.x], U = row[4 * (p.x / 2) + 1], V = row[4 * (p.x / 2) + 3];
            ro[4 * i + 0] = Y, ro[4 * i + 1] = U, ro[4 * i + 2] = Y, ro[4 * i + 3] = V;
            rawY[std::size_t(i)] = Y;
            if (gain) {
                const std::uint8_t *sc = gain->scaleAt(p.x, p.y), *ce = gain->centredAt(p.x, p.y);
                Y = sc[Y], U = ce[U], V = ce[V];
            }
            o[4 * i + 0] = Y, o[4 * i + 1] = U, o[4 * i + 2] = Y, o[4 * i + 3] = V;
        }
        cv::cvtColor(pairs, bgr, cv::COLOR_YUV2BGR_YUYV);
        cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
        cv::cvtColor(rawPairs, rawPairsBgr, cv::COLOR_YUV2BGR_YUYV);
        for (int i = 0; i < n; ++i) {
            const cv::Vec3b v = rawPairsBgr.at<cv::Vec3b>(0, 2 * i);
            rawMax[std::size_t(i)] = std::max({v[0], v[1], v[2]});
            rawBgr[std::size_t(i)] = v;
        }
        // Every second pixel is the one sampled (the pair's first).
        cv::Mat firsts(1, n, CV_8UC3);
        for (int i = 0; i < n; ++i)
            firsts.at<cv::Vec3b>(0, i) = ycc.at<cv::Vec3b>(0, 2 * i);
        ycc = firsts;
    } else {
        cv::Mat px(1, n, CV_8UC3);
        for (int i = 0; i < n; ++i) {
            const cv::Point &p = where[std::size_t(i)];
            const cv::Vec3b v = image.at<cv::Vec3b>(p.y, p.x);
            rawY[std::size_t(i)] = 0.114 * v[0] + 0.587 * v[1] + 0.299 * v[2]; // BT.601, as BGR2YCrCb
            rawMax[std::size_t(i)] = std::max({v[0], v[1], v[2]});
            rawBgr[std::size_t(i)] = v;
            if (gain) {
                const std::uint8_t *sc = gain->scaleAt(p.x, p.y);
                px.at<cv::Vec3b>(0, i) = cv::Vec3b(sc[v[0]], sc[v[1]], sc[v[2]]);
            } else {
                px.at<cv::Vec3b>(0, i) = v;
            }
        }
        cv::cvtColor(px, ycc, cv::COLOR_BGR2YCrCb);
    }
    std::vector<std::vector<double>> channels(3 * s.dots.size()), peaks(s.dots.size());
    std::vector<double> carpetY, carpetB, carpetG, carpetR;
    for (int i = 0; i < n; ++i) {
        const cv::Vec3b v = ycc.at<cv::Vec3b>(0, i);
        const int dot = whose[std::size_t(i)];
        if (dot < 0) {
            s.carpet.push_back({{v[0], v[1], v[2]}});
            carpetY.push_back(rawY[std::size_t(i)]);
            carpetB.push_back(rawBgr[std::size_t(i)][0]);
            carpetG.push_back(rawBgr[std::size_t(i)][1]);
            carpetR.push_back(rawBgr[std::size_t(i)][2]);
            continue;
        }
        for (std::size_t ch = 0; ch < 3; ++ch)
            channels[3 * std::size_t(dot) + ch].push_back(v[int(ch)]);
        peaks[std::size_t(dot)].push_back(rawMax[std::size_t(i)]);
    }
    for (std::size_t k = 0; k < s.dots.size(); ++k)
        for (std::size_t ch = 0; ch < 3; ++ch)
            s.dots[k].median[ch] = median(channels[3 * k + ch]);
    // The exposure loop's measure: the carpet's median raw luma, and the dots' brightest channel
    // (per dot its median, then the kPeakQuantile over the dots: the brightest markers, not one speck).
    s.raw.carpetSamples = int(carpetY.size());
    if (!carpetY.empty()) {
        s.raw.carpetY = median(carpetY);
        s.raw.carpetBgr = {{median(carpetB), median(carpetG), median(carpetR)}};
    }
    std::vector<double> dotPeaks;
    for (auto &p : peaks)
        if (!p.empty())
            dotPeaks.push_back(median(p));
    s.raw.peakDots = int(dotPeaks.size());
    if (!dotPeaks.empty()) {
        const auto q = dotPeaks.begin()
            + std::ptrdiff_t(std::min(dotPeaks.size() - 1, std::size_t(ExposureControl::kPeakQuantile * double(dotPeaks.size()))));
        std::nth_element(dotPeaks.begin(), q, dotPeaks.end());
        s.raw.peak = *q;
    }
    return s;
}

OnlineColorUpdate::Step OnlineColorUpdate::step(Samples samples, double nextExposure)
{
    Step out;
    if (m_status.classes.size() != m_base.classes.size())
        return out;
    m_exposureNow = nextExposure > 0.0 ? nextExposure : samples.exposure;
    m_window.push_back(std::move(samples));
    while (int(m_window.size()) > kWindow)
        m_window.pop_front();
    ++m_status.updates;
    const double step = std::log1p(BrightnessModel::kLevelStep);
    double gainNow = std::pow(1.0 + BrightnessModel::kLevelStep, m_gainLevel);

    // 1. The overall gain, from the carpet's median brightness over the window (at the gain in use now).
    std::vector<Ycc> carpet;
    auto poolCarpet = [&] {
        carpet.clear();
        for (const Samples &s : m_window) {
            const double ratio = s.gain / gainNow * (m_exposureNow / s.exposure);
            for (const Ycc &c : s.carpet)
                carpet.push_back(std::abs(ratio - 1.0) < 1e-9 ? c : rescale(c, ratio));
        }
    };
    poolCarpet();
    if (int(carpet.size()) >= kMinCarpetSamples) {
        std::vector<double> y;
        y.reserve(carpet.size());
        for (const Ycc &c : carpet)
            y.push_back(c[0]);
        const double m = median(y);
        if (!m_referenceCarpetY) {
            m_referenceCarpetY = m;
        } else if (m > 0.0 && *m_referenceCarpetY > 0.0) {
            // Brighter than the reference by `ratio` at this gain: the light rose by that much.
            const double wanted = (std::log(m / *m_referenceCarpetY) + m_gainLevel * step) / step;
            const double delta = wanted - m_gainLevel;
            if (std::abs(delta) >= 1.0) {
                const int moveBy = std::clamp(int(std::lround(delta)), -kMaxGainLevels, kMaxGainLevels);
                const double lo = std::log(BrightnessModel::kMinGain) / step, hi = std::log(BrightnessModel::kMaxGain) / step;
                const int level = std::clamp(m_gainLevel + moveBy, int(std::ceil(lo)), int(std::floor(hi)));
                if (level != m_gainLevel) {
                    m_gainLevel = level;
                    ++m_status.gainMoves;
                    out.gainChanged = true;
                    gainNow = std::pow(1.0 + BrightnessModel::kLevelStep, m_gainLevel);
                    poolCarpet();
                }
            }
        }
    }
    m_status.gain = gainNow;

    // 2. Each class's box, toward its dots' shift, off the carpet. The dots'
    // readings at the gain in use now; a dot seen for the first time gets its
    // reference (what it would read had nothing drifted: now minus the class's offset).
    std::vector<std::vector<std::array<double, 3>>> shifts(m_base.classes.size()), readings(m_base.classes.size());
    for (const Samples &s : m_window) {
        const double ratio = s.gain / gainNow * (m_exposureNow / s.exposure);
        for (const Dot &d : s.dots) {
            if (d.classIndex < 0 || std::size_t(d.classIndex) >= m_base.classes.size())
                continue;
            const std::array<double, 3> v{{d.median[0] * ratio, 128.0 + (d.median[1] - 128.0) * ratio,
                                           128.0 + (d.median[2] - 128.0) * ratio}};
            const std::array<int, 3> &o = m_offset[std::size_t(d.classIndex)];
            auto it = m_reference.find(d.key);
            if (it == m_reference.end())
                it = m_reference.emplace(d.key, std::array<double, 3>{{v[0] - o[0], v[1] - o[1], v[2] - o[2]}}).first;
            shifts[std::size_t(d.classIndex)].push_back(
                {{v[0] - it->second[0], v[1] - it->second[1], v[2] - it->second[2]}});
            readings[std::size_t(d.classIndex)].push_back(v);
        }
    }
    const bool carpetKnown = int(carpet.size()) >= kMinCarpetSamples;
    m_status.maxCarpetShare = 0.0;
    for (std::size_t k = 0; k < m_base.classes.size(); ++k) {
        OnlineUpdateStatus::ClassMove &st = m_status.classes[k];
        st.samples = int(shifts[k].size());
        auto shareOf = [&](const std::array<int, 3> &off) {
            const ColorClass c = movedClass(k, off);
            return shareInside(carpet, c.low, c.high);
        };
        std::array<int, 3> chosen = m_offset[k];
        if (int(shifts[k].size()) < kMinDots || !carpetKnown) {
            if (!shifts[k].empty())
                ++m_status.starved;
        } else {
            std::array<int, 3> full = m_offset[k];
            bool wants = false;
            std::vector<double> v(shifts[k].size());
            for (std::size_t ch = 0; ch < 3; ++ch) {
                for (std::size_t i = 0; i < v.size(); ++i)
                    v[i] = shifts[k][i][ch];
                const int target = std::clamp(int(std::lround(median(v))), -kMaxOffset, kMaxOffset);
                const int d = target - m_offset[k][ch];
                if (std::abs(d) > kDeadband) {
                    full[ch] += std::clamp(d, -kMaxStep, kMaxStep);
                    wants = true;
                }
            }
            if (wants) {
                std::array<int, 3> half = m_offset[k];
                for (std::size_t ch = 0; ch < 3; ++ch)
                    half[ch] += (full[ch] - m_offset[k][ch]) / 2; // toward zero: a one-level step halves to none
                const double shareFull = shareOf(full), shareHalf = shareOf(half), shareNone = shareOf(m_offset[k]);
                if (shareFull <= kMaxCarpetShare) {
                    chosen = full;
                } else if (half != m_offset[k] && shareHalf <= kMaxCarpetShare) {
                    chosen = half;
                    ++m_status.shrunk;
                } else {
                    // Refused; and if the carpet has come into the box where it stands, the
                    // candidate holding the least of it.
                    ++m_status.refused;
                    if (shareNone > kMaxCarpetShare)
                        chosen = shareFull < shareHalf ? (shareFull < shareNone ? full : m_offset[k])
                                                       : (shareHalf < shareNone ? half : m_offset[k]);
                }
            }
        }
        if (chosen != m_offset[k]) {
            m_offset[k] = chosen;
            out.boxesChanged = true;
        }
        // The faces, out to the dots' 5 % / 95 % readings (and back in when they gather again).
        if (int(readings[k].size()) >= kMinDots && carpetKnown) {
            const ColorClass moved = movedClass(k, m_offset[k], Widening{});
            Widening next = m_widen[k];
            std::vector<double> v(readings[k].size());
            for (std::size_t ch = 0; ch < 3; ++ch) {
                for (std::size_t i = 0; i < v.size(); ++i)
                    v[i] = readings[k][i][ch];
                std::sort(v.begin(), v.end());
                const double q05 = v[v.size() / 20], q95 = v[v.size() - 1 - v.size() / 20];
                const int wantLow = std::clamp(int(std::ceil(moved.low[ch] - q05)) + kWidenMargin, 0, kMaxWiden);
                const int wantHigh = std::clamp(int(std::ceil(q95 - moved.high[ch])) + kWidenMargin, 0, kMaxWiden);
                auto toward = [](int now, int want) {
                    const int d = want - now;
                    return std::abs(d) > kDeadband ? now + std::clamp(d, -kMaxStep, kMaxStep) : now;
                };
                next.low[ch] = toward(next.low[ch], wantLow);
                next.high[ch] = toward(next.high[ch], wantHigh);
            }
            if (next != m_widen[k]) {
                const ColorClass c = movedClass(k, m_offset[k], next);
                if (shareInside(carpet, c.low, c.high) <= kMaxCarpetShare) {
                    m_widen[k] = next;
                    out.boxesChanged = true;
                } else {
                    ++m_status.refused;
                }
            }
        }
        st.offset = m_offset[k];
        st.widened = 0;
        for (std::size_t ch = 0; ch < 3; ++ch)
            st.widened = std::max({st.widened, m_widen[k].low[ch], m_widen[k].high[ch]});
        st.carpetShare = shareOf(m_offset[k]);
        m_status.maxCarpetShare = std::max(m_status.maxCarpetShare, st.carpetShare);
    }
    if (out.boxesChanged)
        ++m_status.boxMoves;
    return out;
}

OnlineColorUpdate::Step OnlineColorUpdate::frame(const cv::Mat &image, ImageFormat format,
                                                 const BrightnessModel::Tiles *gain, const DetectionFrame &d,
                                                 const CameraCalibration &calibration, const VisionConfig &config)
{
    std::optional<Samples> s = due(image, format, gain, d, calibration, config);
    return s ? step(std::move(*s)) : Step{};
}

std::optional<OnlineColorUpdate::Samples> OnlineColorUpdate::due(const cv::Mat &image, ImageFormat format,
                                                                 const BrightnessModel::Tiles *gain,
                                                                 const DetectionFrame &d,
                                                                 const CameraCalibration &calibration,
                                                                 const VisionConfig &config, double exposure,
                                                                 const std::array<double, 2> &balance)
{
    std::optional<Samples> out;
    const int every = std::max(1, config.onlineUpdateEvery_frames);
    if (++m_frames % std::uint64_t(every) == 0)
        out = sample(image, format, gain, d, calibration, config, exposure, balance);
    m_lastBall.reset();
    if (d.balls.size() == 1)
        m_lastBall = d.balls.front();
    return out;
}

} // namespace ssl::vision
