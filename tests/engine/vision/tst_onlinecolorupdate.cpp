// The slow online colour update (issue 17): follows daylight without letting
// a class drift onto the carpet. The daylight is CameraRealism::daylight on
// the hard camera (held-out carpets and seeds, as tst_autocolorcalibrator):
// the thresholds are calibrated automatically on the first half second, then
// vision runs over minutes of frame time while the hall's light level and
// colour drift. The carpet a class holds is measured on the bare field
// rendered at the same moment (every pixel, not the update's own samples).
// `--long`: 3× the frames.
#include "../../common/HardThesisCamera.h"

#include "sim/camera/AutoCalibrationTrial.h"
#include "vision/ColorLut.h"
#include "vision/OnlineColorUpdate.h"
#include "vision/VisionPipeline.h"
#include "vision/AutoColorCalibrator.h"

#include <QtTest>

#include <algorithm>
#include <cstring>
#include <map>

using namespace ssl;
using namespace ssl::vision;

namespace {
int g_scale = 1;

// Share of the bare field's pixels (carpet, lines, goals, surround) that a class's box holds,
// as the segmenter classifies them (brightness-normalised), per class.
std::map<QString, double> bareFieldShares(const cv::Mat &bgr, const ColorThresholds &t)
{
    const ColorLut lut(t);
    const std::uint8_t *table = lut.table(ImageFormat::Bgr);
    cv::Mat norm;
    BrightnessModel::normaliseBgr(bgr, norm, t.brightness.tiles(bgr.cols, bgr.rows));
    std::vector<int> count(t.classes.size() + 1, 0);
    for (int y = 0; y < norm.rows; ++y) {
        const cv::Vec3b *p = norm.ptr<cv::Vec3b>(y);
        for (int x = 0; x < norm.cols; ++x)
            ++count[table[ColorLut::bgrIndex(p[x][0], p[x][1], p[x][2])]];
    }
    std::map<QString, double> out;
    for (std::size_t k = 0; k < t.classes.size(); ++k)
        out[t.classes[k].name] = double(count[k + 1]) / double(norm.total());
    return out;
}

struct DriftRun
{
    sim::AutoCalibrationTrial::Outcome outcome;
    double maxBareShare = 0.0; // over the checks, the largest share of the bare field in any class
    QString maxBareClass;
    std::map<int, std::pair<int, int>> bins; // 20 s of frame time → (robots seen whole, identified)
};

// One trial over the drift; every checkEvery-th frame of each camera, the bare field at that moment.
DriftRun driftRun(const sim::CameraRealism &realism, std::uint64_t seed, bool online, int frames, double interval_s)
{
    const FieldGeometry field = FieldGeometry::divisionB();
    const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
    std::vector<sim::SyntheticCamera> bare = sim::SyntheticCamera::fromRig(rig, testing::HardThesisCamera::cameraOptions(realism));
    DriftRun run;
    constexpr int kCheckEvery = 40;
    int seen = 0;
    sim::AutoCalibrationTrial::Options o;
    o.realism = realism;
    o.calibrationSceneSeed = seed + 1;
    o.evaluationSceneSeed = seed + 2;
    o.evaluationFrames = frames;
    o.evaluationInterval_s = interval_s;
    o.onlineColorUpdate = online;
    o.onlineUpdateEvery_frames = 2;
    o.onFrame = [&](const sim::CameraFrame &f, const VisionResult &res, const ColorThresholds &t) {
        constexpr double kEdge_px = 30.0;
        auto &bin = run.bins[int(f.captureTime_s / 20.0)];
        for (const sim::ObjectTruth &tr : f.truth) {
            if (tr.kind != sim::ObjectTruth::Kind::Robot || tr.occluded || tr.pixel.x() < kEdge_px || tr.pixel.y() < kEdge_px
                || tr.pixel.x() > f.image.cols - kEdge_px || tr.pixel.y() > f.image.rows - kEdge_px)
                continue;
            ++bin.first;
            for (const auto &d : res.detections.robots)
                if (d.robot == tr.robot && (d.position_m - tr.position_m).norm() < 0.08) {
                    ++bin.second;
                    break;
                }
        }
        if (seen++ % kCheckEvery != 0)
            return;
        sim::WorldTruth empty;
        empty.time_s = f.captureTime_s;
        for (sim::SyntheticCamera &c : bare)
            if (c.cameraId() == f.cameraId)
                for (const auto &[name, share] : bareFieldShares(c.render(empty, f.frameNumber).image, t))
                    if (share > run.maxBareShare)
                        run.maxBareShare = share, run.maxBareClass = name;
    };
    run.outcome = sim::AutoCalibrationTrial::run(o);
    return run;
}

void report(const char *what, const DriftRun &r, const sim::CameraRealism &realism)
{
    if (qEnvironmentVariableIsSet("SSL_ONLINE_VERBOSE"))
        for (const auto &[b, c] : r.bins)
            qInfo("  %3d–%3d s: light %.2f–%.2f, ids %d/%d", 20 * b, 20 * b + 20,
                  sim::SyntheticCamera::daylightLevel(realism, 20.0 * b), sim::SyntheticCamera::daylightLevel(realism, 20.0 * b + 20),
                  c.second, c.first);
    const auto &s = r.outcome.accuracy;
    qInfo("%s: %lld robot-frames, ids %.3f %%, position median %.2f mm, balls %lld/%lld; bare field in a box at most "
          "%.4f %% (%s); update cost median %.4f ms max %.2f ms per frame",
          what, (long long)s.robotFrames, 100.0 * s.idAccuracy, s.robotPositionMedian_mm, (long long)s.ballsFound,
          (long long)s.ballFrames, 100.0 * r.maxBareShare, qPrintable(r.maxBareClass), r.outcome.onlineMedian_ms,
          r.outcome.onlineMax_ms);
    for (const auto &c : r.outcome.cameras) {
        const OnlineUpdateStatus &st = c.online;
        QString moves;
        for (const auto &m : st.classes)
            moves += QStringLiteral(" %1(%2,%3,%4; %5 px)").arg(m.name).arg(m.offset[0]).arg(m.offset[1]).arg(m.offset[2]).arg(m.samples);
        qInfo("  camera %d: %d updates, %d box moves, %d gain moves, gain %.3f, refused %d, shrunk %d, starved %d, "
              "rebuilds %.0f ms;%s",
              c.cameraId, st.updates, st.boxMoves, st.gainMoves, st.gain, st.refused, st.shrunk, st.starved,
              st.rebuild_ms, qPrintable(moves));
    }
}

// The light level's range over [0, span_s].
std::pair<double, double> levelRange(const sim::CameraRealism &r, double span_s)
{
    double lo = 1e9, hi = -1e9;
    for (double t = 0.0; t <= span_s; t += 0.5) {
        const double l = sim::SyntheticCamera::daylightLevel(r, t);
        lo = std::min(lo, l), hi = std::max(hi, l);
    }
    return {lo, hi};
}

// 1000 carpet pixels of one colour, and `dots` confirmed dots of class 0 (keys 0, 1, …) reading (150, classCr, 95).
OnlineColorUpdate::Samples samples(int carpetY, int carpetCr, int classCr, int dots)
{
    OnlineColorUpdate::Samples s;
    s.width = 780, s.height = 580;
    s.carpet.assign(1000, {{std::uint8_t(carpetY), std::uint8_t(carpetCr), 100}});
    for (int k = 0; k < dots; ++k) {
        OnlineColorUpdate::Dot d;
        d.key = std::uint32_t(k);
        d.median = {{150.0, double(classCr), 95.0}};
        d.pixels = 10;
        s.dots.push_back(d);
    }
    return s;
}

ColorThresholds oneBox()
{
    ColorThresholds t;
    ColorClass c;
    c.name = classnames::green();
    c.low = {{100, 80, 80}};
    c.high = {{200, 110, 110}};
    t.classes.push_back(c);
    return t;
}

} // namespace

