#include "vision/AutoColorCalibrator.h"

#include "vision/ToleranceInterval.h"

#include "core/RobotSpec.h"

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace ssl::vision {

namespace {

constexpr int kCarpetCells = 4;              // carpet estimated per cell of a 4 × 4 grid over the image
constexpr int kHistBin = 4;                  // DN per (Cr, Cb) histogram bin
constexpr int kHistBins = 256 / kHistBin;
constexpr int kCarpetStep_px = 3;            // pixel stride of the carpet histogram
constexpr double kCarpetRadius_dn = 12.0;    // chroma distance from the peak that is still carpet
constexpr double kMinCarpetSigma_dn = 1.5;
constexpr double kMinChroma_dn = 14.0;       // chroma from grey: black tops, white lines, grey walls lie below
constexpr double kCarpetMahalanobis = 5.0;   // a candidate is this many carpet spreads away (Y, Cr, Cb) …
constexpr double kMinCarpetDistance_dn = 8.0; // … and at least this far in chroma
constexpr double kCarpetFloorY_dn2 = 4.0, kCarpetFloorC_dn2 = 2.25; // variance floors of the carpet model
constexpr double kMinDotRatio = 0.3;         // blob area over a 20 mm dot's there …
constexpr double kMaxDotRatio = 2.6;         // … and over a 25 mm centre dot's
constexpr double kSplitRatio = 1.5;          // above this × a centre dot: two touching dots
constexpr int kMaxSamplesPerBlob = 64;
constexpr double kMarkerRing_m = 0.065;      // SSL dots from the centre
constexpr double kRingTolerance_m = 0.015;
constexpr double kFrontGapMin_deg = 95.0, kFrontGapMax_deg = 135.0; // nominal 114.8°
constexpr double kRearGapMin_deg = 45.0, kRearGapMax_deg = 85.0;    // nominal 65.1°
constexpr double kThesisTolerance_m = 0.012;
constexpr double kThesisIsolation_m = 0.09;  // nothing else this close to a thesis pair's blobs
constexpr double kPairChromaDistance_dn = 20.0;
constexpr double kBallClearance_m = 0.15;    // a ball candidate this far from every robot centre
constexpr double kMinBallRatio = 0.4, kMaxBallRatio = 2.0;
constexpr double kBallHue_dn = 10.0;
constexpr std::size_t kMaxLoose = 20000;    // blobs with no role kept for seeds to recruit
constexpr double kMinSeedCentreRatio = 0.5; // a robot seed's blob: at least half a centre dot's area there
constexpr double kSeedChroma_dn = 15.0;      // a seed recruits blobs this close to its chroma
constexpr int kMinBallBlobs = 3;             // the ball's colour cluster: at least this many frames' candidates …
constexpr double kMinBallShare = 0.2;        // … and this share of them         // orange: Cr above and Cb below grey by this much
constexpr int kBackgroundStep = 11;          // every 11th non-candidate pixel is a negative sample
constexpr std::size_t kMaxBackground = 600000, kMaxCarpet = 200000;
constexpr double kSameColor_dn = 25.0;       // two k-means centres closer than this are one colour
constexpr double kLowQuantile = 0.005, kHighQuantile = 0.995;
constexpr int kMarginY_dn = 16, kMarginChroma_dn = 8;
constexpr double kMaxLoss = 0.05;            // a box gives up at most 5 % of its samples to shut others out
constexpr double kLossWeight = 4.0;
constexpr double kMaxBlobLoss = 0.01;        // … and cuts out at most 1 % of its dots (more than half of a dot's samples) …
constexpr double kBlobLossWeight = 20.0;     // … each of which costs as much as 20× its share of the foreign samples
constexpr double kMaxRobotLoss = 0.05;       // … and at most 5 % of one robot's dots of the class (a robot seen on 19 or fewer: none)
constexpr double kToleranceCoverage = 0.99;  // the box starts as wide as an interval that holds 99 % of the class's pixels …
constexpr double kToleranceConfidence = 0.95; // … with 95 % confidence, from the dots seen (ToleranceInterval)
constexpr double kBrightnessWeight = 0.25;   // Y against chroma when a widening meets another class's
constexpr int kLayerGrid = 8;                // points per channel a widening's layer is judged on …
constexpr double kRivalShare = 0.3;          // … and it stops where more than this share of them is nearer another class
constexpr double kAllowedForeign = 0.001;    // foreign samples inside a box, per own sample …
constexpr double kAllowedBackground = 2e-5;  // … plus this fraction of the background's (~5 stray pixels a frame)
constexpr int kFootprintStep_px = 16;
constexpr int kRim_px = 2;                  // the ring around a blob its surround is read from
constexpr double kRimQuantile = 0.3;        // at least this much of the ring …
constexpr double kDarkTop = 0.7;            // … darker than this × the local carpet's Y …
constexpr double kDarkRim = 0.6;            // … and than this × the blob's own mean Y: a dot on a robot's top
constexpr int kMinPatterns = 3;
constexpr int kRobotIndexBits = 16;          // CandidateBlob::robot: frame << 16 | the centre's index in its frame
constexpr int kSeedRobot = 1 << 30;          // CandidateBlob::robot of a seed's dots: this + the seed's index
constexpr int kGainCellsX = 24, kGainCellsY = 18; // the brightness fit's grid (~32 px cells at 780 × 580)
constexpr int kGainStep_px = 2;
constexpr int kMinGainCellPixels = 40;             // of the cell's dominant chroma
constexpr std::int64_t kFewPixels = 200;
constexpr double kWeakSeparation = 2.0;
constexpr double kOverlapWarning = 0.01;

using Sample = AutoColorCalibrator::Sample;
using Blob = AutoColorCalibrator::CandidateBlob;
using Role = AutoColorCalibrator::Role;

struct Box
{
    std::array<int, 3> lo{{0, 0, 0}}, hi{{255, 255, 255}};
    bool contains(const Sample &s) const
    {
        return s.y >= lo[0] && s.y <= hi[0] && s.cr >= lo[1] && s.cr <= hi[1] && s.cb >= lo[2] && s.cb <= hi[2];
    }
};

inline int channel(const Sample &s, int c) { return c == 0 ? s.y : c == 1 ? s.cr : s.cb; }

struct Stats
{
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    std::int64_t n = 0;
};

Stats statsOf(const std::vector<Sample> &v)
{
    Stats s;
    s.n = std::int64_t(v.size());
    if (v.empty())
        return s;
    for (const Sample &p : v)
        s.mean += Eigen::Vector3d(p.y, p.cr, p.cb);
    s.mean /= double(v.size());
    for (const Sample &p : v) {
        const Eigen::Vector3d d = Eigen::Vector3d(p.y, p.cr, p.cb) - s.mean;
        s.cov += d * d.transpose();
    }
    s.cov /= double(v.size());
    return s;
}

// Distance of the means over the sum of the spreads along the line joining them.
double separation(const Stats &a, const Stats &b)
{
    const Eigen::Vector3d d = a.mean - b.mean;
    const double dist = d.norm();
    if (dist <= 0.0)
        return 0.0;
    const Eigen::Vector3d u = d / dist;
    const double sa = std::sqrt(std::max(0.0, u.dot(a.cov * u))), sb = std::sqrt(std::max(0.0, u.dot(b.cov * u)));
    return dist / std::max(1e-6, sa + sb);
}

int quantileOf(std::vector<int> &v, double q)
{
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

// A box from a class's samples, shrunk (greedily, one face at a time, using
// per-channel histograms) until it holds hardly any foreign samples.
// The box starts as the samples' percentiles ± a margin, widened to a
// tolerance interval of the class's dots: their means spread between robots
// (paint) and over the image (light), and a class seen on few dots has seen
// little of that spread, so the interval (mean of the dot means ± k · the
// spread of a pixel, k from the number of dots) is wider the fewer they are.
// `blobOf` gives each own sample's blob, `groupOf` each blob's robot (-1 for
// none): a face move that would cut whole dots out (more than half a blob's
// samples) costs far more than one that trims pixels off many, and may cut
// out at most 1 % of the class's dots and at most kMaxRobotLoss of any one
// robot's — marker paint varies per robot, and a robot whose paint lies at
// the edge of the class would otherwise be lost on every frame while the box
// still holds 99 % of the dots.
// The samples' percentiles ± a margin: the part of colour space a class has
// been seen in.
Box quantileBox(const std::vector<Sample> &own)
{
    Box box;
    if (own.empty())
        return box;
    std::vector<int> v(own.size());
    for (int c = 0; c < 3; ++c) {
        for (std::size_t i = 0; i < own.size(); ++i)
            v[i] = channel(own[i], c);
        const int margin = c == 0 ? kMarginY_dn : kMarginChroma_dn;
        box.lo[std::size_t(c)] = std::max(0, quantileOf(v, kLowQuantile) - margin);
        box.hi[std::size_t(c)] = std::min(255, quantileOf(v, kHighQuantile) + margin);
    }
    return box;
}

bool intersects(const Box &a, const Box &b)
{
    for (std::size_t c = 0; c < 3; ++c)
        if (a.lo[c] > b.hi[c] || b.lo[c] > a.hi[c] || a.lo[c] > a.hi[c])
            return false;
    return true;
}

// The box a class's dots reach: the percentile box widened to a tolerance
// interval of the dots (see makeBox).
Box reachBox(const std::vector<Sample> &own, const std::vector<int> &blobOf, const std::vector<Eigen::Vector3d> &blobMean)
{
    Box box = quantileBox(own);
    int blobs = 0;
    for (int b : blobOf)
        blobs = std::max(blobs, b + 1);
    std::vector<int> blobTotal(std::size_t(blobs), 0);
    for (int b : blobOf)
        ++blobTotal[std::size_t(b)];
    const double k = ToleranceInterval::factor(blobs, kToleranceCoverage, kToleranceConfidence);
    for (int c = 0; c < 3 && std::isfinite(k); ++c) {
        // Between dots: their whole areas' means (a small or blurred dot far
        // out in the image is all rim, part robot top); within: the interior
        // samples about their own dot's mean.
        std::vector<double> inner(std::size_t(blobs), 0.0);
        for (std::size_t i = 0; i < own.size(); ++i)
            inner[std::size_t(blobOf[i])] += channel(own[i], c);
        double grand = 0.0;
        for (int b = 0; b < blobs; ++b) {
            inner[std::size_t(b)] /= std::max(1, blobTotal[std::size_t(b)]);
            grand += blobMean[std::size_t(b)][c];
        }
        grand /= blobs;
        double between = 0.0, within = 0.0;
        for (int b = 0; b < blobs; ++b)
            between += std::pow(blobMean[std::size_t(b)][c] - grand, 2);
        between /= blobs - 1;
        for (std::size_t i = 0; i < own.size(); ++i)
            within += std::pow(channel(own[i], c) - inner[std::size_t(blobOf[i])], 2);
        within /= std::max<double>(1.0, double(own.size()) - blobs);
        const double half = k * std::sqrt(between + within);
        box.lo[std::size_t(c)] = std::clamp(int(std::floor(grand - half)), 0, box.lo[std::size_t(c)]);
        box.hi[std::size_t(c)] = std::clamp(int(std::ceil(grand + half)), box.hi[std::size_t(c)], 255);
    }
    return box;
}

// Another class's reach, for the widening: its box and mean.
struct Rival
{
    Box reach;
    Eigen::Vector3d mean;
};

// Distance in colour with brightness down-weighted: the light over the
// image moves a dot's Y far more than its chroma.
double colourDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return std::hypot(kBrightnessWeight * (a[0] - b[0]), a[1] - b[1], a[2] - b[2]);
}

Box makeBox(const std::vector<Sample> &own, const std::vector<int> &blobOf, const std::vector<Eigen::Vector3d> &blobMean,
            const std::vector<int> &groupOf, const Eigen::Vector3d &mean, const std::vector<Rival> &rivals,
            const std::vector<const std::vector<Sample> *> &foreign, std::size_t backgroundSets, double allowedBackground)
{
    Box box = quantileBox(own);
    const Box target = reachBox(own, blobOf, blobMean);
    const std::array<int, 3> tlo = target.lo, thi = target.hi;
    int blobs = 0;
    for (int b : blobOf)
        blobs = std::max(blobs, b + 1);
    std::vector<int> blobTotal(std::size_t(blobs), 0), blobKept(std::size_t(blobs), 0);
    for (int b : blobOf)
        ++blobTotal[std::size_t(b)];
    // Robots: each blob's dense group index, the group's blob count and allowance.
    std::vector<int> group(std::size_t(blobs), -1);
    std::vector<int> groupBlobs;
    {
        std::map<int, int> dense;
        for (int b = 0; b < blobs && b < int(groupOf.size()); ++b)
            if (groupOf[std::size_t(b)] >= 0) {
                const auto it = dense.emplace(groupOf[std::size_t(b)], int(dense.size())).first;
                group[std::size_t(b)] = it->second;
            }
        groupBlobs.assign(dense.size(), 0);
        for (int b = 0; b < blobs; ++b)
            if (group[std::size_t(b)] >= 0 && blobTotal[std::size_t(b)] > 0)
                ++groupBlobs[std::size_t(group[std::size_t(b)])];
    }
    std::vector<int> groupAllowed(groupBlobs.size());
    for (std::size_t g = 0; g < groupBlobs.size(); ++g)
        groupAllowed[g] = int(std::floor(kMaxRobotLoss * groupBlobs[g]));

    std::vector<Sample> pos, neg;
    std::vector<bool> negClass; // a sample of another class (else background)
    std::vector<int> posBlob;
    for (std::size_t i = 0; i < own.size(); ++i)
        if (box.contains(own[i])) {
            pos.push_back(own[i]);
            posBlob.push_back(blobOf[i]);
            ++blobKept[std::size_t(blobOf[i])];
        }
    auto isLost = [&](int b, int kept) { return 2 * kept < blobTotal[std::size_t(b)]; };
    int lostBlobs = 0;
    std::vector<int> groupLost(groupBlobs.size(), 0);
    for (int b = 0; b < blobs; ++b)
        if (blobTotal[std::size_t(b)] > 0 && isLost(b, blobKept[std::size_t(b)])) {
            ++lostBlobs;
            if (group[std::size_t(b)] >= 0)
                ++groupLost[std::size_t(group[std::size_t(b)])];
        }
    for (std::size_t f = 0; f < foreign.size(); ++f)
        for (const Sample &s : *foreign[f])
            if (box.contains(s))
                neg.push_back(s), negClass.push_back(f >= backgroundSets);
    // Stray background pixels are allowed a few a frame; another class's
    // pixels are not: its samples are few (a ball's ~150), and the
    // background's allowance would let a class take a tenth of the ball.
    // Once the background is within its allowance, the moves are judged on
    // the other classes' samples alone (not to trim more carpet than before).
    bool onlyClasses = false;
    auto tooMany = [&] {
        const double classes = double(std::count(negClass.begin(), negClass.end(), true));
        const double bg = double(neg.size()) - classes, allowed = kAllowedForeign * double(pos.size());
        onlyClasses = bg <= allowed + allowedBackground;
        return !onlyClasses || classes > allowed;
    };
    const double total = double(own.size());
    double lost = 0.0;
    const double blobCount = std::max(1, blobs);
    std::vector<int> kept, keptGroupLost;
    while (!neg.empty() && tooMany()) {
        std::array<std::array<int, 256>, 3> hn{};
        std::array<std::array<std::vector<int>, 256>, 3> at; // own samples (indices into pos) per channel value
        for (std::size_t i = 0; i < pos.size(); ++i)
            for (int c = 0; c < 3; ++c)
                at[std::size_t(c)][std::size_t(channel(pos[i], c))].push_back(int(i));
        double counted = 0.0;
        for (std::size_t i = 0; i < neg.size(); ++i) {
            if (onlyClasses && !negClass[i])
                continue;
            ++counted;
            for (int c = 0; c < 3; ++c)
                ++hn[std::size_t(c)][std::size_t(channel(neg[i], c))];
        }
        double best = 0.0;
        int bestC = -1, bestTo = 0;
        bool bestLow = true;
        for (int c = 0; c < 3; ++c) {
            const auto &n = hn[std::size_t(c)];
            const int lo = box.lo[std::size_t(c)], hi = box.hi[std::size_t(c)];
            for (const bool low : {true, false}) {
                kept = blobKept;
                keptGroupLost = groupLost;
                int rp = 0, rn = 0, newlyLost = 0;
                bool robotLost = false;
                for (int v = low ? lo : hi; low ? v < hi : v > lo; v += low ? 1 : -1) { // the face moves past v
                    for (int i : at[std::size_t(c)][std::size_t(v)]) {
                        const int b = posBlob[std::size_t(i)];
                        const bool was = isLost(b, kept[std::size_t(b)]);
                        --kept[std::size_t(b)];
                        if (!was && isLost(b, kept[std::size_t(b)])) {
                            ++newlyLost;
                            const int g = group[std::size_t(b)];
                            if (g >= 0 && ++keptGroupLost[std::size_t(g)] > groupAllowed[std::size_t(g)])
                                robotLost = true;
                        }
                    }
                    rp += int(at[std::size_t(c)][std::size_t(v)].size()), rn += n[std::size_t(v)];
                    if (robotLost || (lost + rp) / total > kMaxLoss
                        || double(lostBlobs + newlyLost) / blobCount > kMaxBlobLoss)
                        break;
                    const double score = double(rn) / counted - kLossWeight * double(rp) / total
                                         - kBlobLossWeight * double(newlyLost) / blobCount;
                    if (score > best)
                        best = score, bestC = c, bestTo = low ? v + 1 : v - 1, bestLow = low;
                }
            }
        }
        if (bestC < 0)
            break; // nothing more is worth its loss
        (bestLow ? box.lo : box.hi)[std::size_t(bestC)] = bestTo;
        const std::size_t before = pos.size();
        std::size_t w = 0;
        for (std::size_t i = 0; i < pos.size(); ++i) {
            if (box.contains(pos[i])) {
                pos[w] = pos[i], posBlob[w] = posBlob[i], ++w;
                continue;
            }
            const int b = posBlob[i];
            const bool was = isLost(b, blobKept[std::size_t(b)]);
            --blobKept[std::size_t(b)];
            if (!was && isLost(b, blobKept[std::size_t(b)])) {
                ++lostBlobs;
                if (group[std::size_t(b)] >= 0)
                    ++groupLost[std::size_t(group[std::size_t(b)])];
            }
        }
        pos.resize(w), posBlob.resize(w);
        std::size_t stay = 0;
        for (std::size_t i = 0; i < neg.size(); ++i)
            if (box.contains(neg[i]))
                neg[stay] = neg[i], negClass[stay] = negClass[i], ++stay;
        neg.resize(stay), negClass.resize(stay);
        lost += double(before - pos.size());
    }
    // Then the widening, after the shrinking (which must not pay for it in
    // what the class was seen in): a guess where the class was not seen. A
    // face moves out one value at a time and stops at the first layer that
    // holds another class's sample or has a background one within the
    // margins around it, or where more than kRivalShare of the layer
    // inside another class's reach is nearer that class (whose guess it is
    // as much).
    // It keeps the percentile box's margin clear of them too: the carpet
    // and the tops seen at calibration are not all the light will show.
    Box ahead = target;
    for (std::size_t c = 0; c < 3; ++c) {
        const int m = c == 0 ? kMarginY_dn : kMarginChroma_dn;
        ahead.lo[c] = std::max(0, ahead.lo[c] - m), ahead.hi[c] = std::min(255, ahead.hi[c] + m);
    }
    std::vector<Sample> outside, outsideClasses; // background / other classes' samples the widening could take or come near
    for (std::size_t f = 0; f < foreign.size(); ++f)
        for (const Sample &s : *foreign[f])
            if (ahead.contains(s) && !box.contains(s))
                (f < backgroundSets ? outside : outsideClasses).push_back(s);
    for (std::size_t c = 0; c < 3; ++c)
        for (const bool low : {true, false}) {
            const int to = low ? tlo[c] : thi[c];
            for (int v = low ? box.lo[c] - 1 : box.hi[c] + 1; low ? v >= to : v <= to; v += low ? -1 : 1) {
                Box layer0 = box; // the layer and the margin around it
                for (std::size_t ch = 0; ch < 3; ++ch) {
                    const int m = ch == 0 ? kMarginY_dn : kMarginChroma_dn;
                    if (ch == c)
                        layer0.lo[c] = low ? v - m : v, layer0.hi[c] = low ? v : v + m;
                    else
                        layer0.lo[ch] -= m, layer0.hi[ch] += m;
                }
                Box bare = box;
                bare.lo[c] = bare.hi[c] = v;
                bool theirs = std::any_of(outside.begin(), outside.end(), [&](const Sample &s) { return layer0.contains(s); })
                              || std::any_of(outsideClasses.begin(), outsideClasses.end(),
                                             [&](const Sample &s) { return bare.contains(s); });
                for (const Rival &rival : rivals) {
                    Box layer = box;
                    layer.lo[c] = layer.hi[c] = v;
                    if (!intersects(layer, rival.reach))
                        continue;
                    const std::size_t c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                    const int lo1 = std::max(layer.lo[c1], rival.reach.lo[c1]), hi1 = std::min(layer.hi[c1], rival.reach.hi[c1]);
                    const int lo2 = std::max(layer.lo[c2], rival.reach.lo[c2]), hi2 = std::min(layer.hi[c2], rival.reach.hi[c2]);
                    int nearer = 0, all = 0;
                    for (int i = 0; i < kLayerGrid; ++i)
                        for (int j = 0; j < kLayerGrid; ++j) {
                            Eigen::Vector3d p;
                            p[int(c)] = v;
                            p[int(c1)] = lo1 + (hi1 - lo1) * (i + 0.5) / kLayerGrid;
                            p[int(c2)] = lo2 + (hi2 - lo2) * (j + 0.5) / kLayerGrid;
                            nearer += colourDistance(p, rival.mean) < colourDistance(p, mean);
                            ++all;
                        }
                    theirs = theirs || nearer > kRivalShare * all;
                }
                if (theirs)
                    break;
                (low ? box.lo : box.hi)[c] = v;
            }
        }
    return box;
}

// 2-means (or 3) on blobs' chroma; returns the cluster index per blob and the centres.
std::vector<int> kmeans(const std::vector<const Blob *> &blobs, int k, std::vector<Eigen::Vector2d> &centres)
{
    centres.clear();
    std::vector<int> labels(blobs.size(), 0);
    if (int(blobs.size()) < k) {
        Eigen::Vector2d m = Eigen::Vector2d::Zero();
        for (const Blob *b : blobs)
            m += Eigen::Vector2d(b->cr, b->cb);
        centres.push_back(blobs.empty() ? m : Eigen::Vector2d(m / double(blobs.size())));
        return labels;
    }
    cv::Mat data(int(blobs.size()), 2, CV_32F), lab, cen;
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        data.at<float>(int(i), 0) = float(blobs[i]->cr);
        data.at<float>(int(i), 1) = float(blobs[i]->cb);
    }
    cv::setRNGSeed(17); // deterministic
    cv::kmeans(data, k, lab, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.1), 5,
               cv::KMEANS_PP_CENTERS, cen);
    for (int i = 0; i < k; ++i)
        centres.emplace_back(cen.at<float>(i, 0), cen.at<float>(i, 1));
    for (std::size_t i = 0; i < blobs.size(); ++i)
        labels[i] = lab.at<int>(int(i));
    return labels;
}

