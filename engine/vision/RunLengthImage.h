#pragma once

#include <cstdint>
#include <vector>

namespace ssl::vision {

// A segmented image as horizontal runs of one class (ssl-vision/CMVision's
// representation): only the coloured pixels are stored, row by row.
struct Run
{
    int y = 0;
    int x0 = 0, x1 = 0; // inclusive
    int label = 0;      // class index + 1
    int parent = 0;     // union-find link (index into runs), set by RegionFinder
};

struct RunLengthImage
{
    int width = 0, height = 0;
    std::vector<Run> runs;    // row-major order
    std::vector<int> rowBegin; // runs of row y are [rowBegin[y], rowBegin[y + 1])

    void reset(int w, int h)
    {
        width = w, height = h;
        runs.clear();
        rowBegin.assign(static_cast<std::size_t>(h) + 1, 0);
    }
};

} // namespace ssl::vision
