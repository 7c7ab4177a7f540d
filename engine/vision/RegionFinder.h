#pragma once

#include "vision/Blob.h"
#include "vision/ColorThresholds.h"
#include "vision/RunLengthImage.h"

#include <vector>

namespace ssl::vision {

// Connected components of a run-length image (4-connected: runs of one class
// that overlap in x on neighbouring rows), merged by union-find as CMVision
// does, with area, centroid and bounding box per region. Regions outside
// their class's [min_area_px, max_area_px] are dropped (thesis 4.2.2).
class RegionFinder
{
public:
    // Blobs ordered by class, then by area (largest first). Modifies the
    // runs' parent links.
    static std::vector<Blob> find(RunLengthImage &image, const ColorThresholds &thresholds);
    // The same without area limits (every region).
    static std::vector<Blob> findAll(RunLengthImage &image);

private:
    static std::vector<Blob> findImpl(RunLengthImage &image, const ColorThresholds *thresholds);
};

} // namespace ssl::vision