double minCentreDistance(const std::vector<Eigen::Vector2d> &c)
{
    double d = 1e9;
    for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t j = i + 1; j < c.size(); ++j)
            d = std::min(d, (c[i] - c[j]).norm());
    return d;
}

// Drops blobs whose chroma is far from the class's median (a mis-named dot, a fringe).
void dropOutliers(std::vector<const Blob *> &v)
{
    if (v.size() < 5)
        return;
    std::vector<double> cr, cb;
    for (const Blob *b : v)
        cr.push_back(b->cr), cb.push_back(b->cb);
    auto med = [](std::vector<double> x) {
        std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
        return x[x.size() / 2];
    };
    const Eigen::Vector2d m(med(cr), med(cb));
    std::vector<double> d;
    for (const Blob *b : v)
        d.push_back((Eigen::Vector2d(b->cr, b->cb) - m).norm());
    const double limit = std::max(10.0, 3.0 * 1.4826 * med(d));
    std::vector<const Blob *> kept;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (d[i] <= limit)
            kept.push_back(v[i]);
    v = std::move(kept);
}

std::array<std::uint8_t, 3> displayOf(const QString &name)
{
    if (name == classnames::ball())
        return {{255, 128, 0}};
    if (name == classnames::blue())
        return {{32, 96, 255}};
    if (name == classnames::yellow())
        return {{255, 255, 0}};
    if (name == classnames::pink())
        return {{255, 64, 192}};
    if (name == classnames::green())
        return {{64, 255, 96}};
    return {{144, 32, 192}};
}

