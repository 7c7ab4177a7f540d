#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace ssl::vision {

// A smooth brightness gain over one camera's image (issue 17: thresholds per
// region of the image where the lighting differs). Vignetting and the hall's
// lighting gradient make a dark corner's markers darker and greyer than the
// centre's; one YCrCb box per class cannot hold both without reaching other
// colours. The gain is fitted from the carpet's brightness (a cubic in the
// normalised pixel coordinates, robust to robots, lines and the carpet's own
// texture), and every pixel is divided by it before classification — the
// colour the same paint would have at the image's typical brightness — so
// the classes are calibrated and looked up in that normalised space.
// Applied per tile of kTileWidth × kTileHeight pixels (the segmenter's
// tiles) in steps of kLevelStep, each tile with 256-entry scale tables, so a
// pixel costs three byte look-ups more.
class BrightnessModel
{
public:
    static constexpr int kTerms = 10;              // 1, u, v, u², uv, v², u³, u²v, uv², v³
    static constexpr int kTileWidth = 16, kTileHeight = 8;
    static constexpr double kLevelStep = 0.015;    // relative step between quantised gains
    static constexpr double kMinGain = 0.2, kMaxGain = 3.0;

    BrightnessModel() = default; // the identity: no normalisation
    bool isIdentity() const { return m_width <= 0; }

    // Fits the gain to (x_px, y_px, brightness) samples of the carpet of a
    // width × height image; the gain is normalised to a median of 1 over
    // the samples. The identity for fewer than 2 × kTerms samples.
    static BrightnessModel fit(const std::vector<Eigen::Vector3d> &samples, int width, int height);
    // From stored coefficients (the thresholds file); width/height ≤ 0: identity.
    static BrightnessModel fromCoefficients(const std::array<double, kTerms> &c, int width, int height);

    int width() const { return m_width; }
    int height() const { return m_height; }
    const std::array<double, kTerms> &coefficients() const { return m_c; }
    double gainAt(double x_px, double y_px) const;
    // Lowest and highest gain over the image (at the tiles' centres).
    std::pair<double, double> range() const;

    // The per-tile tables for an image of this size (any size: coordinates
    // are scaled to the model's). scale(level): channel value → normalised
    // value; centred(level): the same about 128 (YUYV's U and V).
    struct Tiles
    {
        int cols = 0, rows = 0;
        std::vector<std::uint16_t> level; // per tile, row-major
        std::vector<std::array<std::uint8_t, 256>> scale, centred;
        bool empty() const { return level.empty(); }
        const std::uint8_t *scaleAt(int x, int y) const
        {
            return scale[level[std::size_t(y / kTileHeight) * std::size_t(cols) + std::size_t(x / kTileWidth)]].data();
        }
        const std::uint8_t *centredAt(int x, int y) const
        {
            return centred[level[std::size_t(y / kTileHeight) * std::size_t(cols) + std::size_t(x / kTileWidth)]]
                .data();
        }
    };
    Tiles tiles(int width, int height) const;

    // The normalised copy of a BGR (CV_8UC3) image, exactly as the segmenter
    // sees it (the same tiles and tables); `bgr` may be a crop of the image
    // the tiles are for, starting at `origin`. Empty tiles copy.
    static void normaliseBgr(const cv::Mat &bgr, cv::Mat &out, const Tiles &t, cv::Point origin = {0, 0});

    bool operator==(const BrightnessModel &o) const
    {
        return m_width == o.m_width && m_height == o.m_height && m_c == o.m_c;
    }
    bool operator!=(const BrightnessModel &o) const { return !(*this == o); }

private:
    static std::array<double, kTerms> terms(double u, double v);

    int m_width = 0, m_height = 0;
    std::array<double, kTerms> m_c{};
};

} // namespace ssl::vision
