// The slow online colour update (issue 17): follows daylight without letting
// a class drift onto the carpet. The daylight is CameraRealism::daylight on
// the hard camera (held-out carpets and seeds, as tst_autocolorcalibrator):
// the thresholds are calibrated automatically on the first half second, then
// vision runs over minutes of frame time while the hall's light level and
// colour drift. The carpet a class holds is measured on the bare field
// rendered at the same moment (every pixel, not the update's own samples).
// With auto exposure (ExposureControl) the synthetic camera's exposure is the
// pipeline's. CI runs the drift's first 48 s (the light from 1 to its
// brightest, 1.38, where a fixed exposure clips the markers); `--long` runs
// the README's 4-minute drifts (300 frames 0.8 s apart, ~2–8 minutes each on
// a shared machine: the look-up table rebuilds), as bench_autocalibration
// --daylight --online 2 [--auto-exposure] does.
#include "../../common/HardThesisCamera.h"

#include "sim/camera/AutoCalibrationTrial.h"
#include "sim/camera/SimCameraBridge.h"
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
bool g_long = false;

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
DriftRun driftRun(const sim::CameraRealism &realism, std::uint64_t seed, bool online, int frames, double interval_s,
                  bool autoExposure = false)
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
    o.autoExposure = autoExposure;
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
        if (c.exposure.enabled)
            qInfo("  camera %d exposure: %d moves (%d for headroom), %.3f–%.3f, last %.3f", c.cameraId, c.exposure.moves,
                  c.exposure.headroomMoves, c.minExposure, c.maxExposure, c.exposure.exposure);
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

    void exposureActsBeforeTheClipAndTheNoise()
    {
        // SyntheticCamera::setExposure multiplies the light on the sensor: half
        // the exposure halves every channel's mean (the bare field, no pixel
        // near 255), the sensor noise added after it keeps its size (noise
        // scaled with the exposure would halve too), and a double exposure
        // clips at 255 what was above 127.5 (a pixel above 140 at exposure 1 is
        // above 128 before its noise, σ 3, at 4σ; doubled it clips, and the noise
        // added after the clip leaves it within 12 of 255).
        sim::CameraRealism r;
        r.sensorNoise = sim::RealismKnob::on();
        testing::HardThesisCamera cam(r, 3);
        sim::WorldTruth w;
        const cv::Mat one = cam.camera.render(w, 1).image;
        cam.camera.setExposure(0.5);
        const sim::CameraFrame halfFrame = cam.camera.render(w, 1);
        QCOMPARE(halfFrame.exposure, 0.5);
        const cv::Mat half = halfFrame.image;
        const cv::Scalar m1 = cv::mean(one), mh = cv::mean(half);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(mh[c] / m1[c] - 0.5) < 0.01 + 0.6 / m1[c],
                     qPrintable(QStringLiteral("channel %1: %2").arg(c).arg(mh[c] / m1[c])));
        // The noise: another frame number (other noise) minus this one, at each exposure.
        auto noiseSigma = [&](double e) {
            cam.camera.setExposure(e);
            cv::Mat a, b, d;
            cam.camera.render(w, 1).image.convertTo(a, CV_32F);
            cam.camera.render(w, 2).image.convertTo(b, CV_32F);
            cv::Scalar mean, sd;
            d = a - b;
            cv::meanStdDev(d.reshape(1), mean, sd);
            return sd[0];
        };
        const double s1 = noiseSigma(1.0), sh = noiseSigma(0.5);
        QVERIFY2(s1 > 1.0 && std::abs(sh / s1 - 1.0) < 0.1, qPrintable(QStringLiteral("%1 vs %2").arg(sh).arg(s1)));
        cam.camera.setExposure(2.0);
        const cv::Mat twice = cam.camera.render(w, 1).image;
        double maxBright = 0.0;
        int clipped = 0, above = 0;
        for (int y = 0; y < one.rows; y += 3)
            for (int x = 0; x < one.cols; x += 3)
                for (int c = 0; c < 3; ++c) {
                    const int v = one.at<cv::Vec3b>(y, x)[c], t = twice.at<cv::Vec3b>(y, x)[c];
                    maxBright = std::max(maxBright, double(t));
                    if (v > 140)
                        ++above, clipped += t >= 243;
                }
        QVERIFY(maxBright <= 255.0);
        QVERIFY(above > 0);
        QCOMPARE(clipped, above);
        cam.camera.setExposure(std::nan(""));
        QCOMPARE(cam.camera.exposure(), 1.0); // nonsense is the nominal exposure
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
        // exposure: the station's auto exposure on too. frames: 0.8 s apart.
        // maxOff: ids with the update off must be below this (the drift
        // matters); minOn: the update (and exposure) on must reach this.
        // Without auto exposure, at full strength the markers' dominant
        // channel clips above ~1.25 × the light (README: 98.14 % / 97.33 %
        // over 4 minutes); with it, the 99.9 %.
        QTest::addColumn<int>("variant");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("strength");
        QTest::addColumn<bool>("exposure");
        QTest::addColumn<bool>("classes"); // the colour update moves the classes (off: auto exposure alone)
        QTest::addColumn<int>("frames");
        QTest::addColumn<double>("maxOff");
        QTest::addColumn<double>("minOn");
        if (!g_long) {
            // Seed 303's light rises from 1 to 1.38 in the first 40 s.
            QTest::newRow("carpet 0, camera seed 303, daylight 1, first 48 s, auto exposure")
                << 0 << 303 << 1.0 << true << true << 60 << 0.99 << 0.999;
            QTest::newRow("carpet 0, camera seed 303, daylight 1, first 48 s, auto exposure alone")
                << 0 << 303 << 1.0 << true << false << 60 << 0.99 << 0.999;
            return;
        }
        // README: with auto exposure and the colour update both on, seed 303's
        // camera 0 loses 1 % at 93–143 s (the update moves yellow and pink
        // off dots the exposure has already restored); auto exposure alone: 100 %.
        QTest::newRow("carpet 3, camera seed 101, daylight 0.5") << 3 << 101 << 0.5 << false << true << 300 << 0.99 << 0.999;
        QTest::newRow("carpet 0, camera seed 303, daylight 1") << 0 << 303 << 1.0 << false << true << 300 << 0.99 << 0.97;
        QTest::newRow("carpet 0, camera seed 303, daylight 1, auto exposure + update")
            << 0 << 303 << 1.0 << true << true << 300 << 0.99 << 0.985;
        QTest::newRow("carpet 3, camera seed 101, daylight 1, auto exposure + update")
            << 3 << 101 << 1.0 << true << true << 300 << 0.99 << 0.999;
        QTest::newRow("carpet 0, camera seed 303, daylight 1, auto exposure alone")
            << 0 << 303 << 1.0 << true << false << 300 << 0.99 << 0.999;
        QTest::newRow("carpet 3, camera seed 101, daylight 1, auto exposure alone")
            << 3 << 101 << 1.0 << true << false << 300 << 0.99 << 0.999;
    }
    void idsThroughTheDaylightDrift()
    {
        QFETCH(int, variant);
        QFETCH(int, seed);
        QFETCH(double, strength);
        QFETCH(bool, exposure);
        QFETCH(bool, classes);
        QFETCH(int, frames);
        QFETCH(double, maxOff);
        QFETCH(double, minOn);
        sim::CameraRealism r = sim::CameraRealism::hard(std::uint64_t(seed), variant);
        r.daylight = sim::RealismKnob::on(strength);
        constexpr double kInterval_s = 0.8;
        const auto [lo, hi] = levelRange(r, frames * kInterval_s);
        qInfo("light level over the %.0f s: %.2f–%.2f", frames * kInterval_s, lo, hi);
        QVERIFY2(lo < 1.0 - 0.5 * strength * sim::CameraRealism::kDaylightLevelSpread
                     || hi > 1.0 + 0.5 * strength * sim::CameraRealism::kDaylightLevelSpread,
                 "the drift must be strong enough to test anything");
        const DriftRun off = driftRun(r, std::uint64_t(seed), false, frames, kInterval_s);
        report("update off", off, r);
        const DriftRun on = driftRun(r, std::uint64_t(seed), classes, frames, kInterval_s, exposure);
        report(exposure ? (classes ? "update and auto exposure on" : "auto exposure alone") : "update on", on, r);
        QVERIFY(off.outcome.calibrated && on.outcome.calibrated);
        QVERIFY(on.outcome.accuracy.robotFrames > 6 * frames);
        // Off: the calibrated boxes lose robots as the light drifts (without the
        // drift these settings give 100 %, tst_autocolorcalibrator).
        QVERIFY2(off.outcome.accuracy.idAccuracy < maxOff, qPrintable(QString::number(100.0 * off.outcome.accuracy.idAccuracy)));
        QVERIFY(on.outcome.accuracy.idAccuracy > off.outcome.accuracy.idAccuracy);
        QVERIFY2(on.outcome.accuracy.idAccuracy >= minOn, qPrintable(QString::number(100.0 * on.outcome.accuracy.idAccuracy)));
        QVERIFY(on.outcome.accuracy.robotPositionMedian_mm <= 1.0);
        // No class ever holds more of the bare field than the update allows (its
        // own samples are a lattice; the whole image is measured here).
        QVERIFY2(on.maxBareShare <= OnlineColorUpdate::kMaxCarpetShare,
                 qPrintable(QStringLiteral("%1 %2").arg(on.maxBareClass).arg(on.maxBareShare)));
        for (const auto &c : on.outcome.cameras) {
            QCOMPARE(c.online.enabled, classes);
            QVERIFY(!classes || c.online.updates >= frames / 2 - 1);
            QVERIFY(c.online.maxOffset() <= OnlineColorUpdate::kMaxOffset);
            QCOMPARE(c.exposure.enabled, exposure);
            if (exposure) {
                // It did follow the light down (the light rose above 1.25 in every row).
                QVERIFY2(c.minExposure < 1.0 / 1.2, qPrintable(QString::number(c.minExposure)));
                QVERIFY(c.minExposure >= ExposureControl::kDefaultMin && c.maxExposure <= ExposureControl::kDefaultMax);
            }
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
        const int frames = g_long ? 600 : 200;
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

    void exposureFollowsTheLightOnTheBareField()
    {
        // The same bare field under the drift, with the auto exposure on: the
        // camera's exposure is what the pipeline asked for after the frame
        // before. The exposure must cancel the carpet's light. If the light
        // changes by at most r (ln) between two measures (2 frames, 2.4 s), a
        // loop that closes a fraction α (kSmoothing) of the gap at each measure
        // lags by g with g = (1 − α) g + r, i.e. r / α, plus its dead band: on
        // no frame may |ln(exposure × light)| exceed r / α + kDeadband (r from
        // the renderer's light, not the loop). The online gain takes the
        // residual: within that plus one of its levels. No class moves.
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
        config.autoExposure = true;
        config.onlineUpdateEvery_frames = 2;
        config.onlineUpdateBlocking = true;
        VisionPipeline p(cam.cameraId, *rep.thresholds, cam.calibration(), config);
        const int frames = g_long ? 600 : 200;
        double worst = 0.0, worstGain = 0.0, lo = 10.0, hi = 0.0, rate = 0.0, previous = 0.0;
        int measures = 0;
        for (int f = 0; f < frames; ++f) {
            sim::WorldTruth w;
            w.time_s = 1.2 * f;
            const sim::CameraFrame frame = cam.camera.render(w, std::uint64_t(100 + f));
            const VisionResult res = sim::SimCameraBridge::process(p, frame);
            QVERIFY(res.exposure.enabled);
            if (res.exposure.updates != measures) // a measured frame: it knows the exposure the frame had
                QCOMPARE(res.exposure.frameExposure, frame.exposure);
            measures = res.exposure.updates;
            cam.camera.setExposure(res.exposure.exposure);
            for (const auto &c : res.online.classes)
                QVERIFY2(c.offset == (std::array<int, 3>{{0, 0, 0}}), qPrintable(c.name));
            QVERIFY(res.exposure.exposure >= ExposureControl::kDefaultMin && res.exposure.exposure <= ExposureControl::kDefaultMax);
            if (f > 20) {
                const cv::Vec3f g = sim::SyntheticCamera::daylightGain(r, w.time_s);
                const double light = 0.114 * g[0] + 0.587 * g[1] + 0.299 * g[2];
                worst = std::max(worst, std::abs(std::log(frame.exposure * light)));
                if (f % 2 == 0 && previous > 0.0)
                    rate = std::max(rate, std::abs(std::log(light / previous)));
                if (f % 2 == 0)
                    previous = light;
                worstGain = std::max(worstGain, std::abs(std::log(res.online.gain)));
                lo = std::min(lo, light), hi = std::max(hi, light);
            }
        }
        const double bound = rate / ExposureControl::kSmoothing + ExposureControl::kDeadband;
        qInfo("light %.3f–%.3f, at most %.4f (ln) between measures; worst |ln(exposure × light)| %.4f (bound %.4f), "
              "worst |ln online gain| %.4f; exposure moves %d",
              lo, hi, rate, worst, bound, worstGain, p.exposureStatus().moves);
        QVERIFY(hi / lo > 1.5); // a drift worth following
        QVERIFY2(worst <= bound, qPrintable(QString::number(worst)));
        QVERIFY2(worstGain <= bound + std::log(1.0 + BrightnessModel::kLevelStep), qPrintable(QString::number(worstGain)));
        QCOMPARE(p.onlineStatus().boxMoves, 0);
        QVERIFY(p.exposureStatus().moves > 10);
    }
};

int main(int argc, char **argv)
{
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--long") == 0)
            g_long = true;
        else
            args.push_back(argv[i]);
    }
    TstOnlineColorUpdate t;
    return QTest::qExec(&t, int(args.size()), args.data());
}

#include "tst_onlinecolorupdate.moc"