double bilinear(const cv::Mat &grid, const Eigen::Vector2d &px)
{
    const double gx = std::clamp(px.x() / kFootprintStep_px, 0.0, double(grid.cols - 1));
    const double gy = std::clamp(px.y() / kFootprintStep_px, 0.0, double(grid.rows - 1));
    const int i = std::min(int(gx), std::max(0, grid.cols - 2)), j = std::min(int(gy), std::max(0, grid.rows - 2));
    const int i1 = std::min(i + 1, grid.cols - 1), j1 = std::min(j + 1, grid.rows - 1);
    const double fx = gx - i, fy = gy - j;
    const double a = grid.at<double>(j, i) * (1 - fx) + grid.at<double>(j, i1) * fx;
    const double b = grid.at<double>(j1, i) * (1 - fx) + grid.at<double>(j1, i1) * fx;
    return a * (1 - fy) + b * fy;
}

} // namespace

AutoColorCalibrator::AutoColorCalibrator(const CameraCalibration &calibration, const Options &options)
    : m_calibration(calibration), m_options(options)
{
    const auto &k = calibration.intrinsics();
    if (!calibration.isValid())
        return;
    const int cols = (k.width_px - 1) / kFootprintStep_px + 2, rows = (k.height_px - 1) / kFootprintStep_px + 2;
    m_footTop.create(rows, cols, CV_64F);
    m_footBall.create(rows, cols, CV_64F);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const Eigen::Vector2d px(i * kFootprintStep_px, j * kFootprintStep_px);
            m_footTop.at<double>(j, i) = calibration.pixelFootprint_m2(px, options.config.robotHeight_m);
            m_footBall.at<double>(j, i) = calibration.pixelFootprint_m2(px, options.config.ballRadius_m);
        }
}

