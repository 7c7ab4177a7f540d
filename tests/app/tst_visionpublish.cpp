// `ssl-station vision --publish`: the station's vision output as SSL-Vision
// datagrams, received on 127.0.0.1 (network rule: loopback only).
#include "CliRun.h"

#include "net/SslVisionReceiver.h"
#include "sim/SyntheticScene.h"

#include "ssl_vision_wrapper.pb.h"

#include <QDateTime>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUdpSocket>
#include <QtTest>

#include <chrono>
#include <cmath>
#include <csignal>
#include <map>
#include <thread>

using namespace ssl;

namespace {
const QHostAddress kLoopback(QHostAddress::LocalHost);

double unixNow_s()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

std::vector<QByteArray> drain(QUdpSocket &s)
{
    std::vector<QByteArray> out;
    // Everything was sent before the command returned; the kernel holds it.
    while (s.hasPendingDatagrams() || s.waitForReadyRead(100)) {
        QByteArray d(int(s.pendingDatagramSize()), Qt::Uninitialized);
        const qint64 n = s.readDatagram(d.data(), d.size());
        if (n >= 0)
            out.push_back(d.left(int(n)));
    }
    return out;
}

QJsonObject summaryOf(const QString &out)
{
    const QStringList lines = out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    return lines.isEmpty() ? QJsonObject{} : QJsonDocument::fromJson(lines.back().toUtf8()).object()["summary"].toObject();
}

// The thesis-testbed scenario (resources/scenarios/thesis-testbed.json):
// blue 0 at (-1, -0.5), blue 1 at (-1, 0.5), both facing +x, ball at (0, 0);
// the thesis field, 6.05 × 4.05 m inside the lines (6.5 × 4.5 m with the
// 0.225 m boundary, as the scenario's description says).
struct Pose
{
    double x_m, y_m, orientation_rad;
};
const std::map<int, Pose> kScenarioBlue{{0, {-1.0, -0.5, 0.0}}, {1, {-1.0, 0.5, 0.0}}};
constexpr double kToleranceMm = 10.0; // vision's median error is ~1 mm, its p99 a few mm
} // namespace

