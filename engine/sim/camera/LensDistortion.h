#pragma once

namespace ssl::sim {

// OpenCV's 5 distortion coefficients. The default is the barrel distortion
// of the wide-angle lens an overhead SSL camera needs (thesis 1.2.2): about
// 10 % compression at the image edge, a touch of decentring.
struct LensDistortion
{
    double k1 = -0.18, k2 = 0.035, p1 = 2.0e-4, p2 = -1.5e-4, k3 = 0.0;

    static LensDistortion none() { return {0.0, 0.0, 0.0, 0.0, 0.0}; }
};

} // namespace ssl::sim
