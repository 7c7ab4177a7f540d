#pragma once

namespace ssl::sim {

// Pinhole intrinsics with OpenCV's 5-coefficient lens distortion
// (k1, k2, p1, p2, k3: radial + tangential, the model cv::projectPoints and
// cv::calibrateCamera use). Pixels are pixels; (0, 0) is the centre of the
// top-left pixel, as in OpenCV.
struct CameraIntrinsics
{
    int width_px = 1280;
    int height_px = 1024;
    double fx_px = 800.0;
    double fy_px = 800.0;
    double cx_px = 639.5;
    double cy_px = 511.5;
    double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
};

} // namespace ssl::sim
