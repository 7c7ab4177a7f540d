// Render time per frame of the synthetic overhead camera at 780 × 580 and
// 1280 × 1024 (one core), 22 moving robots + ball on a Division B field,
// against a naive baseline measured in the same run: the same frame with
// the static background re-rendered per pixel instead of copied from the
// cache. Also: the realism knobs on (noise, blur, lighting, …) and the
// YUYV / Bayer output paths.
// Usage: bench_synthetic_camera [--smoke] [--png DIR]
#include "BenchTimer.h"

#include "sim/camera/CameraRig.h"
#include "sim/camera/SyntheticCamera.h"

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

using namespace ssl;
using namespace ssl::sim;

namespace {

constexpr double kFramePeriod60_ms = 1000.0 / 60.0;

volatile std::size_t g_sink = 0;

// 11 robots per team spread over the field, all moving, plus a rolling ball.
WorldTruth scene(const FieldGeometry &field, double t)
{
    WorldTruth w;
    w.time_s = t;
    for (int team = 0; team < 2; ++team) {
        for (int i = 0; i < 11; ++i) {
            RobotTruth r;
            r.robot = {team == 0 ? Team::Blue : Team::Yellow, i};
            const double sx = team == 0 ? -1.0 : 1.0;
            r.position_m = {sx * (0.4 + 0.38 * i) + 0.3 * std::sin(t + i),
                            (i % 2 == 0 ? 1.0 : -1.0) * (0.25 * i) * field.halfWidth() / 3.0};
            r.orientation_rad = 0.7 * i + team + 0.5 * t;
            r.velocity_mps = {1.2 * std::cos(0.3 * i + t), 0.8 * std::sin(0.5 * i)};
            r.angularVelocity_radps = 0.5 * (i % 3);
            w.robots.push_back(r);
        }
    }
    BallTruth b;
    b.position_m = {-1.2 + 0.2 * t, 0.6, 0.0215};
    b.velocity_mps = {2.5, 1.0, 0.0};
    w.ball = b;
    return w;
}

} // namespace

int main(int argc, char **argv)
{
    bool smoke = false;
    std::string pngDir;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0)
            smoke = true;
        else if (std::strcmp(argv[i], "--png") == 0 && i + 1 < argc)
            pngDir = argv[++i];
    }
    cv::setNumThreads(1); // one core, as the issue asks
    const int reps = smoke ? 3 : 40;
    const int naiveReps = smoke ? 1 : 5;
    const FieldGeometry field = FieldGeometry::divisionB();

    std::printf("synthetic camera, Division B, camera 0 of the thesis pair, 22 robots + ball, one core\n");
    std::printf("median of %d frames (baseline: %d)\n", reps, naiveReps);
    std::printf("%-11s %9s %10s %10s %10s %10s %12s %8s %9s\n", "resolution", "setup ms", "bgr ms", "typical ms",
                "yuyv ms", "bayer ms", "baseline ms", "ratio", "60fps ms");
    for (const auto &res : {std::pair<int, int>{780, 580}, std::pair<int, int>{1280, 1024}}) {
        CameraRig::Options ro;
        ro.width_px = res.first;
        ro.height_px = res.second;
        const CameraRig rig = CameraRig::thesisPair(field, ro);

        SyntheticCamera::Options plain;
        plain.field = field;
        const auto t0 = std::chrono::steady_clock::now();
        SyntheticCamera cam(0, rig.camera(0), plain);
        const double setupMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

        SyntheticCamera::Options typicalOpt = plain;
        typicalOpt.realism = CameraRealism::typical(7);
        SyntheticCamera typical(0, rig.camera(0), typicalOpt);
        SyntheticCamera::Options yuyvOpt = typicalOpt;
        yuyvOpt.format = PixelFormat::Yuyv;
        SyntheticCamera yuyv(0, rig.camera(0), yuyvOpt);
        SyntheticCamera::Options bayerOpt = typicalOpt;
        bayerOpt.format = PixelFormat::BayerBg;
        SyntheticCamera bayer(0, rig.camera(0), bayerOpt);

        std::uint64_t n = 0;
        auto timed = [&](SyntheticCamera &c, int r, bool cached) {
            return medianMs(r, [&] {
                const WorldTruth w = scene(field, 0.016 * double(n));
                const CameraFrame f = cached ? c.render(w, n) : c.renderWithoutCache(w, n);
                ++n;
                g_sink = g_sink + f.image.total() + f.truth.size();
            });
        };
        const double bgrMs = timed(cam, reps, true);
        const double typicalMs = timed(typical, reps, true);
        const double yuyvMs = timed(yuyv, reps, true);
        const double bayerMs = timed(bayer, reps, true);
        const double naiveMs = timed(cam, naiveReps, false);
        char name[32];
        std::snprintf(name, sizeof name, "%dx%d", res.first, res.second);
        std::printf("%-11s %9.1f %10.3f %10.3f %10.3f %10.3f %12.3f %7.1fx %9.1f\n", name, setupMs, bgrMs, typicalMs,
                    yuyvMs, bayerMs, naiveMs, naiveMs / bgrMs, kFramePeriod60_ms);

        if (!pngDir.empty()) {
            const WorldTruth w = scene(field, 1.0);
            for (int id = 0; id < rig.size(); ++id) {
                SyntheticCamera c(id, rig.camera(id), typicalOpt);
                cv::imwrite(pngDir + "/synthetic_" + name + "_cam" + std::to_string(id) + ".png",
                            c.render(w, 1).image);
                SyntheticCamera p(id, rig.camera(id), plain);
                cv::imwrite(pngDir + "/synthetic_" + name + "_cam" + std::to_string(id) + "_plain.png",
                            p.render(w, 1).image);
            }
        }
    }
    std::printf("(bgr: realism off; typical: every realism knob on at strength 1; yuyv/bayer: typical + "
                "conversion; ratio = baseline / bgr)\n");
    return 0;
}