bool AutoColorCalibrator::addFrame(const cv::Mat &bgr, QString *error)
{
    const auto &k = m_calibration.intrinsics();
    if (!m_calibration.isValid()) {
        if (error)
            *error = QStringLiteral("the camera calibration has no pose: blob sizes and pattern distances need one");
        return false;
    }
    if (bgr.type() != CV_8UC3 || bgr.cols != k.width_px || bgr.rows != k.height_px) {
        if (error)
            *error = QStringLiteral("frame is %1x%2 (type %3); the calibration is for %4x%5 BGR")
                         .arg(bgr.cols)
                         .arg(bgr.rows)
                         .arg(bgr.type())
                         .arg(k.width_px)
                         .arg(k.height_px);
        return false;
    }
    const int W = bgr.cols, H = bgr.rows;
    cv::Mat ycc;
    // 0. The camera's brightness over the image, from the first frame's
    // carpet; every frame is normalised by it, as vision will see it.
    if (m_frames == 0 && m_options.brightnessModel) {
        cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
        m_brightness = fitBrightness(ycc);
        m_gainTiles = m_brightness.tiles(W, H);
    }
    if (!m_gainTiles.empty()) {
        BrightnessModel::normaliseBgr(bgr, m_normalised, m_gainTiles);
        cv::cvtColor(m_normalised, ycc, cv::COLOR_BGR2YCrCb);
    } else {
        cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
    }

    // 1. The carpet per cell: the (Cr, Cb) histogram's peak and the spread around it.
    struct Carpet
    {
        double cr = 128, cb = 128, sigma = kMinCarpetSigma_dn, y = 128;
        Eigen::Vector3d mean = Eigen::Vector3d(128, 128, 128);
        Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity(); // of the (Y, Cr, Cb) covariance
    };
    std::array<Carpet, kCarpetCells * kCarpetCells> carpet;
    for (int cy = 0; cy < kCarpetCells; ++cy)
        for (int cx = 0; cx < kCarpetCells; ++cx) {
            const int x0 = cx * W / kCarpetCells, x1 = (cx + 1) * W / kCarpetCells;
            const int y0 = cy * H / kCarpetCells, y1 = (cy + 1) * H / kCarpetCells;
            std::vector<int> hist(kHistBins * kHistBins, 0);
            for (int y = y0; y < y1; y += kCarpetStep_px) {
                const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                for (int x = x0; x < x1; x += kCarpetStep_px)
                    ++hist[std::size_t((row[x][1] / kHistBin) * kHistBins + row[x][2] / kHistBin)];
            }
            const int peak = int(std::max_element(hist.begin(), hist.end()) - hist.begin());
            Eigen::Vector2d c((peak / kHistBins + 0.5) * kHistBin, (peak % kHistBins + 0.5) * kHistBin);
            // Refine: mean and RMS spread of the pixels near the peak (twice).
            double sigma = kCarpetRadius_dn, carpetY = 128.0;
            for (int pass = 0; pass < 2; ++pass) {
                Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                double sq = 0.0, sy = 0.0;
                int n = 0;
                for (int y = y0; y < y1; y += kCarpetStep_px) {
                    const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                    for (int x = x0; x < x1; x += kCarpetStep_px) {
                        const Eigen::Vector2d v(row[x][1], row[x][2]);
                        const double d = (v - c).norm();
                        if (d <= kCarpetRadius_dn)
                            sum += v, sq += d * d, sy += row[x][0], ++n;
                    }
                }
                if (n == 0)
                    break;
                c = sum / n;
                sigma = std::max(kMinCarpetSigma_dn, std::sqrt(sq / n));
                carpetY = sy / n;
            }
            Carpet &cell = carpet[std::size_t(cy * kCarpetCells + cx)];
            cell.cr = c.x(), cell.cb = c.y(), cell.sigma = sigma, cell.y = carpetY;
            // The carpet's spread in all three channels (its texture is mostly brightness).
            Eigen::Vector3d m3 = Eigen::Vector3d::Zero();
            Eigen::Matrix3d c3 = Eigen::Matrix3d::Zero();
            int n3 = 0;
            for (int y = y0; y < y1; y += kCarpetStep_px) {
                const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                for (int x = x0; x < x1; x += kCarpetStep_px)
                    if (std::hypot(row[x][1] - c.x(), row[x][2] - c.y()) <= kCarpetRadius_dn) {
                        const Eigen::Vector3d v(row[x][0], row[x][1], row[x][2]);
                        m3 += v, c3 += v * v.transpose(), ++n3;
                    }
            }
            if (n3 > 10) {
                m3 /= n3;
                c3 = c3 / n3 - m3 * m3.transpose();
                c3 += Eigen::Vector3d(kCarpetFloorY_dn2, kCarpetFloorC_dn2, kCarpetFloorC_dn2).asDiagonal();
                cell.mean = m3;
                cell.inverse = c3.inverse();
            }
        }

    // 2. Candidates: clearly coloured and away from the local carpet.
    cv::Mat mask(H, W, CV_8U);
    const std::size_t carpetBudget = kMaxCarpet / 30; // per frame: ~30 frames fill it
    std::size_t carpetTaken = 0;
    for (int y = 0; y < H; ++y) {
        const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
        std::uint8_t *m = mask.ptr<std::uint8_t>(y);
        const int cy = std::min(kCarpetCells - 1, y * kCarpetCells / H);
        for (int x = 0; x < W; ++x) {
            const Carpet &c = carpet[std::size_t(cy * kCarpetCells + std::min(kCarpetCells - 1, x * kCarpetCells / W))];
            const double dcr = row[x][1] - 128.0, dcb = row[x][2] - 128.0;
            const double dc = std::hypot(row[x][1] - c.cr, row[x][2] - c.cb);
            const Eigen::Vector3d dv = Eigen::Vector3d(row[x][0], row[x][1], row[x][2]) - c.mean;
            m[x] = (std::hypot(dcr, dcb) > kMinChroma_dn && dc > kMinCarpetDistance_dn
                    && dv.dot(c.inverse * dv) > kCarpetMahalanobis * kCarpetMahalanobis)
                       ? 255
                       : 0;
            if (dc <= 2.0 * c.sigma && (x + y) % kBackgroundStep == 0 && carpetTaken < carpetBudget
                && m_carpet.size() < kMaxCarpet) {
                m_carpet.push_back({row[x][0], row[x][1], row[x][2]});
                ++carpetTaken;
            }
        }
    }
    m_lastCandidates = mask;

    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    m_candidates += n - 1;
    // Which components are dot-sized (or two touching dots), from the expected areas there.
    std::vector<int> keep(static_cast<std::size_t>(n), 0); // 0 no, 1 one dot, 2 split in two
    std::vector<bool> onTop(static_cast<std::size_t>(n), false);
    for (int i = 1; i < n; ++i) {
        const int l = stats.at<int>(i, cv::CC_STAT_LEFT), t = stats.at<int>(i, cv::CC_STAT_TOP);
        const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
        if (l == 0 || t == 0 || l + w == W || t + h == H)
            continue;
        const Eigen::Vector2d c(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
        const double foot = bilinear(m_footTop, c);
        if (!(foot > 0.0))
            continue;
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        const double marker = M_PI * std::pow(RobotPattern::kSslMarkerDotRadius_m, 2) / foot;
        const double centre = M_PI * std::pow(RobotPattern::kSslCenterDotRadius_m, 2) / foot;
        if (area >= kMinDotRatio * marker && area <= kSplitRatio * centre)
            keep[std::size_t(i)] = 1;
        else if (area > kSplitRatio * centre && area <= kMaxDotRatio * (centre + marker))
            keep[std::size_t(i)] = 2;
        if (!keep[std::size_t(i)])
            continue;
        // Its surround: a dot on a robot's (dark) top, or on the carpet (the ball, or the carpet's own flecks).
        std::vector<int> rim;
        for (int y = std::max(0, t - kRim_px); y <= std::min(H - 1, t + h - 1 + kRim_px); ++y) {
            const int *lr = labels.ptr<int>(y);
            const std::uint8_t *m = mask.ptr<std::uint8_t>(y);
            const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
            for (int x = std::max(0, l - kRim_px); x <= std::min(W - 1, l + w - 1 + kRim_px); ++x)
                if (lr[x] != i && !m[x])
                    rim.push_back(row[x][0]);
        }
        double blobY = 0.0;
        {
            int cnt = 0;
            for (int y = t; y < t + h; ++y) {
                const int *lr = labels.ptr<int>(y);
                const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                for (int x = l; x < l + w; ++x)
                    if (lr[x] == i)
                        blobY += row[x][0], ++cnt;
            }
            blobY /= std::max(1, cnt);
        }
        const double rimY = rim.empty() ? 1e9 : quantileOf(rim, kRimQuantile);
        const int cy = std::min(kCarpetCells - 1, int(c.y()) * kCarpetCells / H);
        const int cx = std::min(kCarpetCells - 1, int(c.x()) * kCarpetCells / W);
        const double carpetY = carpet[std::size_t(cy * kCarpetCells + cx)].y;
        onTop[std::size_t(i)] = rimY < kDarkTop * carpetY && rimY < kDarkRim * blobY;
    }
    // Pixels of the kept components.
    std::vector<std::vector<cv::Point>> pixels(static_cast<std::size_t>(n));
    for (int y = 0; y < H; ++y) {
        const int *lr = labels.ptr<int>(y);
        for (int x = 0; x < W; ++x)
            if (lr[x] > 0 && keep[std::size_t(lr[x])])
                pixels[std::size_t(lr[x])].emplace_back(x, y);
    }
    auto regionOf = [&](const cv::Point &p) {
        return std::uint8_t((p.y * AutoCalibrationReport::kRegionGrid / H) * AutoCalibrationReport::kRegionGrid
                            + p.x * AutoCalibrationReport::kRegionGrid / W);
    };
    auto makeBlob = [&](const std::vector<cv::Point> &pts) {
        Blob b;
        b.area_px = int(pts.size());
        double sy = 0, scr = 0, scb = 0;
        Eigen::Vector2d sp = Eigen::Vector2d::Zero();
        for (const cv::Point &p : pts) {
            const cv::Vec3b v = ycc.at<cv::Vec3b>(p);
            sy += v[0], scr += v[1], scb += v[2];
            sp += Eigen::Vector2d(p.x, p.y);
        }
        const double a = double(pts.size());
        b.y = sy / a, b.cr = scr / a, b.cb = scb / a;
        b.pixel = sp / a;
        // Samples from its interior (all four neighbours in it too): edge
        // pixels are part robot top, and a box stretched to hold them would
        // reach towards grey and the carpet. Tiny blobs: their most coloured half.
        std::vector<cv::Point> inner;
        {
            std::vector<std::pair<int, int>> key(pts.size());
            for (std::size_t i = 0; i < pts.size(); ++i)
                key[i] = {pts[i].x, pts[i].y};
            std::sort(key.begin(), key.end());
            auto has = [&](int x, int y) { return std::binary_search(key.begin(), key.end(), std::make_pair(x, y)); };
            for (const cv::Point &p : pts)
                if (has(p.x - 1, p.y) && has(p.x + 1, p.y) && has(p.x, p.y - 1) && has(p.x, p.y + 1))
                    inner.push_back(p);
        }
        if (inner.size() < 3) {
            std::vector<std::pair<double, cv::Point>> byChroma;
            for (const cv::Point &p : pts) {
                const cv::Vec3b v = ycc.at<cv::Vec3b>(p);
                byChroma.emplace_back(-std::hypot(v[1] - 128.0, v[2] - 128.0), p);
            }
            std::sort(byChroma.begin(), byChroma.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
            inner.clear();
            for (std::size_t i = 0; i < std::max<std::size_t>(1, byChroma.size() / 2); ++i)
                inner.push_back(byChroma[i].second);
        }
        const std::size_t stride = std::max<std::size_t>(1, inner.size() / kMaxSamplesPerBlob);
        for (std::size_t i = 0; i < inner.size(); i += stride) {
            const cv::Vec3b v = ycc.at<cv::Vec3b>(inner[i]);
            b.samples.push_back({v[0], v[1], v[2]});
            b.region.push_back(regionOf(inner[i]));
        }
        return b;
    };
    std::vector<Blob> blobs;
    for (int i = 1; i < n; ++i) {
        const auto &pts = pixels[std::size_t(i)];
        if (keep[std::size_t(i)] == 1) {
            blobs.push_back(makeBlob(pts));
            blobs.back().onTop = onTop[std::size_t(i)];
        } else if (keep[std::size_t(i)] == 2) {
            // Two dots touching (the thesis's centre and front patch): split by chroma.
            cv::Mat data(int(pts.size()), 2, CV_32F), lab;
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const cv::Vec3b v = ycc.at<cv::Vec3b>(pts[j]);
                data.at<float>(int(j), 0) = v[1];
                data.at<float>(int(j), 1) = v[2];
            }
            cv::setRNGSeed(5);
            cv::kmeans(data, 2, lab, cv::TermCriteria(cv::TermCriteria::COUNT, 20, 0.5), 2, cv::KMEANS_PP_CENTERS);
            std::array<std::vector<cv::Point>, 2> part;
            for (std::size_t j = 0; j < pts.size(); ++j)
                part[std::size_t(lab.at<int>(int(j)))].push_back(pts[j]);
            for (const auto &pp : part) {
                if (pp.empty())
                    continue;
                const Blob b = makeBlob(pp);
                const double foot = bilinear(m_footTop, b.pixel);
                const double marker = M_PI * std::pow(RobotPattern::kSslMarkerDotRadius_m, 2) / foot;
                const double centre = M_PI * std::pow(RobotPattern::kSslCenterDotRadius_m, 2) / foot;
                if (b.area_px >= kMinDotRatio * marker && b.area_px <= kSplitRatio * centre) {
                    blobs.push_back(b);
                    blobs.back().onTop = onTop[std::size_t(i)];
                }
            }
        }
    }
    std::vector<Eigen::Vector2d> top(blobs.size()), ball(blobs.size());
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        top[i] = m_calibration.pixelToField(blobs[i].pixel, m_options.config.robotHeight_m).value_or(Eigen::Vector2d(1e6, 1e6));
        ball[i] = m_calibration.pixelToField(blobs[i].pixel, m_options.config.ballRadius_m).value_or(Eigen::Vector2d(1e6, 1e6));
    }
    assignRoles(blobs, top, ball);
    for (Blob &b : blobs)
        if (b.robot >= 0)
            b.robot += m_frames << kRobotIndexBits; // unique over frames
    for (Blob &b : blobs)
        if (b.role == Role::Ball) {
            // Round and ball-sized on the ball's plane.
            const double foot = bilinear(m_footBall, b.pixel);
            const double ratio = foot > 0.0 ? b.area_px * foot / (M_PI * std::pow(m_options.config.ballRadius_m, 2)) : 0.0;
            if (ratio < kMinBallRatio || ratio > kMaxBallRatio)
                b.role = Role::None;
        }

    // 3. Negatives: pixels of no candidate, and candidate blobs far from every robot that are no ball.
    std::vector<Eigen::Vector2d> robots;
    for (std::size_t i = 0; i < blobs.size(); ++i)
        if (blobs[i].role == Role::Centre)
            robots.push_back(top[i]);
    const std::size_t backgroundBudget = kMaxBackground / 30;
    std::size_t taken = 0;
    // Not within two pixels of a candidate: a dot's rim is part dot, part top,
    // the colour of that dot in a darker corner, and must not push its box back.
    cv::Mat near;
    cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    for (int y = 0; y < H && taken < backgroundBudget && m_background.size() < kMaxBackground; ++y) {
        const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
        const std::uint8_t *m = near.ptr<std::uint8_t>(y);
        for (int x = (y * 7) % kBackgroundStep; x < W; x += kBackgroundStep)
            if (!m[x])
                m_background.push_back({row[x][0], row[x][1], row[x][2]}), ++taken;
    }
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        if (blobs[i].role != Role::None)
            continue;
        // Dots on a robot top whose pattern was not confirmed (a dot missed,
        // cut by the edge) are no negatives: only what lies on the carpet.
        // Both are kept for seeds.
        bool nearRobot = false;
        for (const Eigen::Vector2d &r : robots)
            nearRobot = nearRobot || (r - top[i]).norm() < kBallClearance_m;
        Loose loose;
        loose.bgBegin = loose.bgEnd = m_background.size();
        if (!nearRobot && !blobs[i].onTop && m_background.size() < kMaxBackground) {
            m_background.insert(m_background.end(), blobs[i].samples.begin(), blobs[i].samples.end());
            loose.bgEnd = m_background.size();
        }
        // Kept (a bounded number) for a seed to recruit: a ball that always
        // lies at a robot, a robot whose pattern is never confirmed.
        if (m_loose.size() < kMaxLoose) {
            const double foot = bilinear(m_footBall, blobs[i].pixel);
            const double ratio = foot > 0.0 ? blobs[i].area_px * foot / (M_PI * std::pow(m_options.config.ballRadius_m, 2)) : 0.0;
            loose.ballSized = ratio >= kMinBallRatio && ratio <= kMaxBallRatio;
            loose.blob = blobs[i];
            loose.blob.frame = m_frames;
            m_loose.push_back(std::move(loose));
        }
    }
    for (Blob &b : blobs)
        b.frame = m_frames;
    m_lastBlobs = blobs;
    for (Blob &b : blobs)
        if (b.role != Role::None)
            m_blobs.push_back(std::move(b));
    ++m_frames;
    return true;
}

