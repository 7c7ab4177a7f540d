// Automatic colour calibration over many camera settings (issue 17): for
// each carpet variant × camera seed (white balance, colour cast, carpet
// texture, marker paint), CameraRealism::hard, per camera 30 calibration
// frames of one scene, then vision with the thresholds it made on other
// frames, measured against the ground truth. Not timed (accuracy only); the
// stage times are printed for reference.
// Usage: bench_autocalibration [--smoke] [--thesis] [--plain-centroids] [--no-brightness] [--misses] [--portable] [--frames N] [--variants a,b,..] [--seeds a,b,..]
// --portable: the sparse probe without its vector path (LatticeProbe); the accuracy must not change.
// --no-brightness: one box per class for the whole image (no BrightnessModel).
// --misses: one line per robot not identified (camera, pixel, id, the blobs around it by class and area) and per
//   ball not found; near the image's edge too, where the evaluator may not count them.
// --daylight: CameraRealism::daylight on too, the evaluation frames --interval S seconds apart (default 0.8)
//   so that they span minutes of the drift; --online N: the online colour update every N frames
//   (VisionConfig::onlineColorUpdate; the extra columns give its cost per frame and what it did).
// --trace N: every N-th evaluation frame per camera, the light, the exposure loop and the online update's state.
// --classes-fixed: with --online N and --auto-exposure, the exposure loop measures every N frames but the
//   colour classes do not move (the online update's boxes and gain off).
// --auto-exposure: the station's exposure loop steers each synthetic camera's exposure
//   (VisionConfig::autoExposure, on the online update's samples: every --online N frames, 30 without it).
#include "sim/camera/AutoCalibrationTrial.h"
#include "sim/camera/SyntheticCamera.h"

#include "core/RobotPattern.h"
#include "vision/BrightnessModel.h"
#include "vision/LatticeProbe.h"

#include <opencv2/imgproc.hpp>

#include <QString>
#include <QStringList>

#include <array>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace ssl;

