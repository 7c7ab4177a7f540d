#pragma once

#include "FormationResult.h"

#include <complex>
#include <vector>

namespace ssl::ai {

// Fits a shape given as slots qₖ (points in the shape's own frame, as complex
// numbers) to the robots: target of slot k is c + v·qₖ, where the complex v
// carries rotation and scale (|v|), and each robot gets its own slot. Equally
// spaced lines (qₖ = k − (n−1)/2, |v| = spacing), regular polygons
// (qₖ = e^{2πik/n}, |v| = radius) and templates are all this one problem.
//
// Minimises the total displacement (or the maximum) jointly over c, v and the
// assignment: from several starts it alternates the optimal assignment for the
// pose (Hungarian; for the maximum the bottleneck assignment, ties broken by
// total) with the optimal pose for the assignment. For a fixed assignment and
// a free scale the pose problem is convex (a sum of norms of affine functions
// of (c, v)), solved by Weiszfeld/IRLS (majorise–minimise, monotone); the max
// objective by Lawson's reweighting. A lower bound on |v| (minimum spacing)
// or a fixed |v| is enforced exactly (closed form per iteration).
class ShapeFit
{
public:
    using Complex = std::complex<double>;
    enum class Objective { TotalDisplacement, MaxDisplacement };
    enum class Starts { Line, Circle, General };
    struct Options
    {
        Objective objective = Objective::TotalDisplacement;
        Starts starts = Starts::General;
        double minScale = 0.0;   // |v| ≥ minScale
        double fixedScale = 0.0; // > 0: |v| = fixedScale
        int angleStarts = 0;     // 0: automatic (more for small n)
        int poseIterations = 0;  // fitPose only: 0 = polish to convergence (slow, exact)
    };
    struct Pose
    {
        Complex c{0.0, 0.0};
        Complex v{1.0, 0.0};
    };
    struct Fit
    {
        std::vector<int> slotOfRobot;
        Pose pose;
        Points2 targets; // in robot order
        double total = 0.0, max = 0.0;
        bool ok = false;
    };

    // slots.size() ≥ robots.size(); robots choose distinct slots.
    static Fit fit(const Points2 &robots, const std::vector<Complex> &slots, const Options &options);
    // The optimal pose for a fixed assignment (exposed for exhaustive checks).
    static Fit fitPose(const Points2 &robots, const std::vector<Complex> &slots, const std::vector<int> &slotOfRobot,
                       const Options &options);

    static std::vector<Complex> lineSlots(size_t n);
    static std::vector<Complex> polygonSlots(size_t n);
};

} // namespace ssl::ai