bool AutoColorCalibrator::addSeed(SeedRole role, const Eigen::Vector2d &pixel_px, QString *error)
{
    auto fail = [&](const QString &m) {
        if (error)
            *error = m;
        return false;
    };
    const auto &k = m_calibration.intrinsics();
    if (m_frames == 0)
        return fail(QStringLiteral("no frame yet: a seed is a click on the last frame added"));
    if (!(pixel_px.x() >= 0.0 && pixel_px.y() >= 0.0 && pixel_px.x() < k.width_px && pixel_px.y() < k.height_px))
        return fail(QStringLiteral("%1,%2 is outside the %3x%4 image").arg(pixel_px.x()).arg(pixel_px.y()).arg(k.width_px).arg(k.height_px));
    const bool ball = role == SeedRole::Ball;
    const double height = ball ? m_options.config.ballRadius_m : m_options.config.robotHeight_m;
    const double foot = bilinear(ball ? m_footBall : m_footTop, pixel_px);
    if (!(foot > 0.0))
        return fail(QStringLiteral("%1,%2 does not see the field").arg(pixel_px.x()).arg(pixel_px.y()));
    // The blob under the click: the ball's, or the robot's centre dot (the
    // click may land anywhere on the robot's top).
    const double reach_px = (ball ? 2.0 * m_options.config.ballRadius_m : RobotSpec::kSslRadius_m) / std::sqrt(foot);
    const Blob *best = nullptr;
    double bestD = 1e9;
    for (const Blob &b : m_lastBlobs) {
        const double d = (b.pixel - pixel_px).norm();
        if (d > reach_px || d >= bestD)
            continue;
        if (ball) {
            const double ratio = bilinear(m_footBall, b.pixel) * b.area_px / (M_PI * std::pow(height, 2));
            if (ratio < kMinBallRatio || ratio > kMaxBallRatio)
                continue;
        } else {
            // A centre dot's size, not a speck of the top's rim.
            const double ratio = bilinear(m_footTop, b.pixel) * b.area_px / (M_PI * std::pow(RobotPattern::kSslCenterDotRadius_m, 2));
            if (ratio < kMinSeedCentreRatio)
                continue;
        }
        best = &b, bestD = d;
    }
    if (!best)
        return fail(QStringLiteral("no %1-sized coloured blob within %2 px of %3,%4 in the last frame")
                        .arg(ball ? QStringLiteral("ball") : QStringLiteral("marker"))
                        .arg(reach_px, 0, 'f', 0)
                        .arg(pixel_px.x())
                        .arg(pixel_px.y()));
    Seed seed;
    seed.role = role;
    seed.blob = *best;
    seed.blob.role = ball ? Role::Ball : Role::Centre;
    if (!ball && m_options.scheme == PatternScheme::SslStandard) {
        const auto centre = m_calibration.pixelToField(best->pixel, height);
        for (const Blob &b : m_lastBlobs) {
            const auto at = m_calibration.pixelToField(b.pixel, height);
            if (&b != best && centre && at && std::abs((*at - *centre).norm() - kMarkerRing_m) <= kRingTolerance_m) {
                seed.markers.push_back(b);
                seed.markers.back().role = Role::Marker;
                seed.markers.back().angle_rad = std::atan2(at->y() - centre->y(), at->x() - centre->x());
            }
        }
    }
    // One robot: its centre and ring dots share an identity of their own.
    seed.blob.robot = kSeedRobot + int(m_seeds.size());
    for (Blob &m : seed.markers)
        m.robot = seed.blob.robot;
    m_seeds.push_back(std::move(seed));
    return true;
}

