#include "sim/camera/CameraRig.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ssl::sim {

namespace {

// Radial distortion factor on an image axis (tangential terms are tiny).
double distortedRadius(double r, const LensDistortion &lens)
{
    const double r2 = r * r;
    return r * (1.0 + r2 * (lens.k1 + r2 * (lens.k2 + r2 * lens.k3)));
}

} // namespace

double CameraRig::focalLengthFor(int width_px, int height_px, double halfExtentU_m, double halfExtentV_m,
                                 double mountHeight_m, const LensDistortion &lens)
{
    const double ru = distortedRadius(kCoverageMargin * halfExtentU_m / mountHeight_m, lens);
    const double rv = distortedRadius(kCoverageMargin * halfExtentV_m / mountHeight_m, lens);
    if (!(ru > 0.0) || !(rv > 0.0))
        throw std::invalid_argument("the lens cannot cover the requested field of view");
    return std::min(0.5 * width_px / ru, 0.5 * height_px / rv);
}

CameraRig CameraRig::overheadGrid(const FieldGeometry &field, int columns, int rows, const Options &o)
{
    if (columns < 1 || rows < 1)
        throw std::invalid_argument("a camera grid needs at least one column and one row");
    if (!(o.mountHeight_m > 0.5) || !std::isfinite(o.mountHeight_m))
        throw std::invalid_argument("camera mount height must be above 0.5 m");
    if (!(o.overlap_m >= 0.0))
        throw std::invalid_argument("camera overlap must not be negative");
    if (!(field.length_m > 0.0) || !(field.width_m > 0.0))
        throw std::invalid_argument("field geometry '" + field.name.toStdString() + "' has no area");
    CameraRig rig;
    rig.setFrameRate(o.frameRate_hz);
    const double cellX = 2.0 * field.wallX() / columns, cellY = 2.0 * field.wallY() / rows;
    const double halfX = 0.5 * cellX + (columns > 1 ? 0.5 * o.overlap_m : 0.0);
    const double halfY = 0.5 * cellY + (rows > 1 ? 0.5 * o.overlap_m : 0.0);
    // The image's long side (width) along the cell's long side.
    const bool widthAcross = halfY >= halfX;
    const double halfU = widthAcross ? halfY : halfX, halfV = widthAcross ? halfX : halfY;
    const bool landscape = o.width_px >= o.height_px;
    const double f = focalLengthFor(o.width_px, o.height_px, landscape ? halfU : halfV,
                                    landscape ? halfV : halfU, o.mountHeight_m, o.lens);
    // Image right along +y (so image down is +x) when the width runs across.
    const double yaw = (widthAcross == landscape) ? 0.5 * M_PI : 0.0;
    int id = 0;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c, ++id) {
            CameraIntrinsics k;
            k.width_px = o.width_px;
            k.height_px = o.height_px;
            k.fx_px = k.fy_px = f;
            k.cx_px = 0.5 * (o.width_px - 1);
            k.cy_px = 0.5 * (o.height_px - 1);
            k.k1 = o.lens.k1;
            k.k2 = o.lens.k2;
            k.p1 = o.lens.p1;
            k.p2 = o.lens.p2;
            k.k3 = o.lens.k3;
            const Eigen::Vector3d pos(-field.wallX() + (c + 0.5) * cellX, -field.wallY() + (r + 0.5) * cellY,
                                      o.mountHeight_m);
            // Fixed, camera-specific mount errors (deterministic, no RNG).
            const double tiltX = o.mountTilt_rad * std::sin(1.7 * id + 0.4);
            const double tiltY = o.mountTilt_rad * std::cos(2.3 * id + 1.1);
            rig.addCamera(id, CameraModel::overhead(k, pos, yaw, tiltX, tiltY));
        }
    }
    return rig;
}

CameraRig CameraRig::thesisPair(const FieldGeometry &field, const Options &options)
{
    return overheadGrid(field, 2, 1, options);
}

void CameraRig::addCamera(int id, const CameraModel &model)
{
    for (const Camera &c : m_cameras)
        if (c.id == id)
            throw std::invalid_argument("camera id " + std::to_string(id) + " is already in the rig");
    m_cameras.push_back({id, model});
}

const CameraModel &CameraRig::camera(int id) const
{
    for (const Camera &c : m_cameras)
        if (c.id == id)
            return c.model;
    throw std::out_of_range("no camera with id " + std::to_string(id) + " in the rig");
}

void CameraRig::setFrameRate(double hz)
{
    if (!(hz >= kMinFrameRate_hz && hz <= kMaxFrameRate_hz))
        throw std::invalid_argument("camera frame rate " + std::to_string(hz) + " Hz is outside 1–1000 Hz");
    m_frameRate_hz = hz;
}

} // namespace ssl::sim
