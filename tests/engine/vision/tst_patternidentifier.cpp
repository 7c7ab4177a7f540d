// Identification: every SSL id 0–15 at several orientations, decoded from
// dots placed by the model (RobotPattern) and from frames of the synthetic
// camera; the thesis scheme; missing dots; duplicates.
#include "../../common/HardThesisCamera.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/PatternIdentifier.h"
#include "sim/camera/SimCameraBridge.h"
#include "vision/ThresholdsFile.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <cmath>
#include <deque>

using namespace ssl;
using namespace ssl::vision;

namespace {

double angleDiff(double a, double b)
{
    return std::abs(std::atan2(std::sin(a - b), std::cos(a - b)));
}

// The pattern's dots in the field for a robot at pos/theta, split into centre and the rest.
void placeDots(const RobotPattern &p, const Eigen::Vector2d &pos, double theta, std::deque<Blob> &storage,
               std::vector<FieldBlob> &centres, std::vector<FieldBlob> &others)
{
    const Eigen::Matrix2d R = (Eigen::Matrix2d() << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta)).finished();
    for (std::size_t i = 0; i < p.dots().size(); ++i) {
        const PatternDot &d = p.dots()[i];
        storage.push_back(Blob{});
        FieldBlob f{&storage.back(), pos + R * d.offset_m, d.color, 1.0};
        (i == 0 ? centres : others).push_back(f);
    }
}

} // namespace

