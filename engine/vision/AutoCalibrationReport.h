#pragma once

#include "vision/ColorThresholds.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace ssl::vision {

// What AutoColorCalibrator found (issue 17): the thresholds it made and how
// far it trusts them.
struct AutoCalibrationReport
{
    // Image regions the coverage is counted in: a 3 × 3 grid (corners, edges, centre).
    static constexpr int kRegionGrid = 3;

    struct ClassReport
    {
        QString name;
        std::int64_t pixels = 0; // sample pixels the box was made from
        int blobs = 0;           // blobs of this colour the pattern geometry confirmed
        std::array<double, 3> mean{{0, 0, 0}};   // Y, Cr, Cb
        std::array<double, 3> spread{{0, 0, 0}}; // standard deviation per channel
        // Separation of two colour distributions: the distance of their means
        // over the sum of their standard deviations along the line joining
        // them (above ~2 they do not touch).
        double carpetSeparation = 0.0;
        QString nearestClass;
        double nearestSeparation = 0.0;
        double carpetInside = 0.0;   // fraction of carpet samples inside the class's box
        double samplesInside = 0.0;  // fraction of the class's own samples inside its box
        std::array<std::int64_t, kRegionGrid * kRegionGrid> regionPixels{}; // row-major, top-left first
    };

    std::optional<ColorThresholds> thresholds; // nullopt: calibration failed (see error)
    QString error;
    QStringList warnings;
    std::vector<ClassReport> classes;
    std::array<double, 3> carpetMean{{0, 0, 0}}, carpetSpread{{0, 0, 0}};
    int frames = 0;
    std::int64_t candidateBlobs = 0; // compact blobs that differ from the carpet
    int patterns = 0;                // robot patterns confirmed by their geometry (all frames)
    int balls = 0;                   // ball candidates used
    int seeds = 0;                   // the operator's clicks used (AutoColorCalibrator::addSeed)
    // The camera's brightness gain over its image (BrightnessModel): lowest and highest, 1 = typical.
    double brightnessLow = 1.0, brightnessHigh = 1.0;

    QJsonObject toJson() const;
    // A few lines for a person: per class count, spread, separations; then the warnings.
    QString summaryText() const;
};

} // namespace ssl::vision