BrightnessModel AutoColorCalibrator::fitBrightness(const cv::Mat &ycc) const
{
    // Per cell of a fine grid, the brightness of its dominant chroma (the
    // carpet, where a robot does not cover the cell); the robust fit drops
    // the cells where something else dominates.
    const int W = ycc.cols, H = ycc.rows;
    std::vector<Eigen::Vector3d> samples;
    std::vector<int> hist(kHistBins * kHistBins);
    std::vector<int> ys;
    for (int cy = 0; cy < kGainCellsY; ++cy)
        for (int cx = 0; cx < kGainCellsX; ++cx) {
            const int x0 = cx * W / kGainCellsX, x1 = (cx + 1) * W / kGainCellsX;
            const int y0 = cy * H / kGainCellsY, y1 = (cy + 1) * H / kGainCellsY;
            std::fill(hist.begin(), hist.end(), 0);
            for (int y = y0; y < y1; y += kGainStep_px) {
                const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                for (int x = x0; x < x1; x += kGainStep_px)
                    ++hist[std::size_t((row[x][1] / kHistBin) * kHistBins + row[x][2] / kHistBin)];
            }
            const int peak = int(std::max_element(hist.begin(), hist.end()) - hist.begin());
            const double pcr = (peak / kHistBins + 0.5) * kHistBin, pcb = (peak % kHistBins + 0.5) * kHistBin;
            ys.clear();
            for (int y = y0; y < y1; y += kGainStep_px) {
                const cv::Vec3b *row = ycc.ptr<cv::Vec3b>(y);
                for (int x = x0; x < x1; x += kGainStep_px)
                    if (std::hypot(row[x][1] - pcr, row[x][2] - pcb) <= kCarpetRadius_dn)
                        ys.push_back(row[x][0]);
            }
            if (int(ys.size()) < kMinGainCellPixels)
                continue;
            samples.emplace_back(0.5 * (x0 + x1), 0.5 * (y0 + y1), quantileOf(ys, 0.5));
        }
    return BrightnessModel::fit(samples, W, H);
}

void AutoColorCalibrator::assignRoles(std::vector<CandidateBlob> &blobs, const std::vector<Eigen::Vector2d> &top,
                                      const std::vector<Eigen::Vector2d> &ball) const
{
    const std::size_t n = blobs.size();
    if (m_options.scheme == PatternScheme::SslStandard) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!blobs[i].onTop)
                continue;
            std::vector<std::pair<double, std::size_t>> ring;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i || !blobs[j].onTop)
                    continue;
                const double off = std::abs((top[j] - top[i]).norm() - kMarkerRing_m);
                if (off <= kRingTolerance_m)
                    ring.emplace_back(off, j);
            }
            if (ring.size() < 4 || ring.size() > 6)
                continue;
            std::sort(ring.begin(), ring.end());
            ring.resize(4);
            std::array<double, 4> ang{};
            for (std::size_t k = 0; k < 4; ++k) {
                const Eigen::Vector2d d = top[ring[k].second] - top[i];
                ang[k] = std::atan2(d.y(), d.x());
            }
            std::sort(ang.begin(), ang.end());
            double widest = 0.0, narrowest = 1e9;
            for (std::size_t k = 0; k < 4; ++k) {
                double g = (k + 1 < 4 ? ang[k + 1] : ang[0] + 2.0 * M_PI) - ang[k];
                g *= 180.0 / M_PI;
                widest = std::max(widest, g);
                narrowest = std::min(narrowest, g);
            }
            if (widest < kFrontGapMin_deg || widest > kFrontGapMax_deg || narrowest < kRearGapMin_deg
                || narrowest > kRearGapMax_deg)
                continue;
            blobs[i].role = Role::Centre;
            blobs[i].robot = int(i);
            for (const auto &r : ring) {
                Blob &m = blobs[r.second];
                m.role = Role::Marker;
                m.robot = int(i);
                const Eigen::Vector2d d = top[r.second] - top[i];
                m.angle_rad = std::atan2(d.y(), d.x());
            }
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            if (!blobs[i].onTop)
                continue;
            std::vector<std::size_t> partners;
            bool crowded = false;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i || !blobs[j].onTop)
                    continue;
                const double d = (top[j] - top[i]).norm();
                if (std::abs(d - RobotPattern::kThesisFrontPatchX_m) <= kThesisTolerance_m)
                    partners.push_back(j);
                else if (d < kThesisIsolation_m)
                    crowded = true;
            }
            if (crowded || partners.size() != 1 || partners[0] < i)
                continue;
            const std::size_t j = partners[0];
            if (std::hypot(blobs[i].cr - blobs[j].cr, blobs[i].cb - blobs[j].cb) < kPairChromaDistance_dn)
                continue;
            // The partner must have i as its only near blob too.
            bool partnerCrowded = false;
            for (std::size_t k = 0; k < n; ++k)
                if (k != i && k != j && (top[k] - top[j]).norm() < kThesisIsolation_m)
                    partnerCrowded = true;
            if (partnerCrowded)
                continue;
            const bool iLarger = blobs[i].area_px >= blobs[j].area_px;
            blobs[i].role = iLarger ? Role::Centre : Role::Front;
            blobs[j].role = iLarger ? Role::Front : Role::Centre;
            blobs[i].larger = iLarger;
            blobs[j].larger = !iLarger;
            blobs[i].robot = blobs[j].robot = int(i);
        }
    }
    // The ball: orange-hued, away from every robot.
    std::vector<Eigen::Vector2d> centres;
    for (std::size_t i = 0; i < n; ++i)
        if (blobs[i].role == Role::Centre)
            centres.push_back(top[i]);
    for (std::size_t i = 0; i < n; ++i) {
        Blob &b = blobs[i];
        if (b.role != Role::None || b.onTop || !(b.cr - 128.0 > kBallHue_dn && 128.0 - b.cb > kBallHue_dn))
            continue;
        bool near = false;
        for (const Eigen::Vector2d &c : centres)
            near = near || (c - ball[i]).norm() < kBallClearance_m;
        if (!near)
            b.role = Role::Ball;
    }
    // One ball on the field: of several candidates (orange-ish flecks of a
    // textured carpet pass the tests above), only the most orange one.
    Blob *best = nullptr;
    auto orange = [](const Blob &b) { return (b.cr - 128.0) + (128.0 - b.cb); };
    for (Blob &b : blobs)
        if (b.role == Role::Ball && (!best || orange(b) > orange(*best)))
            best = &b;
    for (Blob &b : blobs)
        if (b.role == Role::Ball && &b != best)
            b.role = Role::None;
}

