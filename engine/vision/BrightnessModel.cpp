#include "vision/BrightnessModel.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <map>

namespace ssl::vision {

namespace {
constexpr int kFitRounds = 4;          // reweighted rounds: robots, lines and texture outliers drop out
constexpr double kOutlierMads = 2.5;   // a sample this many MADs off the fit is not the light
constexpr double kMinMad = 1.0;        // brightness units: a floor for a nearly perfect fit
} // namespace

std::array<double, BrightnessModel::kTerms> BrightnessModel::terms(double u, double v)
{
    return {{1.0, u, v, u * u, u * v, v * v, u * u * u, u * u * v, u * v * v, v * v * v}};
}

BrightnessModel BrightnessModel::fromCoefficients(const std::array<double, kTerms> &c, int width, int height)
{
    BrightnessModel m;
    if (width <= 0 || height <= 0)
        return m;
    m.m_width = width;
    m.m_height = height;
    m.m_c = c;
    return m;
}

BrightnessModel BrightnessModel::fit(const std::vector<Eigen::Vector3d> &samples, int width, int height)
{
    BrightnessModel m;
    if (int(samples.size()) < 2 * kTerms || width <= 0 || height <= 0)
        return m;
    const double hx = 0.5 * width, hy = 0.5 * height;
    const Eigen::Index n = Eigen::Index(samples.size());
    Eigen::MatrixXd A(n, kTerms);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto t = terms((samples[std::size_t(i)].x() - hx) / hx, (samples[std::size_t(i)].y() - hy) / hy);
        for (int k = 0; k < kTerms; ++k)
            A(i, k) = t[std::size_t(k)];
        b(i) = samples[std::size_t(i)].z();
    }
    std::vector<bool> use(samples.size(), true);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(kTerms);
    for (int round = 0; round < kFitRounds; ++round) {
        Eigen::Index used = 0;
        for (bool u : use)
            used += u;
        if (used < 2 * kTerms)
            break;
        Eigen::MatrixXd Au(used, kTerms);
        Eigen::VectorXd bu(used);
        for (Eigen::Index i = 0, r = 0; i < n; ++i)
            if (use[std::size_t(i)]) {
                Au.row(r) = A.row(i);
                bu(r++) = b(i);
            }
        c = Au.colPivHouseholderQr().solve(bu);
        const Eigen::VectorXd res = A * c - b;
        std::vector<double> absRes(static_cast<std::size_t>(n));
        for (Eigen::Index i = 0; i < n; ++i)
            absRes[std::size_t(i)] = std::abs(res(i));
        std::vector<double> sorted = absRes;
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
        const double mad = std::max(kMinMad, sorted[sorted.size() / 2]);
        for (Eigen::Index i = 0; i < n; ++i)
            use[std::size_t(i)] = absRes[std::size_t(i)] <= kOutlierMads * 1.4826 * mad;
    }
    // Normalise to a median gain of 1 over the samples' places.
    std::vector<double> fitted(static_cast<std::size_t>(n));
    const Eigen::VectorXd f = A * c;
    for (Eigen::Index i = 0; i < n; ++i)
        fitted[std::size_t(i)] = f(i);
    std::nth_element(fitted.begin(), fitted.begin() + std::ptrdiff_t(fitted.size() / 2), fitted.end());
    const double median = fitted[fitted.size() / 2];
    if (!(median > 0.0))
        return m;
    m.m_width = width;
    m.m_height = height;
    for (int k = 0; k < kTerms; ++k)
        m.m_c[std::size_t(k)] = c(k) / median;
    return m;
}

double BrightnessModel::gainAt(double x_px, double y_px) const
{
    if (isIdentity())
        return 1.0;
    const double hx = 0.5 * m_width, hy = 0.5 * m_height;
    const auto t = terms((x_px - hx) / hx, (y_px - hy) / hy);
    double g = 0.0;
    for (int k = 0; k < kTerms; ++k)
        g += m_c[std::size_t(k)] * t[std::size_t(k)];
    return std::clamp(g, kMinGain, kMaxGain);
}

std::pair<double, double> BrightnessModel::range() const
{
    if (isIdentity())
        return {1.0, 1.0};
    double lo = 1e9, hi = -1e9;
    for (int y = kTileHeight / 2; y < m_height; y += kTileHeight)
        for (int x = kTileWidth / 2; x < m_width; x += kTileWidth) {
            const double g = gainAt(x, y);
            lo = std::min(lo, g), hi = std::max(hi, g);
        }
    return {lo, hi};
}

BrightnessModel::Tiles BrightnessModel::tiles(int width, int height) const
{
    Tiles t;
    if (isIdentity() || width <= 0 || height <= 0)
        return t;
    t.cols = (width + kTileWidth - 1) / kTileWidth;
    t.rows = (height + kTileHeight - 1) / kTileHeight;
    t.level.resize(std::size_t(t.cols) * std::size_t(t.rows));
    const double sx = double(m_width) / width, sy = double(m_height) / height;
    const double step = std::log1p(kLevelStep);
    std::map<int, std::uint16_t> used; // quantised log-gain → table index
    for (int ty = 0; ty < t.rows; ++ty)
        for (int tx = 0; tx < t.cols; ++tx) {
            const double cx = std::min(width - 1.0, tx * kTileWidth + 0.5 * (kTileWidth - 1));
            const double cy = std::min(height - 1.0, ty * kTileHeight + 0.5 * (kTileHeight - 1));
            const int q = int(std::lround(std::log(gainAt(cx * sx, cy * sy)) / step));
            auto it = used.find(q);
            if (it == used.end()) {
                it = used.emplace(q, std::uint16_t(t.scale.size())).first;
                const double inv = 1.0 / std::exp(q * step);
                std::array<std::uint8_t, 256> s{}, c{};
                for (int v = 0; v < 256; ++v) {
                    s[std::size_t(v)] = std::uint8_t(std::clamp(std::lround(v * inv), 0L, 255L));
                    c[std::size_t(v)] = std::uint8_t(std::clamp(std::lround(128.0 + (v - 128.0) * inv), 0L, 255L));
                }
                t.scale.push_back(s);
                t.centred.push_back(c);
            }
            t.level[std::size_t(ty) * std::size_t(t.cols) + std::size_t(tx)] = it->second;
        }
    return t;
}

void BrightnessModel::normaliseBgr(const cv::Mat &bgr, cv::Mat &out, const Tiles &t, cv::Point origin)
{
    CV_Assert(bgr.type() == CV_8UC3);
    if (t.empty()) {
        bgr.copyTo(out);
        return;
    }
    out.create(bgr.rows, bgr.cols, CV_8UC3);
    for (int y = 0; y < bgr.rows; ++y) {
        const std::uint8_t *p = bgr.ptr<std::uint8_t>(y);
        std::uint8_t *o = out.ptr<std::uint8_t>(y);
        for (int x = 0; x < bgr.cols; ++x, p += 3, o += 3) {
            const std::uint8_t *s = t.scaleAt(x + origin.x, y + origin.y);
            o[0] = s[p[0]], o[1] = s[p[1]], o[2] = s[p[2]];
        }
    }
}

} // namespace ssl::vision
