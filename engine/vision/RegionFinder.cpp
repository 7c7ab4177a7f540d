#include "vision/RegionFinder.h"

#include <algorithm>

namespace ssl::vision {

namespace {

int root(std::vector<Run> &runs, int i)
{
    int r = i;
    while (runs[std::size_t(r)].parent != r)
        r = runs[std::size_t(r)].parent;
    while (runs[std::size_t(i)].parent != r) { // path compression
        const int next = runs[std::size_t(i)].parent;
        runs[std::size_t(i)].parent = r;
        i = next;
    }
    return r;
}

void unite(std::vector<Run> &runs, int a, int b)
{
    const int ra = root(runs, a), rb = root(runs, b);
    if (ra == rb)
        return;
    // The earlier run becomes the root, so roots stay the regions' first runs.
    if (ra < rb)
        runs[std::size_t(rb)].parent = ra;
    else
        runs[std::size_t(ra)].parent = rb;
}

struct Accumulator
{
    long long area = 0;
    double sumX = 0.0, sumY = 0.0;
    int left = 0, top = 0, right = 0, bottom = 0;
    int label = 0;
};

} // namespace

std::vector<Blob> RegionFinder::find(RunLengthImage &image, const ColorThresholds &thresholds)
{
    return findImpl(image, &thresholds);
}

std::vector<Blob> RegionFinder::findAll(RunLengthImage &image)
{
    return findImpl(image, nullptr);
}

std::vector<Blob> RegionFinder::findImpl(RunLengthImage &image, const ColorThresholds *thresholds)
{
    std::vector<Run> &runs = image.runs;
    for (std::size_t i = 0; i < runs.size(); ++i)
        runs[i].parent = static_cast<int>(i);
    // Walk each row against the one above with two cursors.
    for (int y = 1; y < image.height; ++y) {
        int a = image.rowBegin[std::size_t(y - 1)];
        const int aEnd = image.rowBegin[std::size_t(y)];
        int b = aEnd;
        const int bEnd = image.rowBegin[std::size_t(y + 1)];
        while (a < aEnd && b < bEnd) {
            const Run &ra = runs[std::size_t(a)];
            const Run &rb = runs[std::size_t(b)];
            if (ra.x0 <= rb.x1 && rb.x0 <= ra.x1 && ra.label == rb.label)
                unite(runs, a, b);
            // Advance the run that ends first.
            if (ra.x1 < rb.x1)
                ++a;
            else
                ++b;
        }
    }
    std::vector<int> slot(runs.size(), -1);
    std::vector<Accumulator> acc;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const int r = root(runs, static_cast<int>(i));
        int &s = slot[std::size_t(r)];
        const Run &run = runs[i];
        if (s < 0) {
            s = static_cast<int>(acc.size());
            Accumulator fresh;
            fresh.left = run.x0, fresh.right = run.x1, fresh.top = fresh.bottom = run.y, fresh.label = run.label;
            acc.push_back(fresh);
        }
        Accumulator &a = acc[std::size_t(s)];
        const long long len = run.x1 - run.x0 + 1;
        a.area += len;
        a.sumX += 0.5 * double(run.x0 + run.x1) * double(len);
        a.sumY += double(run.y) * double(len);
        a.left = std::min(a.left, run.x0);
        a.right = std::max(a.right, run.x1);
        a.bottom = std::max(a.bottom, run.y);
    }
    std::vector<Blob> blobs;
    blobs.reserve(acc.size());
    for (const Accumulator &a : acc) {
        const int cls = a.label - 1;
        if (thresholds) {
            if (cls >= static_cast<int>(thresholds->classes.size()))
                continue;
            const ColorClass &c = thresholds->classes[std::size_t(cls)];
            if (a.area < c.minArea_px || a.area > c.maxArea_px)
                continue;
        }
        Blob b;
        b.classIndex = cls;
        b.area_px = static_cast<int>(a.area);
        b.centroid = {a.sumX / double(a.area), a.sumY / double(a.area)};
        b.left = a.left, b.right = a.right, b.top = a.top, b.bottom = a.bottom;
        blobs.push_back(b);
    }
    std::sort(blobs.begin(), blobs.end(), [](const Blob &x, const Blob &y) {
        return x.classIndex != y.classIndex ? x.classIndex < y.classIndex : x.area_px > y.area_px;
    });
    return blobs;
}

} // namespace ssl::vision