class TstOnlineColorUpdate : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void daylightIsTheLightOfTheFramesTime()
    {
        // Only the daylight on: the bare field's mean per channel follows the gain of its time stamp.
        sim::CameraRealism r;
        r.daylight = sim::RealismKnob::on();
        r.seed = 7;
        QCOMPARE(sim::SyntheticCamera::daylightGain(r, 0.0), cv::Vec3f(1.f, 1.f, 1.f));
        const auto [lo, hi] = levelRange(r, 600.0);
        QVERIFY2(lo >= 1.0 - sim::CameraRealism::kDaylightLevelSpread - 1e-9 && hi <= 1.0 + sim::CameraRealism::kDaylightLevelSpread + 1e-9,
                 qPrintable(QStringLiteral("%1–%2").arg(lo).arg(hi)));
        QVERIFY(hi - lo > 0.3); // it does drift within ten minutes
        testing::HardThesisCamera cam(r, 3);
        sim::WorldTruth w;
        const cv::Scalar m0 = cv::mean(cam.camera.render(w, 1).image);
        double tMax = 0.0, far = 0.0; // the moment furthest from the start's light within the first 5 min
        for (double t = 0.0; t <= 300.0; t += 1.0)
            if (std::abs(sim::SyntheticCamera::daylightLevel(r, t) - 1.0) > far)
                far = std::abs(sim::SyntheticCamera::daylightLevel(r, t) - 1.0), tMax = t;
        w.time_s = tMax;
        const cv::Mat later = cam.camera.render(w, 2).image;
        const cv::Scalar m1 = cv::mean(later);
        const cv::Vec3f g = sim::SyntheticCamera::daylightGain(r, tMax);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(m1[c] / m0[c] - g[c]) < 0.01 * g[c] + 0.6 / m0[c],
                     qPrintable(QStringLiteral("channel %1: %2 vs %3").arg(c).arg(m1[c] / m0[c]).arg(g[c])));
        // Deterministic per seed and time; another seed, another drift.
        QVERIFY(cv::norm(later, cam.camera.render(w, 2).image, cv::NORM_INF) == 0.0);
        sim::CameraRealism other = r;
        other.seed = 8;
        QVERIFY(sim::SyntheticCamera::daylightGain(other, tMax) != g);
        // Off by default.
        QCOMPARE(sim::SyntheticCamera::daylightGain(sim::CameraRealism::hard(7, 1), tMax), cv::Vec3f(1.f, 1.f, 1.f));
    }

    void stepTowardTheSamplesButNotOntoTheCarpet()
    {
        // One green box Cr 80–110; the carpet sits at Cr 113, just outside it.
        // Ten dots read Cr 95 (their references, first step), then 100: over the
        // window of 10 readings of shift 0 and 10 of shift 5 the median (the
        // 11th) is 5, so the box wants +5. Step 2: +4 (kMaxStep) → Cr 84–114
        // holds all the carpet; half of it, +2 → Cr 82–112, none: shrunk and
        // taken. Step 3: the 3 missing levels (> kDeadband 2) → 85–115, half
        // (+1) → 83–113: both hold the carpet, refused.
        OnlineColorUpdate u;
        u.reset(oneBox());
        u.step(samples(150, 113, 95, 10));
        QCOMPARE(u.status().classes[0].offset, (std::array<int, 3>{{0, 0, 0}}));
        auto st = u.step(samples(150, 113, 100, 10));
        QVERIFY(st.boxesChanged);
        QCOMPARE(u.status().shrunk, 1);
        QCOMPARE(u.status().classes[0].offset, (std::array<int, 3>{{0, 2, 0}}));
        QCOMPARE(int(u.current().classes[0].high[1]), 112);
        st = u.step(samples(150, 113, 100, 10));
        QVERIFY(!st.boxesChanged);
        QCOMPARE(u.status().refused, 1);
        QCOMPARE(u.status().classes[0].offset, (std::array<int, 3>{{0, 2, 0}}));
        u.step(samples(150, 113, 100, 10));
        QCOMPARE(u.status().refused, 2);
        QCOMPARE(u.status().classes[0].carpetShare, 0.0);
        QCOMPARE(u.status().gain, 1.0); // the carpet's brightness never changed
    }

    void fewSamplesNoMove()
    {
        // Two dots a frame: after three frames the window holds 6 readings (< kMinDots = 8),
        // so however far they moved (Cr 95 → 120) the box stays; the fourth frame makes 8.
        OnlineColorUpdate u;
        u.reset(oneBox());
        u.step(samples(150, 140, 95, 2));
        QCOMPARE(u.status().starved, 1);
        u.step(samples(150, 140, 120, 2));
        u.step(samples(150, 140, 120, 2));
        QCOMPARE(u.status().starved, 3);
        QCOMPARE(u.status().classes[0].offset, (std::array<int, 3>{{0, 0, 0}}));
        u.step(samples(150, 140, 120, 2)); // shifts 0, 0, 25 × 6: median 25, +4 (kMaxStep)
        QCOMPARE(u.status().classes[0].offset, (std::array<int, 3>{{0, 4, 0}}));
        // No dots at all (no robots): nothing moves, nothing is counted as starved.
        OnlineColorUpdate v;
        v.reset(oneBox());
        for (int i = 0; i < 6; ++i)
            v.step(samples(150, 140, 120, 0));
        QCOMPARE(v.status().starved, 0);
        QCOMPARE(v.status().classes[0].offset, (std::array<int, 3>{{0, 0, 0}}));
    }

    void gainFollowsTheCarpetsBrightness()
    {
        // Carpet Y 150 (reference), then 159 (6 % more light): wanted
        // ln(159/150) / ln(1.015) = 3.91 levels, at most kMaxGainLevels = 3 a step
        // → gain 1.015³ = 1.04568. Then the carpet reads 152 at that gain: 0.89
        // level off, under one level: no change.
        OnlineColorUpdate u;
        u.reset(oneBox());
        u.step(samples(150, 140, 95, 10));
        auto st = u.step(samples(159, 140, 95, 10));
        QVERIFY(st.gainChanged);
        QCOMPARE(u.status().gain, std::pow(1.015, 3));
        OnlineColorUpdate::Samples s = samples(152, 140, 95, 10);
        s.gain = u.status().gain;
        st = u.step(s);
        QVERIFY(!st.gainChanged);
        // The hand-made thresholds had no brightness model: now a constant one of that gain.
        const BrightnessModel b = u.current().brightness;
        QVERIFY(!b.isIdentity());
        QVERIFY(std::abs(b.gainAt(10, 500) - 1.04568) < 1e-4);
    }

    void idsThroughTheDaylightDrift_data()
    {
        // strength: of CameraRealism::daylight (0.5: light 0.8–1.2, 1: 0.6–1.4).
        // minOn: the 99.9 % at half strength; at full strength the dots
        // clip above ~1.25 × the light and drown in noise near 0.7 × (README:
        // 97.7 % measured; not the target).
        QTest::addColumn<int>("variant");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("strength");
        QTest::addColumn<double>("minOn");
        QTest::newRow("carpet 3, camera seed 101, daylight 0.5") << 3 << 101 << 0.5 << 0.999;
        QTest::newRow("carpet 0, camera seed 303, daylight 1") << 0 << 303 << 1.0 << 0.97;
    }
    void idsThroughTheDaylightDrift()
    {
        QFETCH(int, variant);
        QFETCH(int, seed);
        QFETCH(double, strength);
        QFETCH(double, minOn);
        sim::CameraRealism r = sim::CameraRealism::hard(std::uint64_t(seed), variant);
        r.daylight = sim::RealismKnob::on(strength);
        constexpr double kInterval_s = 0.8;
        const int frames = 300 * g_scale;
        const auto [lo, hi] = levelRange(r, frames * kInterval_s);
        qInfo("light level over the %.0f s: %.2f–%.2f", frames * kInterval_s, lo, hi);
        QVERIFY2(lo < 1.0 - 0.5 * strength * sim::CameraRealism::kDaylightLevelSpread
                     || hi > 1.0 + 0.5 * strength * sim::CameraRealism::kDaylightLevelSpread,
                 "the drift must be strong enough to test anything");
        const DriftRun off = driftRun(r, std::uint64_t(seed), false, frames, kInterval_s);
        report("update off", off, r);
        const DriftRun on = driftRun(r, std::uint64_t(seed), true, frames, kInterval_s);
        report("update on", on, r);
        QVERIFY(off.outcome.calibrated && on.outcome.calibrated);
        QVERIFY(on.outcome.accuracy.robotFrames > 2000);
        // Off: the calibrated boxes lose robots as the light drifts (without the
        // drift these settings give 100 %, tst_autocolorcalibrator).
        QVERIFY2(off.outcome.accuracy.idAccuracy < 0.99, qPrintable(QString::number(100.0 * off.outcome.accuracy.idAccuracy)));
        QVERIFY(on.outcome.accuracy.idAccuracy > off.outcome.accuracy.idAccuracy);
        QVERIFY2(on.outcome.accuracy.idAccuracy >= minOn, qPrintable(QString::number(100.0 * on.outcome.accuracy.idAccuracy)));
        QVERIFY(on.outcome.accuracy.robotPositionMedian_mm <= 1.0);
        // No class ever holds more of the bare field than the update allows (its
        // own samples are a lattice; the whole image is measured here).
        QVERIFY2(on.maxBareShare <= OnlineColorUpdate::kMaxCarpetShare,
                 qPrintable(QStringLiteral("%1 %2").arg(on.maxBareClass).arg(on.maxBareShare)));
        for (const auto &c : on.outcome.cameras) {
            QVERIFY(c.online.enabled);
            QVERIFY(c.online.updates >= frames / 2 - 1);
            QVERIFY(c.online.maxOffset() <= OnlineColorUpdate::kMaxOffset);
        }
    }

    void carpetAloneMovesNoClass()
    {
        // Calibrated on robots, then minutes of the bare field under the drift
        // (no robots, no ball): nothing is confirmed but the carpet, so no class
        // may move — the gain alone follows the light.
        sim::CameraRealism r = sim::CameraRealism::hard(202, 4);
        r.daylight = sim::RealismKnob::on();
        testing::HardThesisCamera cam(r, 203);
        AutoColorCalibrator::Options co;
        AutoColorCalibrator cal(cam.calibration(), co);
        for (int f = 0; f < 30; ++f)
            QVERIFY(cal.addFrame(cam.camera.render(cam.scene.next(f / 60.0), std::uint64_t(f)).image));
        const AutoCalibrationReport rep = cal.calibrate();
        QVERIFY(rep.thresholds);
        VisionConfig config;
        config.onlineColorUpdate = true;
        config.onlineUpdateEvery_frames = 2;
        config.onlineUpdateBlocking = true;
        VisionPipeline p(cam.cameraId, *rep.thresholds, cam.calibration(), config);
        const int frames = 200 * g_scale;
        double worstGain = 0.0;
        for (int f = 0; f < frames; ++f) {
            sim::WorldTruth w;
            w.time_s = 1.2 * f;
            const sim::CameraFrame frame = cam.camera.render(w, std::uint64_t(100 + f));
            const VisionResult res = p.process(frame.image, ImageFormat::Bgr, std::uint32_t(f), w.time_s);
            QVERIFY(res.detections.robots.empty());
            QVERIFY(res.online.enabled);
            for (const auto &c : res.online.classes)
                QVERIFY2(c.offset == (std::array<int, 3>{{0, 0, 0}}), qPrintable(c.name));
            if (f > 20) {
                // The carpet's light: the level times the cast weighted as Y weighs B, G, R.
                const cv::Vec3f g = sim::SyntheticCamera::daylightGain(r, w.time_s);
                const double light = 0.114 * g[0] + 0.587 * g[1] + 0.299 * g[2];
                worstGain = std::max(worstGain, std::abs(std::log(res.online.gain / light)));
            }
        }
        const OnlineUpdateStatus &st = p.onlineStatus();
        qInfo("%d updates, gain moves %d, final gain %.3f (light %.3f), worst |log(gain / light)| %.3f, box moves %d",
              st.updates, st.gainMoves, st.gain, sim::SyntheticCamera::daylightLevel(r, 1.2 * (frames - 1)), worstGain,
              st.boxMoves);
        QCOMPARE(st.boxMoves, 0);
        QVERIFY(st.gainMoves > 5);
        // Within the dead band (1 level) plus one step's lag (3 levels) of 1.5 %: ≤ ~6 %.
        QVERIFY2(worstGain < 0.07, qPrintable(QString::number(worstGain)));
        QCOMPARE(p.thresholds().classes.size(), rep.thresholds->classes.size());
        for (std::size_t k = 0; k < p.thresholds().classes.size(); ++k) {
            QCOMPARE(p.thresholds().classes[k].low, rep.thresholds->classes[k].low);
            QCOMPARE(p.thresholds().classes[k].high, rep.thresholds->classes[k].high);
        }
    }
};

int main(int argc, char **argv)
{
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--long") == 0)
            g_scale = 3;
        else
            args.push_back(argv[i]);
    }
    TstOnlineColorUpdate t;
    return QTest::qExec(&t, int(args.size()), args.data());
}

#include "tst_onlinecolorupdate.moc"