AutoCalibrationReport AutoColorCalibrator::calibrate() const
{
    AutoCalibrationReport rep;
    rep.frames = m_frames;
    rep.candidateBlobs = m_candidates;
    const bool ssl = m_options.scheme == PatternScheme::SslStandard;
    std::vector<const Blob *> centres, markers, fronts, balls, pairMembers;
    for (const Blob &b : m_blobs) {
        switch (b.role) {
        case Role::Centre: centres.push_back(&b); break;
        case Role::Marker: markers.push_back(&b); break;
        case Role::Front: fronts.push_back(&b); break;
        case Role::Ball: balls.push_back(&b); break;
        case Role::None: break;
        }
    }
    // The operator's seeds (addSeed): robots first — their centre dots, ring
    // dots, and every unconfirmed dot of their colour on a robot's top.
    std::vector<const Loose *> recruited; // loose blobs taken into a class (no negatives then)
    std::vector<bool> taken(m_loose.size(), false);
    auto chromaDistance = [](const Blob &a, const Blob &b) { return std::hypot(a.cr - b.cr, a.cb - b.cb); };
    for (const Seed &seed : m_seeds) {
        if (seed.role != SeedRole::Robot)
            continue;
        centres.push_back(&seed.blob);
        for (const Blob &m : seed.markers)
            markers.push_back(&m);
        for (std::size_t i = 0; i < m_loose.size(); ++i)
            if (!taken[i] && m_loose[i].blob.onTop && chromaDistance(m_loose[i].blob, seed.blob) <= kSeedChroma_dn
                && !(m_loose[i].blob.frame == seed.blob.frame && (m_loose[i].blob.pixel - seed.blob.pixel).norm() < 1.0)) {
                taken[i] = true;
                centres.push_back(&m_loose[i].blob);
                recruited.push_back(&m_loose[i]);
            }
    }
    // A ball seed: per frame, the ball-sized blob nearest the seed's colour
    // (near a robot or not) instead of the automatic choice, whose rejects
    // become negatives.
    std::vector<const Blob *> notBall;
    const Seed *ballSeed = nullptr;
    for (const Seed &seed : m_seeds)
        if (seed.role == SeedRole::Ball)
            ballSeed = &seed;
    if (ballSeed) {
        std::map<int, std::pair<double, const Blob *>> perFrame;
        std::map<int, const Loose *> perFrameLoose;
        auto consider = [&](const Blob *b, const Loose *loose) {
            const double d = chromaDistance(*b, ballSeed->blob);
            if (d > kSeedChroma_dn)
                return;
            auto it = perFrame.find(b->frame);
            if (it == perFrame.end() || d < it->second.first) {
                perFrame[b->frame] = {d, b};
                perFrameLoose[b->frame] = loose;
            }
        };
        for (const Blob *b : balls)
            consider(b, nullptr);
        for (std::size_t i = 0; i < m_loose.size(); ++i)
            if (!taken[i] && m_loose[i].ballSized)
                consider(&m_loose[i].blob, &m_loose[i]);
        if (perFrame.find(ballSeed->blob.frame) == perFrame.end())
            perFrame[ballSeed->blob.frame] = {0.0, &ballSeed->blob};
        std::vector<const Blob *> seeded;
        for (const auto &kv : perFrame) {
            seeded.push_back(kv.second.second);
            const auto l = perFrameLoose.find(kv.first);
            if (l != perFrameLoose.end() && l->second)
                recruited.push_back(l->second);
        }
        for (const Blob *b : balls)
            if (std::find(seeded.begin(), seeded.end(), b) == seeded.end())
                notBall.push_back(b);
        balls = std::move(seeded);
    }
    rep.seeds = int(m_seeds.size());
    rep.patterns = int(centres.size());
    if (m_frames == 0) {
        rep.error = QStringLiteral("no frames");
        return rep;
    }
    if (int(centres.size()) < kMinPatterns) {
        rep.error = QStringLiteral("only %1 robot pattern(s) confirmed by their geometry in %2 frame(s) (need %3): "
                                   "are robots in view, is the calibration right, is --pattern right?")
                        .arg(centres.size())
                        .arg(m_frames)
                        .arg(kMinPatterns);
        return rep;
    }
    std::map<QString, std::vector<const Blob *>> named;
    std::vector<Eigen::Vector2d> c;
    // Team colours (and, thesis, the purple front) by k-means on chroma.
    if (ssl) {
        std::vector<int> l = kmeans(centres, 2, c);
        const bool two = c.size() == 2 && (c[0] - c[1]).norm() >= kSameColor_dn;
        for (std::size_t i = 0; i < centres.size(); ++i) {
            const bool blue = two ? c[std::size_t(l[i])].y() >= c[std::size_t(1 - l[i])].y() : centres[i]->cb > 128.0;
            named[blue ? classnames::blue() : classnames::yellow()].push_back(centres[i]);
        }
        l = kmeans(markers, 2, c);
        const bool twoM = c.size() == 2 && (c[0] - c[1]).norm() >= kSameColor_dn;
        for (std::size_t i = 0; i < markers.size(); ++i) {
            const bool pink = twoM ? c[std::size_t(l[i])].x() >= c[std::size_t(1 - l[i])].x() : markers[i]->cr > 128.0;
            named[pink ? classnames::pink() : classnames::green()].push_back(markers[i]);
        }
    } else {
        pairMembers = centres;
        pairMembers.insert(pairMembers.end(), fronts.begin(), fronts.end());
        int k = 3;
        std::vector<int> l = kmeans(pairMembers, k, c);
        if (c.size() < 3 || minCentreDistance(c) < kSameColor_dn) {
            k = 2;
            l = kmeans(pairMembers, k, c);
        }
        // Purple: the cluster whose blobs are most often the smaller of their pair.
        std::vector<int> smaller(std::size_t(k), 0), count(std::size_t(k), 0);
        for (std::size_t i = 0; i < pairMembers.size(); ++i) {
            ++count[std::size_t(l[i])];
            smaller[std::size_t(l[i])] += pairMembers[i]->larger ? 0 : 1;
        }
        int purple = 0;
        for (int j = 1; j < k; ++j)
            if (double(smaller[std::size_t(j)]) / std::max(1, count[std::size_t(j)])
                > double(smaller[std::size_t(purple)]) / std::max(1, count[std::size_t(purple)]))
                purple = j;
        std::vector<int> teams;
        for (int j = 0; j < k; ++j)
            if (j != purple)
                teams.push_back(j);
        for (std::size_t i = 0; i < pairMembers.size(); ++i) {
            const int j = l[i];
            QString name = classnames::purple();
            if (j != purple) {
                bool blue = pairMembers[i]->cb > 128.0;
                if (teams.size() == 2) {
                    const int other = teams[0] == j ? teams[1] : teams[0];
                    blue = c[std::size_t(j)].y() >= c[std::size_t(other)].y();
                }
                name = blue ? classnames::blue() : classnames::yellow();
            }
            named[name].push_back(pairMembers[i]);
        }
    }
    // The ball: a frame the ball is not in still has a "most orange" blob
    // (a line's or a goal's tinted edge, at the same spot every time); over
    // all frames those are a second, paler colour cluster. Keep the more
    // orange cluster, and its rival's samples shut the ball's box out. A
    // cluster of a speck or two (a very orange fleck of a textured carpet)
    // is no ball: the more orange one must hold a fair share of the frames.
    if (!ballSeed && balls.size() >= 2) {
        std::vector<int> l = kmeans(balls, 2, c);
        if (c.size() == 2 && (c[0] - c[1]).norm() >= kSameColor_dn) {
            std::array<int, 2> count{{0, 0}};
            for (int j : l)
                ++count[std::size_t(j)];
            auto enough = [&](int j) {
                return count[std::size_t(j)] >= kMinBallBlobs
                       && double(count[std::size_t(j)]) >= kMinBallShare * double(balls.size());
            };
            int orange = (c[0].x() - c[0].y()) >= (c[1].x() - c[1].y()) ? 0 : 1;
            if (!enough(orange))
                orange = 1 - orange;
            std::vector<const Blob *> kept;
            for (std::size_t i = 0; i < balls.size(); ++i)
                (l[i] == orange ? kept : notBall).push_back(balls[i]);
            balls = std::move(kept);
        }
    }
    if (!balls.empty())
        named[classnames::ball()] = balls;
    for (auto &kv : named)
        dropOutliers(kv.second);
    rep.balls = int(named[classnames::ball()].size());

    // Which robot each dot is: over frames, a confirmed pattern's team and
    // its marker colours in order from the front gap (SSL: the robot's id),
    // or (thesis, one robot a team) its team. -1: no identity (a pattern
    // with a dot dropped or unnamed).
    std::map<int, int> robotKey;
    {
        struct Seen
        {
            int team = -1;
            std::vector<std::pair<double, bool>> markers; // bearing, pink
        };
        std::map<int, Seen> seen;
        for (const auto &kv : named)
            for (const Blob *b : kv.second) {
                if (b->robot < 0)
                    continue;
                Seen &r = seen[b->robot];
                if (kv.first == classnames::blue() || kv.first == classnames::yellow())
                    r.team = kv.first == classnames::blue() ? 0 : 1;
                else if (kv.first == classnames::pink() || kv.first == classnames::green())
                    r.markers.emplace_back(b->angle_rad, kv.first == classnames::pink());
            }
        for (auto &[robot, r] : seen) {
            if (r.team < 0)
                continue;
            if (!ssl) {
                robotKey[robot] = r.team;
                continue;
            }
            if (r.markers.size() != 4)
                continue;
            std::sort(r.markers.begin(), r.markers.end());
            std::size_t front = 0; // the widest gap is the front: from marker `front` to the next
            double widest = -1.0;
            for (std::size_t i = 0; i < 4; ++i) {
                const double g = std::remainder(r.markers[(i + 1) % 4].first - r.markers[i].first - M_PI, 2.0 * M_PI) + M_PI;
                if (g > widest)
                    widest = g, front = i;
            }
            int bits = 0;
            for (std::size_t j = 0; j < 4; ++j)
                bits |= int(r.markers[(front + 1 + j) % 4].second) << j;
            robotKey[robot] = r.team * 16 + bits;
        }
    }

    // Samples per class, in priority order (a colour inside two boxes goes to
    // the first): the pattern colours first, the ball last — its samples are
    // fewer, and a box of it that overlaps a team colour must not take that
    // team's centres (ids matter more than a ball speck).
    const QStringList order{classnames::blue(),  classnames::yellow(), classnames::pink(),
                            classnames::green(), classnames::purple(), classnames::ball()};
    std::vector<QString> names;
    std::vector<std::vector<Sample>> samples;
    std::vector<std::vector<int>> sampleBlob; // each sample's blob (per class)
    std::vector<std::vector<int>> blobRobot;  // each blob's robot key (per class), -1 none
    std::vector<std::vector<Eigen::Vector3d>> blobMeans; // each blob's mean (Y, Cr, Cb) (per class)
    std::vector<std::array<std::int64_t, 9>> regions;
    std::vector<int> blobCount;
    for (const QString &name : order) {
        const auto it = named.find(name);
        const bool needed = name == classnames::ball() || name == classnames::blue() || name == classnames::yellow()
                            || (ssl ? (name == classnames::pink() || name == classnames::green())
                                    : name == classnames::purple());
        if (it == named.end() || it->second.empty()) {
            if (needed)
                rep.warnings << QStringLiteral("%1: not found (no %2 in view?); the file has no %1 class")
                                    .arg(name, name == classnames::ball() ? QStringLiteral("ball")
                                                                           : QStringLiteral("robot of that colour"));
            continue;
        }
        names.push_back(name);
        std::vector<Sample> s;
        std::vector<int> sb, br;
        std::vector<Eigen::Vector3d> bm;
        std::array<std::int64_t, 9> r{};
        for (std::size_t bi = 0; bi < it->second.size(); ++bi) {
            const Blob *b = it->second[bi];
            const auto key = robotKey.find(b->robot);
            br.push_back(key == robotKey.end() ? -1 : key->second);
            bm.emplace_back(b->y, b->cr, b->cb);
            s.insert(s.end(), b->samples.begin(), b->samples.end());
            sb.insert(sb.end(), b->samples.size(), int(bi));
            for (std::uint8_t g : b->region)
                ++r[g];
        }
        samples.push_back(std::move(s));
        sampleBlob.push_back(std::move(sb));
        blobRobot.push_back(std::move(br));
        blobMeans.push_back(std::move(bm));
        regions.push_back(r);
        blobCount.push_back(int(it->second.size()));
    }

    std::vector<Sample> notBallSamples;
    for (const Blob *b : notBall)
        notBallSamples.insert(notBallSamples.end(), b->samples.begin(), b->samples.end());
    // Negatives: the background less what the seeds recruited.
    std::vector<Sample> backgroundCopy;
    bool filtered = false;
    for (const Loose *l : recruited)
        filtered = filtered || l->bgEnd > l->bgBegin;
    if (filtered) {
        std::vector<bool> drop(m_background.size(), false);
        for (const Loose *l : recruited)
            std::fill(drop.begin() + std::ptrdiff_t(l->bgBegin), drop.begin() + std::ptrdiff_t(l->bgEnd), true);
        for (std::size_t i = 0; i < m_background.size(); ++i)
            if (!drop[i])
                backgroundCopy.push_back(m_background[i]);
    }
    const std::vector<Sample> &background = filtered ? backgroundCopy : m_background;
    ColorThresholds out;
    std::vector<Box> boxes;
    std::vector<Rival> reach;
    for (std::size_t k = 0; k < names.size(); ++k)
        reach.push_back({reachBox(samples[k], sampleBlob[k], blobMeans[k]), statsOf(samples[k]).mean});
    for (std::size_t k = 0; k < names.size(); ++k) {
        std::vector<Rival> rivals;
        for (std::size_t j = 0; j < names.size(); ++j)
            if (j != k)
                rivals.push_back(reach[j]);
        std::vector<const std::vector<Sample> *> foreign{&background, &notBallSamples};
        for (std::size_t j = 0; j < names.size(); ++j)
            if (j != k)
                foreign.push_back(&samples[j]);
        boxes.push_back(makeBox(samples[k], sampleBlob[k], blobMeans[k], blobRobot[k], reach[k].mean, rivals, foreign, 2, kAllowedBackground * double(m_background.size())));
        ColorClass cc;
        cc.name = names[k];
        for (std::size_t ch = 0; ch < 3; ++ch) {
            cc.low[ch] = std::uint8_t(boxes.back().lo[ch]);
            cc.high[ch] = std::uint8_t(boxes.back().hi[ch]);
        }
        cc.minArea_px = 3;
        cc.maxArea_px = 5000;
        cc.displayRgb = displayOf(names[k]);
        out.classes.push_back(cc);
    }

    // The report.
    const Stats carpet = statsOf(m_carpet);
    for (int ch = 0; ch < 3; ++ch) {
        rep.carpetMean[std::size_t(ch)] = carpet.mean[ch];
        rep.carpetSpread[std::size_t(ch)] = std::sqrt(carpet.cov(ch, ch));
    }
    std::vector<Stats> st;
    for (const auto &s : samples)
        st.push_back(statsOf(s));
    static const char *const regionNames[9] = {"top-left",    "top",    "top-right",    "left", "centre",
                                               "right",       "bottom-left", "bottom", "bottom-right"};
    for (std::size_t k = 0; k < names.size(); ++k) {
        AutoCalibrationReport::ClassReport cr;
        cr.name = names[k];
        cr.pixels = std::int64_t(samples[k].size());
        cr.blobs = blobCount[k];
        for (int ch = 0; ch < 3; ++ch) {
            cr.mean[std::size_t(ch)] = st[k].mean[ch];
            cr.spread[std::size_t(ch)] = std::sqrt(st[k].cov(ch, ch));
        }
        cr.carpetSeparation = separation(st[k], carpet);
        cr.nearestSeparation = 1e9;
        for (std::size_t j = 0; j < names.size(); ++j) {
            if (j == k)
                continue;
            const double s = separation(st[k], st[j]);
            if (s < cr.nearestSeparation)
                cr.nearestSeparation = s, cr.nearestClass = names[j];
        }
        if (cr.nearestClass.isEmpty())
            cr.nearestSeparation = 0.0;
        std::int64_t in = 0;
        for (const Sample &s : m_carpet)
            in += boxes[k].contains(s);
        cr.carpetInside = m_carpet.empty() ? 0.0 : double(in) / double(m_carpet.size());
        in = 0;
        for (const Sample &s : samples[k])
            in += boxes[k].contains(s);
        cr.samplesInside = samples[k].empty() ? 0.0 : double(in) / double(samples[k].size());
        cr.regionPixels = regions[k];
        if (cr.pixels < kFewPixels)
            rep.warnings << QStringLiteral("%1: only %2 sample pixels; run over more frames").arg(cr.name).arg(cr.pixels);
        if (cr.carpetSeparation < kWeakSeparation)
            rep.warnings << QStringLiteral("%1: close to the carpet (separation %2)").arg(cr.name).arg(cr.carpetSeparation, 0, 'f', 2);
        if (cr.carpetInside > kOverlapWarning)
            rep.warnings << QStringLiteral("%1: its box holds %2 % of the carpet's pixels")
                                .arg(cr.name)
                                .arg(100.0 * cr.carpetInside, 0, 'f', 2);
        for (int r = 0; r < 9; ++r)
            if (cr.regionPixels[std::size_t(r)] == 0)
                rep.warnings << QStringLiteral("%1: no samples in the image's %2 region; thresholds there are a guess")
                                    .arg(cr.name, QLatin1String(regionNames[r]));
        rep.classes.push_back(cr);
    }
    // Overlaps: a class's samples that an earlier class's box takes.
    for (std::size_t k = 0; k < names.size(); ++k)
        for (std::size_t j = 0; j < names.size(); ++j) {
            if (j == k || samples[k].empty())
                continue;
            std::int64_t in = 0;
            for (const Sample &s : samples[k])
                in += boxes[j].contains(s);
            const double f = double(in) / double(samples[k].size());
            if (f > kOverlapWarning)
                rep.warnings << QStringLiteral("%1 and %2 overlap: %3 % of %1's pixels are inside %2's box%4")
                                    .arg(names[k], names[j])
                                    .arg(100.0 * f, 0, 'f', 1)
                                    .arg(j < k ? QStringLiteral(" (and %1 wins)").arg(names[j]) : QString());
        }
    out.brightness = m_brightness;
    std::tie(rep.brightnessLow, rep.brightnessHigh) = m_brightness.range();
    rep.thresholds = out;
    return rep;
}

} // namespace ssl::vision
