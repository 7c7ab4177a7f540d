#pragma once

#include "vision/BrightnessModel.h"
#include "vision/ColorLut.h"
#include "vision/GainFoldedLut.h"
#include "vision/GainProbeBits.h"
#include "vision/ImageFormat.h"
#include "vision/RunLengthImage.h"

#include <opencv2/core.hpp>

namespace ssl::vision {

// One pass over the frame for all classes at once: each pixel is looked up in
// the compiled table and runs of equal class are written out (thesis 4.2.1's
// binary images, all of them together, run-length encoded).
// Every entry point takes an optional BrightnessModel::Tiles (issue 17):
// with it, each pixel is divided by its tile's gain before the look-up
// (BrightnessModel), so the same thresholds hold in the dark corners.
// encode() and encodeSparse() also take the GainFoldedLut of those tiles:
// the same classes, most pixels decided by one look-up of the raw pixel
// (encodeSparse uses it for its lattice and border look-ups only).
// Tables for another format or another number of gain levels throw
// std::invalid_argument (the caller keeps them with the tiles they are for).
class ColorSegmenter
{
public:
    using Gain = BrightnessModel::Tiles;
    // BGR (CV_8UC3) or YUYV (CV_8UC2, even width) straight to runs. Throws
    // std::invalid_argument for another type or format.
    static void encode(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out,
                       const Gain *gain = nullptr, const GainFoldedLut *folded = nullptr);
    // The same runs at a fraction of the cost on a frame that is mostly
    // carpet (issue 17): a first pass looks up every second pixel of every
    // second row and marks the kTileWidth × kTileHeight tiles with a hit;
    // marked tiles with a coloured pixel on a border mark the neighbour
    // across it (only border pixels are looked at), until none does; a
    // second pass encodes at full resolution only the marked tiles. Every
    // region (4-connected) with a pixel on that 2-pixel lattice is then
    // encoded whole, its runs equal to encode()'s; a region with none
    // (smaller than ~2.9 px across, below any marker's size) can be missed.
    // Returns the number of tiles encoded at full resolution (of tileCount()).
    // On BGR input the first pass takes LatticeProbe's vector path when the
    // CPU has AVX2: without a gain by itself, with one when given the gain's
    // GainProbeBits (same tiles and format, else std::invalid_argument). The
    // runs and the tile count are the same with and without it.
    static constexpr int kTileWidth = 16, kTileHeight = 8;
    static int encodeSparse(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out,
                            const Gain *gain = nullptr, const GainFoldedLut *folded = nullptr,
                            const GainProbeBits *probeBits = nullptr);
    static int tileCount(const cv::Mat &image)
    {
        return ((image.cols + kTileWidth - 1) / kTileWidth) * ((image.rows + kTileHeight - 1) / kTileHeight);
    }
    // The same classification as a label image (CV_8U, class index + 1, 0 = none):
    // for the mask view and the optional morphology.
    static void labels(const cv::Mat &image, ImageFormat format, const ColorLut &lut, cv::Mat &out,
                       const Gain *gain = nullptr);
    // Runs of a label image.
    static void encodeLabels(const cv::Mat &labels, RunLengthImage &out);
    // Thesis 4.2.1's morphological clean-up: an opening (3 × 3) of every
    // class's binary image, done on the label image.
    static void open(cv::Mat &labels, int classCount);
};

} // namespace ssl::vision
