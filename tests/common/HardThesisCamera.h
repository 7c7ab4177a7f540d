#pragma once
// The hard camera of issue 17 as the tests build it: one camera of the
// thesis pair at 780 × 580 over a division B field, CameraRealism::hard
// (carpet variant, camera seed: white balance, colour cast, carpet texture,
// marker paint, strong vignetting) or any other realism, and a scene of the
// twelve SSL robots and a ball. Shared by vision_tst_boundedcost,
// vision_tst_latticeprobe, vision_tst_autocolorcalibrator,
// widgets_tst_visionpanelautocalibration,
// app_tst_visioncalibratecommand and (the rig alone) vision_tst_framesources,
// vision_tst_patternidentifier and widgets_tst_visionpanel.
#include "core/FieldGeometry.h"
#include "sim/SyntheticScene.h"
#include "sim/camera/CameraRealism.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/CameraCalibration.h"

#include <cmath>
#include <cstdint>

namespace ssl::testing {

struct HardThesisCamera
{
    static constexpr int kWidth_px = 780, kHeight_px = 580;

    // The thesis pair at any image size (other tests' rigs: 780 × 580 unless told).
    static sim::CameraRig thesisRig(const FieldGeometry &field, int width_px = kWidth_px, int height_px = kHeight_px)
    {
        sim::CameraRig::Options ro;
        ro.width_px = width_px;
        ro.height_px = height_px;
        return sim::CameraRig::thesisPair(field, ro);
    }
    static sim::SyntheticCamera::Options cameraOptions(const sim::CameraRealism &realism)
    {
        sim::SyntheticCamera::Options so;
        so.realism = realism;
        return so;
    }

    // CameraRealism::hard(cameraSeed, carpet) on camera `cameraId` (0 or 1); the scene seeded with sceneSeed.
    HardThesisCamera(std::uint64_t cameraSeed, int carpet, std::uint64_t sceneSeed, int id = 0)
        : HardThesisCamera(sim::CameraRealism::hard(cameraSeed, carpet), sceneSeed, id)
    {
    }
    // Any realism (e.g. CameraRealism{} for the plain camera).
    HardThesisCamera(const sim::CameraRealism &realism, std::uint64_t sceneSeed, int id = 0)
        : rig(thesisRig(field)),
          camera(id, rig.camera(id), cameraOptions(realism)),
          scene(field, sim::SyntheticScene::twelveRobots(), true, sceneSeed),
          cameraId(id)
    {
    }

    // The camera's exact calibration (what a user would have from `calibrate` + clicked field points).
    vision::CameraCalibration calibration() const { return sim::SimCameraBridge::calibrationOf(cameraId, rig.camera(cameraId)); }
    // The scene's next placement, rendered.
    sim::CameraFrame next(std::uint64_t frameNumber) { return camera.render(scene.next(), frameNumber); }
    // The scene's next placement with the ball moved to the front of the
    // robot nearest the image centre, touching it (a robot dribbling it:
    // kDribble_m from the robot's centre, closer than any ball the automatic
    // calibration takes), rendered.
    static constexpr double kDribble_m = 0.115;
    sim::CameraFrame nextDribbling(std::uint64_t frameNumber)
    {
        sim::WorldTruth w = scene.next();
        const Eigen::Vector2d centre(0.5 * kWidth_px, 0.5 * kHeight_px);
        const sim::RobotTruth *best = nullptr;
        double bestD = 1e18;
        for (const sim::ObjectTruth &t : camera.groundTruth(w)) {
            if (t.kind != sim::ObjectTruth::Kind::Robot || t.occluded || (t.pixel - centre).norm() >= bestD)
                continue;
            for (const sim::RobotTruth &r : w.robots)
                if (r.robot == t.robot)
                    best = &r, bestD = (t.pixel - centre).norm();
        }
        if (best && w.ball) {
            const Eigen::Vector2d at = best->position_m
                                       + kDribble_m * Eigen::Vector2d(std::cos(best->orientation_rad), std::sin(best->orientation_rad));
            w.ball->position_m.x() = at.x();
            w.ball->position_m.y() = at.y();
        }
        return camera.render(w, frameNumber);
    }
    // The bare field (no robots, no ball), rendered.
    sim::CameraFrame empty(std::uint64_t frameNumber) { return camera.render(sim::WorldTruth{}, frameNumber); }

    const FieldGeometry field = FieldGeometry::divisionB();
    const sim::CameraRig rig;
    sim::SyntheticCamera camera;
    sim::SyntheticScene scene;
    const int cameraId;
};

} // namespace ssl::testing
