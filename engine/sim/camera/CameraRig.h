#pragma once

#include "core/FieldGeometry.h"
#include "sim/camera/CameraModel.h"
#include "sim/camera/LensDistortion.h"

#include <vector>

namespace ssl::sim {

// The cameras over the field. The default is the thesis's set-up (4.1,
// Fig. 4.2): two cameras 4 m up (1.2.2), each looking down at one half of
// the field with some overlap along the halfway line.
class CameraRig
{
public:
    struct Camera
    {
        int id = 0;
        CameraModel model;
    };

    static constexpr double kDefaultHeight_m = 4.0;    // thesis 1.2.2
    static constexpr double kDefaultOverlap_m = 0.4;   // shared strip between neighbours
    static constexpr double kDefaultFrameRate_hz = 60.0; // thesis 1.2.2: ≥ 60 fps
    static constexpr double kMinFrameRate_hz = 1.0;
    static constexpr double kMaxFrameRate_hz = 1000.0;
    // Extra field of view beyond the area a camera must cover.
    static constexpr double kCoverageMargin = 1.03;

    struct Options
    {
        int width_px = 1280;
        int height_px = 1024;
        double frameRate_hz = kDefaultFrameRate_hz;
        double mountHeight_m = kDefaultHeight_m;
        double overlap_m = kDefaultOverlap_m;
        LensDistortion lens;
        // Small mount errors make the set-up realistic (and calibration
        // non-trivial): each camera gets a fixed tilt of up to this much.
        double mountTilt_rad = 0.01;
    };

    CameraRig() = default;

    // A grid of `columns` cameras along the field length and `rows` across
    // it, each covering its cell (wall to wall) plus half the overlap into
    // each neighbour. Ids row-major from 0. The image's long side runs across
    // the field for the two-camera layout. Throws std::invalid_argument on
    // bad options (non-positive counts, height, frame rate out of range, …).
    static CameraRig overheadGrid(const FieldGeometry &field, int columns, int rows, const Options &options);
    // The thesis's two cameras, one over each half.
    static CameraRig thesisPair(const FieldGeometry &field, const Options &options);
    static CameraRig thesisPair(const FieldGeometry &field) { return thesisPair(field, Options{}); }

    // Throws std::invalid_argument for a duplicate id.
    void addCamera(int id, const CameraModel &model);

    const std::vector<Camera> &cameras() const { return m_cameras; }
    int size() const { return int(m_cameras.size()); }
    // Throws std::out_of_range for an unknown id.
    const CameraModel &camera(int id) const;

    double frameRate_hz() const { return m_frameRate_hz; }
    double framePeriod_s() const { return 1.0 / m_frameRate_hz; }
    // Throws std::invalid_argument outside [1, 1000] Hz.
    void setFrameRate(double hz);

    // Focal length (px) for a camera that must see ±halfExtentU_m across the
    // image width and ±halfExtentV_m down its height, on the floor, from
    // mountHeight_m, through this lens.
    static double focalLengthFor(int width_px, int height_px, double halfExtentU_m, double halfExtentV_m,
                                 double mountHeight_m, const LensDistortion &lens);

private:
    std::vector<Camera> m_cameras;
    double m_frameRate_hz = kDefaultFrameRate_hz;
};

} // namespace ssl::sim
