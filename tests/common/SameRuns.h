#pragma once

// Run-length images equal run for run (row, span, class label) — how the
// vision tests check that two segmentation paths give the same result.
#include "vision/RunLengthImage.h"

#include <cstddef>

namespace ssl::testing {

inline bool sameRuns(const vision::RunLengthImage &a, const vision::RunLengthImage &b)
{
    if (a.runs.size() != b.runs.size() || a.rowBegin != b.rowBegin)
        return false;
    for (std::size_t i = 0; i < a.runs.size(); ++i)
        if (a.runs[i].y != b.runs[i].y || a.runs[i].x0 != b.runs[i].x0 || a.runs[i].x1 != b.runs[i].x1 ||
            a.runs[i].label != b.runs[i].label)
            return false;
    return true;
}

} // namespace ssl::testing