int main(int argc, char **argv)
{
    bool smoke = false, thesis = false, plainCentroids = false, misses = false, flat = false, withDaylight = false,
         autoExposure = false, classesFixed = false;
    int frames = 300, online = 0, trace = 0;
    double interval_s = 0.8;
    std::vector<int> variants{0, 1, 2, 3, 4}, seeds{11, 12, 13, 14};
    auto list = [](const char *s) {
        std::vector<int> v;
        for (const QString &p : QString::fromLatin1(s).split(QLatin1Char(','), Qt::SkipEmptyParts))
            v.push_back(p.toInt());
        return v;
    };
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0)
            smoke = true;
        else if (std::strcmp(argv[i], "--thesis") == 0)
            thesis = true;
        else if (std::strcmp(argv[i], "--no-brightness") == 0)
            flat = true;
        else if (std::strcmp(argv[i], "--misses") == 0)
            misses = true;
        else if (std::strcmp(argv[i], "--plain-centroids") == 0)
            plainCentroids = true;
        else if (std::strcmp(argv[i], "--portable") == 0)
            vision::LatticeProbe::setVectorEnabled(false);
        else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
            frames = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--variants") == 0 && i + 1 < argc)
            variants = list(argv[++i]);
        else if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc)
            seeds = list(argv[++i]);
        else if (std::strcmp(argv[i], "--daylight") == 0)
            withDaylight = true;
        else if (std::strcmp(argv[i], "--trace") == 0 && i + 1 < argc)
            trace = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--classes-fixed") == 0)
            classesFixed = true;
        else if (std::strcmp(argv[i], "--auto-exposure") == 0)
            autoExposure = true;
        else if (std::strcmp(argv[i], "--online") == 0 && i + 1 < argc)
            online = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--interval") == 0 && i + 1 < argc)
            interval_s = std::atof(argv[++i]);
    }
    if (smoke) {
        frames = 5;
        variants = {1};
        seeds = {1};
    }
    std::printf("auto-calibration, %s patterns, CameraRealism::hard%s, 780x580 thesis pair, 30 calibration frames, %d "
                "evaluation frames per setting%s\n",
                thesis ? "thesis" : "SSL", withDaylight ? " + daylight" : "", thesis ? 3 * frames : frames,
                online > 0 ? ", online colour update on" : "");
    if (autoExposure)
        std::printf("auto exposure on\n");
    if (withDaylight)
        std::printf("evaluation frames %.2f s apart (%.0f s of daylight)\n", interval_s, interval_s * (thesis ? 3 * frames : frames));
    std::printf("%-8s %-6s %10s %9s %9s %9s %9s %9s %8s %8s %8s  warnings\n", "carpet", "seed", "robot-frm", "id %",
                "pos med", "pos p99", "ori med", "ori p99", "phantom", "balls %", "total ms");
    std::int64_t allFrames = 0, allCorrect = 0;
    for (int v : variants)
        for (int s : seeds) {
            sim::AutoCalibrationTrial::Options o;
            o.scheme = thesis ? PatternScheme::Thesis : PatternScheme::SslStandard;
            o.realism = sim::CameraRealism::hard(std::uint64_t(s), v);
            o.calibrationFrames = thesis ? 60 : 30;
            o.calibrationSceneSeed = std::uint64_t(s) + 1;
            o.evaluationSceneSeed = std::uint64_t(s) + 2;
            o.evaluationFrames = thesis ? 3 * frames : frames;
            o.refineThesisPatches = !plainCentroids;
            o.brightnessModel = !flat;
            if (withDaylight) {
                o.realism.daylight = sim::RealismKnob::on();
                o.evaluationInterval_s = interval_s;
            }
            o.onlineColorUpdate = online > 0 && !classesFixed;
            o.onlineUpdateEvery_frames = online > 0 ? online : 30;
            o.autoExposure = autoExposure;
            if (trace > 0)
                o.onFrame = [trace, realism = o.realism, n = 0](const sim::CameraFrame &f, const vision::VisionResult &r,
                                                               const vision::ColorThresholds &) mutable {
                    if (n++ % (2 * trace) >= 2)
                        return;
                    const cv::Vec3f g = sim::SyntheticCamera::daylightGain(realism, f.captureTime_s);
                    QString classes;
                    for (const auto &c : r.online.classes)
                        classes += QStringLiteral(" %1(%2,%3,%4 w%5)").arg(c.name.left(2)).arg(c.offset[0]).arg(c.offset[1])
                                       .arg(c.offset[2]).arg(c.widened);
                    std::printf("TRACE t %6.1f cam %d light %.3f (B %.3f G %.3f R %.3f) exposure %.3f carpet %.1f/%.1f peak %.0f "
                                "gain %.3f robots %zu%s\n",
                                f.captureTime_s, f.cameraId, sim::SyntheticCamera::daylightLevel(realism, f.captureTime_s), g[0],
                                g[1], g[2], f.exposure, r.exposure.carpetY, r.exposure.referenceCarpetY, r.exposure.peak,
                                r.online.gain, r.detections.robots.size(), qPrintable(classes));
                };
            if (misses)
                o.onFrame = [traced = o.onFrame](const sim::CameraFrame &f, const vision::VisionResult &r,
                                                 const vision::ColorThresholds &t) {
                    if (traced)
                        traced(f, r, t);
                    constexpr double kEdge_px = 2.0, kNear_px = 22.0; // the evaluator counts robots near the edge too
                    for (const sim::ObjectTruth &tr : f.truth) {
                        if (tr.kind == sim::ObjectTruth::Kind::Ball && !tr.occluded && tr.pixel.x() >= kEdge_px
                            && tr.pixel.y() >= kEdge_px && tr.pixel.x() <= f.image.cols - kEdge_px
                            && tr.pixel.y() <= f.image.rows - kEdge_px) {
                            bool found = false;
                            for (const auto &d : r.detections.balls)
                                found = found || (d.position_m - tr.position_m).norm() <= 0.08;
                            QString blobs;
                            for (const auto &b : r.blobs)
                                if ((b.centroid - tr.pixel).norm() < kNear_px)
                                    blobs += QStringLiteral(" %1:%2@%3,%4").arg(t.classes[std::size_t(b.classIndex)].name)
                                                 .arg(b.area_px).arg(b.centroid.x() - tr.pixel.x(), 0, 'f', 0)
                                                 .arg(b.centroid.y() - tr.pixel.y(), 0, 'f', 0);
                            if (!found)
                                std::printf("MISS cam %d frame %llu px %.0f,%.0f ball |%s\n", f.cameraId,
                                            (unsigned long long)f.frameNumber, tr.pixel.x(), tr.pixel.y(), qPrintable(blobs));
                            continue;
                        }
                        if (tr.kind != sim::ObjectTruth::Kind::Robot || tr.occluded || tr.pixel.x() < kEdge_px
                            || tr.pixel.y() < kEdge_px || tr.pixel.x() > f.image.cols - kEdge_px
                            || tr.pixel.y() > f.image.rows - kEdge_px)
                            continue;
                        bool ok = false;
                        QString other;
                        for (const auto &d : r.detections.robots) {
                            const double dist = (d.position_m - tr.position_m).norm();
                            if (dist <= 0.08 && d.robot == tr.robot)
                                ok = true;
                            else if (dist <= 0.08)
                                other += QStringLiteral(" det %1%2").arg(d.robot.team == Team::Blue ? "B" : "Y").arg(d.robot.id);
                        }
                        if (ok)
                            continue;
                        QString blobs;
                        for (const auto &b : r.blobs)
                            if ((b.centroid - tr.pixel).norm() < kNear_px)
                                blobs += QStringLiteral(" %1:%2@%3,%4")
                                             .arg(t.classes[std::size_t(b.classIndex)].name)
                                             .arg(b.area_px)
                                             .arg(b.centroid.x() - tr.pixel.x(), 0, 'f', 0)
                                             .arg(b.centroid.y() - tr.pixel.y(), 0, 'f', 0);
                        // The colour at the robot's centre, normalised as vision sees it (YCrCb, median of 3 × 3).
                        const cv::Rect at(int(tr.pixel.x()) - 1, int(tr.pixel.y()) - 1, 3, 3);
                        cv::Mat norm, ycc;
                        vision::BrightnessModel::normaliseBgr(f.image(at), norm, t.brightness.tiles(f.image.cols, f.image.rows),
                                                              at.tl());
                        cv::cvtColor(norm, ycc, cv::COLOR_BGR2YCrCb);
                        std::array<std::vector<int>, 3> ch;
                        for (int y = 0; y < 3; ++y)
                            for (int x = 0; x < 3; ++x)
                                for (int c = 0; c < 3; ++c)
                                    ch[std::size_t(c)].push_back(ycc.at<cv::Vec3b>(y, x)[c]);
                        for (auto &values : ch)
                            std::nth_element(values.begin(), values.begin() + 4, values.end());
                        blobs += QStringLiteral(" | centre YCrCb %1/%2/%3").arg(ch[0][4]).arg(ch[1][4]).arg(ch[2][4]);
                        // The boxes in use: the team's and the two marker classes.
                        for (const auto &k : t.classes)
                            if (k.name == (tr.robot.team == Team::Blue ? QStringLiteral("blue") : QStringLiteral("yellow"))
                                || k.name == QLatin1String("pink") || k.name == QLatin1String("green"))
                                blobs += QStringLiteral(" | %1 %2-%3/%4-%5/%6-%7").arg(k.name).arg(k.low[0]).arg(k.high[0])
                                             .arg(k.low[1]).arg(k.high[1]).arg(k.low[2]).arg(k.high[2]);
                        const auto cc = RobotPattern::sslCornerColors(tr.robot.id);
                        QString want;
                        for (auto c : cc)
                            want += c == RobotPatternColor::Pink ? QLatin1Char('p') : QLatin1Char('g');
                        std::printf("MISS cam %d frame %llu px %.0f,%.0f %s%d want(FL,FR,RR,RL)=%s%s |%s\n", f.cameraId,
                                    (unsigned long long)f.frameNumber, tr.pixel.x(), tr.pixel.y(),
                                    tr.robot.team == Team::Blue ? "B" : "Y", tr.robot.id, qPrintable(want),
                                    qPrintable(other), qPrintable(blobs));
                    }
                };
            const auto out = sim::AutoCalibrationTrial::run(o);
            int warnings = 0;
            for (const auto &c : out.cameras)
                warnings += int(c.report.warnings.size());
            if (!out.calibrated) {
                std::printf("%-8d %-6d calibration failed: %s\n", v, s,
                            qPrintable(out.cameras.front().report.error + " / " + out.cameras.back().report.error));
                continue;
            }
            const auto &a = out.accuracy;
            allFrames += a.robotFrames;
            allCorrect += a.robotsCorrect;
            std::printf("%-8d %-6d %10lld %9.3f %9.2f %9.2f %9.2f %9.2f %8lld %8.2f %8.3f  %d\n", v, s,
                        (long long)a.robotFrames, 100.0 * a.idAccuracy, a.robotPositionMedian_mm,
                        a.robotPositionP99_mm, a.orientationMedian_deg, a.orientationP99_deg, (long long)a.phantoms,
                        a.ballFrames ? 100.0 * double(a.ballsFound) / double(a.ballFrames) : 0.0, out.totalMedian_ms,
                        warnings);
            if (online > 0)
                for (const auto &c : out.cameras) {
                    const auto &st = c.online;
                    std::printf("    camera %d online: %d updates, %d box moves (rebuilds %.0f ms in all), %d gain moves, "
                                "gain %.3f, max offset %d, refused %d, shrunk %d, starved %d, max carpet share %.4f %%; "
                                "update cost median %.4f ms, max %.2f ms per frame (mean %.4f)\n",
                                c.cameraId, st.updates, st.boxMoves, st.rebuild_ms, st.gainMoves, st.gain, st.maxOffset(),
                                st.refused, st.shrunk, st.starved, 100.0 * st.maxCarpetShare, out.onlineMedian_ms,
                                out.onlineMax_ms, st.meanPerFrame_ms);
                }
            if (autoExposure)
                for (const auto &c : out.cameras)
                    std::printf("    camera %d exposure: %d updates, %d moves (%d for the markers' headroom, %d at a limit), "
                                "exposure %.3f–%.3f, last %.3f (carpet %.1f, reference %.1f, peak %.0f), white balance %d moves, "
                                "last blue %.3f red %.3f\n",
                                c.cameraId, c.exposure.updates, c.exposure.moves, c.exposure.headroomMoves, c.exposure.atLimit,
                                c.minExposure, c.maxExposure, c.exposure.exposure, c.exposure.carpetY,
                                c.exposure.referenceCarpetY, c.exposure.peak, c.exposure.balanceMoves, c.exposure.balance[0],
                                c.exposure.balance[1]);
            if (std::getenv("SSL_BENCH_VERBOSE"))
                for (const auto &c : out.cameras)
                {
                    std::printf("camera %d:\n%s", c.cameraId, qPrintable(c.report.summaryText()));
                    if (c.report.thresholds)
                        for (const auto &k : c.report.thresholds->classes)
                            std::printf("    %-7s Y %3d-%3d  Cr %3d-%3d  Cb %3d-%3d\n", qPrintable(k.name), k.low[0], k.high[0],
                                        k.low[1], k.high[1], k.low[2], k.high[2]);
                    for (const auto &k : c.report.classes)
                        std::printf("    %-7s mean %.0f/%.0f/%.0f inside %.3f\n", qPrintable(k.name), k.mean[0], k.mean[1], k.mean[2], k.samplesInside);
                }
        }
    std::printf("all settings: id %.4f %% of %lld robot-frames\n",
                allFrames ? 100.0 * double(allCorrect) / double(allFrames) : 0.0, (long long)allFrames);
    return 0;
}
