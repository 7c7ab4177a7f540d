// The match loop's own cost per camera frame (wall clock): frame taken from
// the source → vision → tracker → tasks + collision guard → commands left
// the sink, i.e. the capture→command latency the station adds (camera
// exposure and the simulator's rendering excluded). Three set-ups: the
// thesis's two robots through two rendered 780×580 cameras; 22 robots
// through the same cameras; 22 robots on direct detections. Baseline in the
// same run: the thesis's first vision stage alone (cvtColor to YCrCb plus one
// inRange per colour class) on the same frames.
// Usage: bench_match_loop [--smoke]
#include "loop/Engine.h"
#include "loop/SimulatedVisionSource.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "sim/camera/PixelFormatConverter.h"
#include "vision/ThresholdsFile.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

using namespace ssl;

namespace {

struct Figures
{
    double p50_us = 0, p99_us = 0, max_us = 0;
    double sourceP50_us = 0; // of which taking the frames from the source (vision, for cameras)
    size_t cycles = 0;
};

Figures percentiles(std::vector<double> v)
{
    Figures f;
    if (v.empty())
        return f;
    std::sort(v.begin(), v.end());
    f.p50_us = v[v.size() / 2];
    f.p99_us = v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1)];
    f.max_us = v.back();
    f.cycles = v.size();
    return f;
}

sim::Scenario load(const char *name)
{
    const auto l = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QString::fromLatin1(name)));
    if (!l.scenario) {
        std::fprintf(stderr, "%s\n", qPrintable(l.error));
        std::exit(1);
    }
    return *l.scenario;
}

// Runs the loop on virtual time and records each cycle's wall time; with
// cameras, also keeps the rendered frames for the baseline.
Figures runLoop(const sim::Scenario &scenario, bool cameras, double seconds, std::vector<cv::Mat> *framesOut,
                double *renderMsPerFrame, int width = 780, int height = 580)
{
    sim::SimulationSession::Options o;
    if (cameras)
        o.output = sim::SimulationSession::Output::CameraFrames;
    o.rig.width_px = width;
    o.rig.height_px = height;
    auto session = std::make_shared<sim::SimulationSession>(scenario, o);
    loop::Engine engine;
    engine.useSimulation(session);
    std::shared_ptr<loop::SimulatedVisionSource> vision;
    if (cameras) {
        const auto th = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath());
        vision = std::make_shared<loop::SimulatedVisionSource>(session, *th.thresholds);
        engine.setSource(vision);
    }
    // Every robot of ours gets a goal on a circle, so tasks and the guard work.
    int k = 0;
    for (const auto &r : scenario.robots) {
        if (r.id.team != Team::Blue)
            continue;
        const double a = 2.0 * M_PI * k++ / 11.0;
        engine.setIntent(loop::GoToIntent{r.id, {{-1.5 + std::cos(a), std::sin(a)}, std::nullopt}});
    }
    std::vector<double> loopUs, sourceUs;
    double renderMs = 0.0;
    size_t renderFrames = 0;
    std::uint64_t lastCycle = 0;
    const double step = session->world().config().physicsStep_s;
    while (session->time() < seconds) {
        const auto t0 = std::chrono::steady_clock::now();
        session->advance(step); // physics, firmware and (on frame steps) rendering
        const auto t1 = std::chrono::steady_clock::now();
        engine.cycle();
        const auto snap = engine.snapshot();
        if (snap && snap->cycle != lastCycle) {
            lastCycle = snap->cycle;
            loopUs.push_back(snap->timings.total_us);
            sourceUs.push_back(snap->timings.source_us);
            renderMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
            ++renderFrames;
        }
    }
    if (renderMsPerFrame)
        *renderMsPerFrame = renderFrames ? renderMs / static_cast<double>(renderFrames) : 0.0;
    if (framesOut && vision) {
        for (int id : vision->cameraIds())
            framesOut->push_back(vision->snapshot(id, 1.0).image.clone());
    }
    // Skip the first cycles (look-up-table warm-up, track start).
    if (loopUs.size() > 20) {
        loopUs.erase(loopUs.begin(), loopUs.begin() + 10);
        sourceUs.erase(sourceUs.begin(), sourceUs.begin() + 10);
    }
    Figures f = percentiles(loopUs);
    f.sourceP50_us = percentiles(sourceUs).p50_us;
    return f;
}

double thesisFirstStageUs(const std::vector<cv::Mat> &frames, int repetitions)
{
    // cvtColor to YCrCb and one inRange per class (7 classes) for each camera's frame.
    std::vector<double> t;
    cv::Mat ycrcb, mask;
    for (int r = 0; r < repetitions; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (const cv::Mat &f : frames) {
            cv::cvtColor(f, ycrcb, cv::COLOR_BGR2YCrCb);
            for (int c = 0; c < 7; ++c)
                cv::inRange(ycrcb, cv::Scalar(20 + c, 100, 100), cv::Scalar(255, 180 + c, 200), mask);
        }
        t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void print(const char *name, const Figures &f, double frame_us)
{
    std::printf("  %-40s p50 %6.0f us (source/vision %6.0f)  p99 %6.0f us  max %6.0f us  (%zu frames; p99 = %.1f %% of a "
                "60 fps frame)\n",
                name, f.p50_us, f.sourceP50_us, f.p99_us, f.max_us, f.cycles, 100.0 * f.p99_us / frame_us);
}

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const double seconds = smoke ? 0.5 : 6.0;
    constexpr double kFrame_us = 1e6 / 60.0;
    std::printf("Match loop per camera frame, wall clock (%s):\n", smoke ? "smoke" : "full");

    std::vector<cv::Mat> frames;
    double render2 = 0, render22 = 0;
    const Figures two = runLoop(load("thesis-testbed"), true, seconds, &frames, &render2);
    const Figures full = runLoop(load("division-b-11v11"), true, seconds, nullptr, &render22);
    const Figures direct = runLoop(load("division-b-11v11"), false, seconds, nullptr, nullptr);
    double renderBig = 0;
    const Figures big = runLoop(load("division-b-11v11"), true, seconds, nullptr, &renderBig, 1280, 1024);
    print("2 robots, 2 cameras 780x580 + vision", two, kFrame_us);
    print("22 robots, 2 cameras 780x580 + vision", full, kFrame_us);
    print("22 robots, 2 cameras 1280x1024 + vision", big, kFrame_us);
    print("22 robots, direct detections", direct, kFrame_us);
    std::printf("  simulator rendering (not station cost): %.2f ms per frame pair (2 robots), %.2f ms (22), %.2f ms "
                "(22, 1280x1024)\n",
                render2, render22, renderBig);
    if (frames.size() == 2) {
        const double baseline = thesisFirstStageUs(frames, smoke ? 3 : 50);
        std::printf("  baseline, thesis first stage only (cvtColor + 7 inRange, both frames): %.0f us\n", baseline);
        std::printf("  ratio baseline / whole loop (p50), 2 robots: %.1fx; 22 robots: %.1fx\n", baseline / two.p50_us,
                    baseline / full.p50_us);
    }
    return 0;
}