class TestVisionPublish : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void publishesScenarioFrames()
    {
        QUdpSocket rx;
        QVERIFY(rx.bind(kLoopback, 0));
        const double before = unixNow_s();
        const CliRun r = runCommand("vision", {"--source", "sim", "--scenario", "thesis-testbed", "--seed", "4",
                                               "--frames", "30", "--publish",
                                               QStringLiteral("127.0.0.1:%1").arg(rx.localPort()), "--json", "--quiet"});
        const double after = unixNow_s();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // --quiet: only the summary line.
        QCOMPARE(r.out.count(QLatin1Char('\n')), 1);
        const std::vector<QByteArray> datagrams = drain(rx);

        // The sim truth of frames 1..29: the same seeded scene the command places
        // robots with (frame 0 is the scenario's poses), at 60 Hz.
        sim::SyntheticScene scene(FieldGeometry::thesis(), {{Team::Blue, 0}, {Team::Blue, 1}}, true, 4);
        std::vector<sim::WorldTruth> truth(30);
        for (int k = 1; k < 30; ++k)
            truth[size_t(k)] = scene.next(k / 60.0);

        int geometry = 0, detections = 0, checkedRobots = 0, checkedBalls = 0;
        std::map<unsigned, std::vector<unsigned>> framesPerCamera;
        std::map<unsigned, double> lastCapture;
        for (const QByteArray &d : datagrams) {
            SSL_WrapperPacket p;
            QVERIFY(p.ParseFromArray(d.constData(), d.size()));
            if (p.has_geometry()) {
                ++geometry;
                QVERIFY2(detections == 0 || geometry > 1, "the first geometry comes before any detection");
                const SSL_GeometryFieldSize &f = p.geometry().field();
                QCOMPARE(f.field_length(), 6050);
                QCOMPARE(f.field_width(), 4050);
                QCOMPARE(f.field_length() + 2 * f.boundary_width(), 6500);
                QCOMPARE(f.field_width() + 2 * f.boundary_width(), 4500);
            }
            if (!p.has_detection())
                continue;
            ++detections;
            const SSL_DetectionFrame &f = p.detection();
            framesPerCamera[f.camera_id()].push_back(f.frame_number());
            // Unix seconds, within the run, sent after captured, in order per camera.
            QVERIFY(f.t_capture() >= before - 1e-3 && f.t_sent() <= after + 1e-3);
            QVERIFY(f.t_sent() >= f.t_capture());
            QVERIFY(f.t_capture() >= lastCapture[f.camera_id()]);
            lastCapture[f.camera_id()] = f.t_capture();
            QCOMPARE(f.robots_yellow_size(), 0);
            const unsigned k = f.frame_number();
            QVERIFY(k < 30);
            for (const SSL_DetectionRobot &rb : f.robots_blue()) {
                double x = 0, y = 0;
                if (k == 0) {
                    QVERIFY(kScenarioBlue.count(int(rb.robot_id())));
                    x = kScenarioBlue.at(int(rb.robot_id())).x_m;
                    y = kScenarioBlue.at(int(rb.robot_id())).y_m;
                    QVERIFY(std::abs(rb.orientation()) < 0.05);
                } else {
                    bool found = false;
                    for (const sim::RobotTruth &t : truth[k].robots)
                        if (t.robot.id == int(rb.robot_id())) {
                            x = t.position_m.x();
                            y = t.position_m.y();
                            found = true;
                        }
                    QVERIFY(found);
                }
                const double err_mm = std::hypot(rb.x() - 1000.0 * x, rb.y() - 1000.0 * y);
                QVERIFY2(err_mm < kToleranceMm, qPrintable(QStringLiteral("frame %1 camera %2 blue %3: %4 mm off")
                                                               .arg(k).arg(f.camera_id()).arg(rb.robot_id()).arg(err_mm)));
                ++checkedRobots;
            }
            for (const SSL_DetectionBall &b : f.balls()) {
                const double x = k == 0 ? 0.0 : truth[k].ball->position_m.x();
                const double y = k == 0 ? 0.0 : truth[k].ball->position_m.y();
                QVERIFY(std::hypot(b.x() - 1000.0 * x, b.y() - 1000.0 * y) < kToleranceMm);
                ++checkedBalls;
            }
        }
        // Two cameras (the thesis's pair, ids 0 and 1), 30 frames each, numbers 0..29 in order.
        QCOMPARE(int(framesPerCamera.size()), 2);
        for (const auto &[camera, numbers] : framesPerCamera) {
            QVERIFY(camera == 0 || camera == 1);
            QCOMPARE(int(numbers.size()), 30);
            for (int k = 0; k < 30; ++k)
                QCOMPARE(numbers[size_t(k)], unsigned(k));
        }
        QCOMPARE(detections, 60);
        QCOMPARE(geometry, 1); // at start; the next would be at frame 60
        // Each robot is seen by at least one camera in every frame.
        QVERIFY(checkedRobots >= 2 * 30);
        QVERIFY(checkedBalls >= 30);
        const QJsonObject pub = summaryOf(r.out)["published"].toObject();
        QCOMPARE(pub["packets_sent"].toInt(), 61);
        QCOMPARE(pub["packets_failed"].toInt(), 0);
    }

    void geometryRepeatsAndCameraIds()
    {
        QUdpSocket rx;
        QVERIFY(rx.bind(kLoopback, 0));
        const CliRun r = runCommand("vision", {"--source", "sim", "--frames", "25", "--rate", "0", "--camera-id", "4",
                                               "--geometry-every", "10", "--field", "division-a", "--publish",
                                               QStringLiteral("127.0.0.1:%1").arg(rx.localPort())});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // Text summary names what went out: 3 geometry (frames 0, 10, 20) + 2 × 25 detection.
        QVERIFY2(r.out.contains(QStringLiteral("53 packets sent (50 detection, 3 geometry), 0 failed")), qPrintable(r.out));
        int geometry = 0;
        std::map<unsigned, int> perCamera;
        for (const QByteArray &d : drain(rx)) {
            SSL_WrapperPacket p;
            QVERIFY(p.ParseFromArray(d.constData(), d.size()));
            if (p.has_geometry()) {
                ++geometry;
                QCOMPARE(p.geometry().field().field_length(), 12000); // division A: 12 × 9 m
                QCOMPARE(p.geometry().field().field_width(), 9000);
            }
            if (p.has_detection())
                ++perCamera[p.detection().camera_id()];
        }
        QCOMPARE(geometry, 3);
        QCOMPARE(int(perCamera.size()), 2);
        QCOMPARE(perCamera[4], 25);
        QCOMPARE(perCamera[5], 25);
    }

    void ourReceiverConsumesIt()
    {
        net::SslVisionReceiver::Options o;
        o.endpoint = {kLoopback, 0, {}};
        net::SslVisionReceiver receiver(o);
        QString error;
        QVERIFY2(receiver.open(&error), qPrintable(error));
        const CliRun r = runCommand("vision", {"--source", "sim", "--scenario", "thesis-testbed", "--frames", "10",
                                               "--publish", QStringLiteral("127.0.0.1:%1").arg(receiver.localPort())});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        std::vector<DetectionFrame> frames;
        for (int i = 0; i < 20 && frames.size() < 20; ++i) {
            receiver.poll();
            for (DetectionFrame &f : receiver.takeDetections())
                frames.push_back(std::move(f));
            if (frames.size() < 20)
                QTest::qWait(20);
        }
        QCOMPARE(int(frames.size()), 20);
        QCOMPARE(receiver.stats().rejected(), std::uint64_t(0));
        QVERIFY(receiver.geometry().has_value());
        QCOMPARE(receiver.geometry()->length_m, 6.05);
        QCOMPARE(receiver.geometry()->width_m, 4.05);
        // Frame 0 of both cameras: the scenario's robots, in metres now.
        int seen = 0;
        for (const DetectionFrame &f : frames) {
            if (f.frameNumber != 0)
                continue;
            for (const RobotDetection &d : f.robots) {
                QCOMPARE(d.robot.team, Team::Blue);
                const Pose &want = kScenarioBlue.at(d.robot.id);
                QVERIFY(std::hypot(d.position_m.x() - want.x_m, d.position_m.y() - want.y_m) < kToleranceMm / 1000.0);
                ++seen;
            }
        }
        QVERIFY(seen >= 2);
    }

    void runsUntilInterrupted()
    {
        QUdpSocket rx;
        QVERIFY(rx.bind(kLoopback, 0));
        CliRun r;
        std::thread service([&] {
            r = runCommand("vision", {"--source", "sim", "--rate", "120", "--json", "--quiet", "--publish",
                                      QStringLiteral("127.0.0.1:%1").arg(rx.localPort())});
        });
        // Once detections arrive the loop runs, and its SIGINT handler is in place.
        int datagrams = 0, detections = 0, unparsable = 0; // no QVERIFY while the thread runs
        for (int i = 0; i < 600 && detections < 5; ++i) {
            if (!rx.waitForReadyRead(100))
                continue;
            while (rx.hasPendingDatagrams()) {
                QByteArray d(int(rx.pendingDatagramSize()), Qt::Uninitialized);
                d.truncate(int(rx.readDatagram(d.data(), d.size())));
                SSL_WrapperPacket p;
                unparsable += p.ParseFromArray(d.constData(), d.size()) ? 0 : 1;
                ++datagrams;
                detections += p.has_detection() ? 1 : 0;
            }
        }
        std::raise(SIGINT);
        service.join();
        QVERIFY(detections >= 5);
        QCOMPARE(unparsable, 0);
        datagrams += int(drain(rx).size());
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject summary = summaryOf(r.out);
        QVERIFY(summary["frames"].toInt() >= 3);
        // Everything it counted as sent arrived (loopback loses nothing at this rate).
        QCOMPARE(summary["published"].toObject()["packets_sent"].toInt(), datagrams);
        QCOMPARE(summary["published"].toObject()["packets_failed"].toInt(), 0);
    }

    void badInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QStringList sim{"--source", "sim", "--frames", "1"};
        QTest::newRow("nonsense") << sim + QStringList{"--publish", "nonsense"} << "--publish";
        QTest::newRow("port 0") << sim + QStringList{"--publish", "127.0.0.1:0"} << "port";
        QTest::newRow("no address") << sim + QStringList{"--publish", ":10006"} << "address";
        QTest::newRow("ttl -1") << sim + QStringList{"--publish", "127.0.0.1:10006", "--publish-ttl", "-1"} << "--publish-ttl";
        QTest::newRow("ttl 256") << sim + QStringList{"--publish", "127.0.0.1:10006", "--publish-ttl", "256"} << "--publish-ttl";
        QTest::newRow("ttl without publish") << sim + QStringList{"--publish-ttl", "2"} << "needs --publish";
        QTest::newRow("camera id 16") << sim + QStringList{"--publish", "127.0.0.1:10006", "--camera-id", "16"} << "--camera-id";
        // The simulator has two cameras: 15 and 16, and 16 is no SSL camera id.
        QTest::newRow("camera id 15, two cameras") << sim + QStringList{"--publish", "127.0.0.1:10006", "--camera-id", "15"}
                                                   << "ids 15-16";
        QTest::newRow("no interface") << sim + QStringList{"--publish", "127.0.0.1:10006", "--publish-interface", "nosuchif9"}
                                      << "nosuchif9";
        QTest::newRow("bad field") << sim + QStringList{"--field", "moon"} << "--field";
        QTest::newRow("bad rate") << sim + QStringList{"--rate", "-5"} << "--rate";
        QTest::newRow("bad geometry-every") << sim + QStringList{"--publish", "127.0.0.1:10006", "--geometry-every", "x"}
                                            << "--geometry-every";
    }

    void badInput()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const CliRun r = runCommand("vision", args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }
};

QTEST_MAIN(TestVisionPublish)
#include "tst_visionpublish.moc"