class TstPatternIdentifier : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void allSixteenIdsAtSeveralOrientations()
    {
        const VisionConfig config;
        for (Team team : {Team::Blue, Team::Yellow}) {
            for (int id = 0; id < 16; ++id) {
                for (double deg : {0.0, 33.0, 90.0, 151.0, 180.0, -120.0, -45.0, 271.0}) {
                    const double theta = deg * M_PI / 180.0;
                    std::deque<Blob> storage;
                    std::vector<FieldBlob> centres, markers;
                    const Eigen::Vector2d pos(1.2, -0.7);
                    placeDots(RobotPattern::sslStandard(team, id), pos, theta, storage, centres, markers);
                    const auto robots = PatternIdentifier::ssl(team, centres, markers, config);
                    QCOMPARE(int(robots.size()), 1);
                    QCOMPARE(robots[0].robot.id, id);
                    QVERIFY(robots[0].robot.team == team);
                    QVERIFY(angleDiff(robots[0].orientation_rad, theta) < 1e-9);
                    QVERIFY((robots[0].position_m - pos).norm() < 1e-9);
                    QVERIFY(robots[0].confidence > 0.99);
                }
            }
        }
    }

    void noisyDotsStillDecode()
    {
        // Dots 3 mm off (≈ half a pixel at 780 × 580): ids stay right, orientation within 5°.
        VisionConfig config;
        std::mt19937 rng(4);
        std::normal_distribution<double> n(0.0, 0.003);
        for (int id = 0; id < 16; ++id) {
            std::deque<Blob> storage;
            std::vector<FieldBlob> centres, markers;
            const double theta = 0.4 * id;
            placeDots(RobotPattern::sslStandard(Team::Blue, id), {0, 0}, theta, storage, centres, markers);
            for (auto &m : markers)
                m.position_m += Eigen::Vector2d(n(rng), n(rng));
            const auto robots = PatternIdentifier::ssl(Team::Blue, centres, markers, config);
            QCOMPARE(int(robots.size()), 1);
            QCOMPARE(robots[0].robot.id, id);
            QVERIFY(angleDiff(robots[0].orientation_rad, theta) < 5.0 * M_PI / 180.0);
        }
    }

    void threeDotsGiveNoRobot()
    {
        std::deque<Blob> storage;
        std::vector<FieldBlob> centres, markers;
        placeDots(RobotPattern::sslStandard(Team::Blue, 7), {0, 0}, 0.3, storage, centres, markers);
        markers.pop_back();
        QVERIFY(PatternIdentifier::ssl(Team::Blue, centres, markers, VisionConfig{}).empty());
    }

    void thesisScheme()
    {
        VisionConfig config;
        std::deque<Blob> storage;
        std::vector<FieldBlob> centres, fronts;
        placeDots(RobotPattern::thesis(Team::Yellow), {-1.0, 0.5}, 2.0, storage, centres, fronts);
        // A purple patch of another robot 0.3 m away must not be taken.
        storage.push_back(Blob{});
        fronts.push_back({&storage.back(), {-0.7, 0.5}, RobotPatternColor::Purple, 1.0});
        const auto robots = PatternIdentifier::thesis(Team::Yellow, 4, centres, fronts, config);
        QCOMPARE(int(robots.size()), 1);
        QCOMPARE(robots[0].robot.id, 4);
        QVERIFY(angleDiff(robots[0].orientation_rad, 2.0) < 1e-9);
        QVERIFY((robots[0].position_m - Eigen::Vector2d(-1.0, 0.5)).norm() < 1e-12);
        // Front patch beyond the distance threshold: no robot (thesis 4.2.3).
        config.thesisFrontMax_m = 0.04;
        QVERIFY(PatternIdentifier::thesis(Team::Yellow, 4, centres, fronts, config).empty());
    }

    void duplicatesAreRemoved()
    {
        std::vector<RobotDetection> r(3);
        r[0].robot = {Team::Blue, 3};
        r[0].confidence = 0.5;
        r[0].position_m = {0, 0};
        r[1].robot = {Team::Blue, 3};
        r[1].confidence = 0.9;
        r[1].position_m = {1, 0};
        r[2].robot = {Team::Blue, 4};
        r[2].confidence = 0.7;
        r[2].position_m = {1.05, 0}; // overlaps the better id-3 detection
        PatternIdentifier::removeDuplicates(r, VisionConfig{});
        QCOMPARE(int(r.size()), 1);
        QCOMPARE(r[0].confidence, 0.9);
    }

    void ballsCutByTheImageEdgeAreNotReported()
    {
        // Two ball-sized orange discs (radius 2 px ≈ the 21.5 mm ball at 780 × 580): one
        // inside, one cut by the top edge; only the whole one is a ball.
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(FieldGeometry::divisionB());
        VisionPipeline pipeline(0, *th.thresholds, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)));
        cv::Mat img(580, 780, CV_8UC3, cv::Scalar(45, 115, 35));
        cv::circle(img, {390, 290}, 2, cv::Scalar(15, 110, 250), cv::FILLED);
        cv::circle(img, {200, 1}, 2, cv::Scalar(15, 110, 250), cv::FILLED);
        const VisionResult r = pipeline.process(img, ImageFormat::Bgr, 0, 0.0);
        QCOMPARE(int(r.blobs.size()), 2); // both are orange blobs
        QCOMPARE(int(r.detections.balls.size()), 1);
        QVERIFY((r.detections.balls[0].pixel - Eigen::Vector2d(390, 290)).norm() < 1e-9);
    }

    void renderedThesisPatternsDecode()
    {
        // Thesis Fig. 4.3 patterns as the synthetic camera paints them (one blue, one
        // yellow robot, as in the thesis), with noise and a lighting gradient.
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.blueScheme = so.yellowScheme = PatternScheme::Thesis;
        so.realism.sensorNoise = so.realism.lightingGradient = sim::RealismKnob::on();
        sim::SyntheticCamera cam(0, rig.camera(0), so);
        VisionConfig config;
        config.blueScheme = config.yellowScheme = PatternScheme::Thesis;
        config.thesisYellowId = 1;
        VisionPipeline pipeline(0, *th.thresholds, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)), config);
        for (int k = 0; k < 12; ++k) {
            sim::WorldTruth w;
            sim::RobotTruth b, y;
            b.robot = {Team::Blue, 0};
            b.position_m = {-3.0 + 0.2 * k, -1.0 + 0.15 * k};
            b.orientation_rad = 0.55 * k - 3.0;
            y.robot = {Team::Yellow, 1};
            y.position_m = {-1.0 - 0.25 * k, 2.0 - 0.3 * k};
            y.orientation_rad = 2.9 - 0.5 * k;
            w.robots = {b, y};
            const VisionResult res = sim::SimCameraBridge::process(pipeline, cam.render(w, std::uint64_t(k)));
            QCOMPARE(int(res.detections.robots.size()), 2);
            for (const sim::RobotTruth &t : w.robots) {
                bool found = false;
                for (const RobotDetection &d : res.detections.robots)
                    found = found || (d.robot == t.robot && (d.position_m - t.position_m).norm() < 0.005 &&
                                      angleDiff(d.orientation_rad, t.orientation_rad) < 3.0 * M_PI / 180.0);
                QVERIFY2(found, qPrintable(QStringLiteral("frame %1 %2").arg(k).arg(teamName(t.robot.team))));
            }
        }
    }

    void renderedPatternsDecode()
    {
        // All 16 ids of both teams in rendered frames (lens distortion on), at several orientations.
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY2(th.thresholds, qPrintable(th.error));
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        sim::SyntheticCamera cam(0, rig.camera(0), so);
        VisionPipeline pipeline(0, *th.thresholds, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)));
        for (int k = 0; k < 4; ++k) {
            sim::WorldTruth w;
            for (int i = 0; i < 32; ++i) {
                sim::RobotTruth r;
                r.robot = {i < 16 ? Team::Blue : Team::Yellow, i % 16};
                r.position_m = {-4.1 + 0.5 * (i % 8), -2.4 + 0.65 * (i / 8) + (i / 16) * 0.3};
                r.orientation_rad = 0.7 * i + 1.3 * k;
                w.robots.push_back(r);
            }
            const VisionResult res = sim::SimCameraBridge::process(pipeline, cam.render(w, std::uint64_t(k)));
            int found = 0;
            for (const sim::RobotTruth &r : w.robots)
                for (const RobotDetection &d : res.detections.robots)
                    if (d.robot == r.robot && (d.position_m - r.position_m).norm() < 0.01 &&
                        angleDiff(d.orientation_rad, r.orientation_rad) < 3.0 * M_PI / 180.0)
                        ++found;
            QCOMPARE(found, 32);
            QCOMPARE(int(res.detections.robots.size()), 32);
        }
    }
};

QTEST_GUILESS_MAIN(TstPatternIdentifier)
#include "tst_patternidentifier.moc"
