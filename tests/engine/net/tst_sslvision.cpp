#include "net/SslVisionConversion.h"
#include "net/SslVisionPublisher.h"
#include "net/SslVisionReceiver.h"
#include "net/UdpEndpoint.h"

#include "ssl_vision_wrapper.pb.h"

#include <QSignalSpy>
#include <QThread>
#include <QUdpSocket>
#include <QtTest>

using namespace ssl;
using namespace ssl::net;

namespace {
const QHostAddress kLoopback(QHostAddress::LocalHost);

SslVisionReceiver::Options loopbackOptions()
{
    SslVisionReceiver::Options o;
    o.endpoint = {kLoopback, 0, {}}; // any free port on 127.0.0.1
    return o;
}

QByteArray bytesOf(const google::protobuf::Message &m)
{
    const std::string s = m.SerializeAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}

SSL_WrapperPacket detectionPacket(std::uint32_t camera, double tCapture)
{
    SSL_WrapperPacket p;
    SSL_DetectionFrame *d = p.mutable_detection();
    d->set_frame_number(7);
    d->set_t_capture(tCapture);
    d->set_t_sent(tCapture + 0.004);
    d->set_camera_id(camera);
    SSL_DetectionBall *b = d->add_balls();
    b->set_confidence(0.9f);
    b->set_x(1500.0f);
    b->set_y(-250.0f);
    b->set_pixel_x(10);
    b->set_pixel_y(20);
    SSL_DetectionRobot *r = d->add_robots_yellow();
    r->set_confidence(1.0f);
    r->set_robot_id(3);
    r->set_x(-4500.0f);
    r->set_y(3000.0f);
    r->set_orientation(1.5f);
    r->set_pixel_x(0);
    r->set_pixel_y(0);
    return p;
}
} // namespace

class TestSslVision : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void endpointsParse()
    {
        UdpEndpoint e;
        QVERIFY(UdpEndpoint::parse(QStringLiteral("224.5.23.2:10006@eth0"), e));
        QCOMPARE(e.address, QHostAddress(QStringLiteral("224.5.23.2")));
        QCOMPARE(int(e.port), 10006);
        QCOMPARE(e.interfaceName, QStringLiteral("eth0"));
        QVERIFY(e.isMulticast());
        QVERIFY(UdpEndpoint::parse(QStringLiteral("127.0.0.1:10020"), e));
        QVERIFY(!e.isMulticast());
        QVERIFY(UdpEndpoint::parse(QStringLiteral(":10006"), e));
        QCOMPARE(e.address, QHostAddress(QHostAddress::AnyIPv4));
        QString why;
        QVERIFY(!UdpEndpoint::parse(QStringLiteral("localhost"), e, &why));
        QVERIFY(why.contains(QStringLiteral("localhost")));
        QVERIFY(!UdpEndpoint::parse(QStringLiteral("1.2.3.4:70000"), e));
        QVERIFY(!UdpEndpoint::parse(QStringLiteral("nohost:1"), e));
        QCOMPARE(UdpEndpoint::sslVision().port, quint16(10006));
        QCOMPARE(UdpEndpoint::referee().address, QHostAddress(QStringLiteral("224.5.23.1")));
    }

    void detectionConvertsMillimetresToMetres()
    {
        DetectionFrame f;
        QVERIFY(SslVisionConversion::fromProto(detectionPacket(2, 100.0).detection(), f));
        QCOMPARE(f.cameraId, 2);
        QCOMPARE(f.frameNumber, 7u);
        QCOMPARE(f.captureTime_s, 100.0);
        QCOMPARE(f.balls.size(), size_t(1));
        QCOMPARE(f.balls[0].position_m.x(), 1.5);   // 1500 mm
        QCOMPARE(f.balls[0].position_m.y(), -0.25); // −250 mm
        QCOMPARE(f.robots.size(), size_t(1));
        QCOMPARE(f.robots[0].robot, (RobotId{Team::Yellow, 3}));
        QCOMPARE(f.robots[0].position_m.x(), -4.5);
        QCOMPARE(f.robots[0].position_m.y(), 3.0);
        QVERIFY(std::abs(f.robots[0].orientation_rad - 1.5) < 1e-6);
        // and back: 0.123 m → 123 mm
        DetectionFrame g;
        g.cameraId = 1;
        RobotDetection r;
        r.robot = {Team::Blue, 15};
        r.position_m = {0.123, -2.0};
        r.hasOrientation = false;
        g.robots.push_back(r);
        SSL_DetectionFrame p;
        SslVisionConversion::toProto(g, p);
        QCOMPARE(p.robots_blue_size(), 1);
        QCOMPARE(p.robots_yellow_size(), 0);
        QCOMPARE(p.robots_blue(0).x(), 123.0f);
        QCOMPARE(p.robots_blue(0).y(), -2000.0f);
        QCOMPARE(p.robots_blue(0).robot_id(), 15u);
        QVERIFY(!p.robots_blue(0).has_orientation());
    }

    void geometryConvertsAndKeepsWhatIsMissing()
    {
        SSL_GeometryData g;
        SSL_GeometryFieldSize *f = g.mutable_field();
        f->set_field_length(12000);
        f->set_field_width(9000);
        f->set_goal_width(1800);
        f->set_goal_depth(180);
        f->set_boundary_width(300);
        f->set_penalty_area_depth(1800);
        f->set_penalty_area_width(3600);
        SSL_FieldCircularArc *arc = f->add_field_arcs();
        arc->set_name("CenterCircle");
        arc->mutable_center()->set_x(0);
        arc->mutable_center()->set_y(0);
        arc->set_radius(500);
        arc->set_a1(0);
        arc->set_a2(6.28f);
        arc->set_thickness(10);
        FieldGeometry base = FieldGeometry::thesis();
        FieldGeometry out;
        QVERIFY(SslVisionConversion::fromProto(g, base, out));
        QCOMPARE(out.length_m, 12.0);
        QCOMPARE(out.width_m, 9.0);
        QCOMPARE(out.goalWidth_m, 1.8);
        QCOMPARE(out.defenseAreaDepth_m, 1.8);
        QCOMPARE(out.centerCircleRadius_m, 0.5); // from the arc
        QCOMPARE(out.goalHeight_m, base.goalHeight_m); // not in the packet
        // Round trip of a whole geometry.
        SSL_GeometryData back;
        SslVisionConversion::toProto(FieldGeometry::divisionA(), back);
        QCOMPARE(back.field().field_length(), 12000);
        QCOMPARE(back.field().penalty_area_width(), 3600);
        QVERIFY(back.field().field_lines_size() > 0);
        f->set_field_width(0);
        QString why;
        QVERIFY(!SslVisionConversion::fromProto(g, base, out, &why));
        QVERIFY(!why.isEmpty());
    }

    void publisherToReceiverOnLoopback()
    {
        SslVisionReceiver rx(loopbackOptions());
        QString error;
        QVERIFY2(rx.open(&error), qPrintable(error));
        QVERIFY(rx.localPort() != 0);
        SslVisionPublisher::Options po;
        po.target = {kLoopback, rx.localPort(), {}};
        SslVisionPublisher tx(po);

        DetectionFrame f;
        f.cameraId = 1;
        f.frameNumber = 42;
        f.captureTime_s = 10.0;
        f.sentTime_s = 10.01;
        BallDetection b;
        b.position_m = {0.5, -0.75};
        f.balls.push_back(b);
        RobotDetection r;
        r.robot = {Team::Blue, 4};
        r.position_m = {-1.0, 2.0};
        r.orientation_rad = -0.5;
        f.robots.push_back(r);
        QVERIFY(tx.publish(f, FieldGeometry::divisionA()));
        f.frameNumber = 43;
        f.captureTime_s = 10.0 + 1.0 / 60.0;
        QVERIFY(tx.publish(f));

        std::vector<DetectionFrame> got;
        QTRY_VERIFY_WITH_TIMEOUT((
            [&] { auto d = rx.takeDetections(); got.insert(got.end(), d.begin(), d.end()); return got.size() == 2; }()), 5000);
        QCOMPARE(got[0].frameNumber, 42u);
        QCOMPARE(got[1].frameNumber, 43u);
        QCOMPARE(got[0].cameraId, 1);
        QCOMPARE(got[0].balls.at(0).position_m.x(), 0.5);
        QCOMPARE(got[0].balls.at(0).position_m.y(), -0.75);
        QCOMPARE(got[0].robots.at(0).robot, (RobotId{Team::Blue, 4}));
        QCOMPARE(got[0].robots.at(0).position_m.y(), 2.0);
        QVERIFY(std::abs(got[0].robots.at(0).orientation_rad + 0.5) < 1e-6);
        QVERIFY(rx.geometry().has_value());
        QCOMPARE(rx.geometry()->length_m, 12.0);
        QCOMPARE(rx.geometryUpdates(), std::uint64_t(1));
        QCOMPARE(rx.stats().accepted, std::uint64_t(2));
        QCOMPARE(rx.stats().rejected(), std::uint64_t(0));
        QCOMPARE(tx.sent(), std::uint64_t(2));
    }

    void badDatagramsAreCountedNotFatal()
    {
        auto o = loopbackOptions();
        o.maxDatagramBytes = 1000;
        SslVisionReceiver rx(o);
        QVERIFY(rx.open());
        QUdpSocket s;
        auto send = [&](const QByteArray &d) { QCOMPARE(s.writeDatagram(d, kLoopback, rx.localPort()), qint64(d.size())); };
        const QByteArray good = bytesOf(detectionPacket(0, 50.0));
        send(QByteArray("\xff\xff\xff\xff garbage", 13));         // malformed
        send(good.left(good.size() / 2));                          // truncated → malformed
        send(QByteArray(1001, '\0'));                              // oversized
        send(QByteArray());                                        // empty wrapper → wrong
        SSL_WrapperPacket badId = detectionPacket(0, 51.0);
        badId.mutable_detection()->mutable_robots_blue()->Add()->CopyFrom(badId.detection().robots_yellow(0));
        badId.mutable_detection()->mutable_robots_blue(0)->set_robot_id(16);
        send(bytesOf(badId));                                      // robot id 16 → wrong
        SSL_WrapperPacket badCam = detectionPacket(99, 52.0);
        send(bytesOf(badCam));                                     // camera 99 → wrong
        send(good);                                                // accepted (t = 50)
        send(good);                                                // same capture time → stale
        send(bytesOf(detectionPacket(0, 49.99)));                  // older → stale
        send(bytesOf(detectionPacket(0, 20.0)));                   // 30 s back: vision restarted → accepted
        // Unknown fields (a newer sender) are fine.
        QByteArray withUnknown = bytesOf(detectionPacket(1, 60.0));
        withUnknown.append(QByteArray::fromHex("f80701")); // field 127, varint 1
        send(withUnknown);                                         // accepted
        QTRY_COMPARE_WITH_TIMEOUT((rx.poll(), rx.stats().datagrams), std::uint64_t(11), 5000);
        const InputStats &st = rx.stats();
        QCOMPARE(st.malformed, std::uint64_t(2));
        QCOMPARE(st.oversized, std::uint64_t(1));
        QCOMPARE(st.wrong, std::uint64_t(3));
        QCOMPARE(st.stale, std::uint64_t(2));
        QCOMPARE(st.accepted, std::uint64_t(3));
        QCOMPARE(rx.takeDetections().size(), size_t(3));
        // Non-finite coordinates.
        SSL_WrapperPacket nan = detectionPacket(2, 70.0);
        nan.mutable_detection()->mutable_balls(0)->set_x(std::numeric_limits<float>::quiet_NaN());
        QVERIFY(!rx.processDatagram(bytesOf(nan)));
        QCOMPARE(rx.stats().wrong, std::uint64_t(4));
    }

    void stampsAreConvertedToOurClockPerCamera()
    {
        // Camera 0 stamps like grSim (seconds since it started), camera 1 like
        // a machine 3.5 s ahead of ours; both frames take 4 ms from capture to
        // sending (detectionPacket) and 1 ms on the wire. Our clock: 1.7e9 s.
        SslVisionReceiver rx(loopbackOptions());
        const double ours0 = 1.7e9;
        for (int k = 0; k < 120; ++k) {
            const double ours = ours0 + k / 60.0; // when the frames were captured, on our clock
            QVERIFY(rx.processDatagram(bytesOf(detectionPacket(0, 12.0 + k / 60.0)), ours + 0.005));
            QVERIFY(rx.processDatagram(bytesOf(detectionPacket(1, ours + 3.5)), ours + 0.005));
        }
        const auto frames = rx.takeDetections();
        QCOMPARE(frames.size(), size_t(240));
        for (const DetectionFrame &f : frames) {
            // The wire's 1 ms floor counts as zero: the capture lands 4 ms
            // before the packet arrived on our clock.
            QVERIFY2(std::abs((f.sentTime_s - f.captureTime_s) - 0.004) < 1e-6, qPrintable(QString::number(f.sentTime_s - f.captureTime_s)));
            QVERIFY(f.captureTime_s > ours0 - 0.01 && f.captureTime_s < ours0 + 2.1);
        }
        // The last frame of camera 0: captured at ours0 + 119/60, arrived 5 ms later.
        QVERIFY(std::abs(frames[238].captureTime_s - (ours0 + 119 / 60.0 + 0.001)) < 1e-5);
        QVERIFY(std::abs(frames[239].captureTime_s - (ours0 + 119 / 60.0 + 0.001)) < 1e-5);
        const auto clocks = rx.clocks();
        QCOMPARE(clocks.size(), size_t(2));
        // sender − ours, less the 1 ms floor: 12 − 1.7e9 − 0.001 + 0.004 (t_sent is 4 ms after capture)
        QVERIFY2(std::abs(clocks.at(0).offset_s - (12.0 - ours0 - 0.001)) < 1e-5, qPrintable(QString::number(clocks.at(0).offset_s, 'f', 6)));
        QVERIFY(clocks.at(0).absurd);
        QVERIFY2(std::abs(clocks.at(1).offset_s - (3.5 - 0.001)) < 1e-5, qPrintable(QString::number(clocks.at(1).offset_s, 'f', 6)));
        QVERIFY(!clocks.at(1).absurd);
        QCOMPARE(clocks.at(0).samples, std::uint64_t(120));
        QCOMPARE(clocks.at(0).jumps, std::uint64_t(0));
    }

    void survivesMutatedPackets()
    {
        // 20 000 mutations of a good packet (flipped bytes, cuts, splices):
        // never a crash, every datagram in exactly one counter.
        SslVisionReceiver rx(loopbackOptions());
        SSL_WrapperPacket p = detectionPacket(0, 1.0);
        SslVisionConversion::toProto(FieldGeometry::divisionB(), *p.mutable_geometry());
        const QByteArray good = bytesOf(p);
        std::uint32_t state = 12345;
        auto next = [&] { state = state * 1664525u + 1013904223u; return state >> 8; };
        for (int i = 0; i < 20000; ++i) {
            QByteArray d = good;
            const int edits = 1 + static_cast<int>(next() % 4);
            for (int e = 0; e < edits; ++e) {
                switch (next() % 3) {
                case 0: d[static_cast<int>(next() % static_cast<std::uint32_t>(d.size()))] = static_cast<char>(next()); break;
                case 1: d.truncate(static_cast<int>(next() % static_cast<std::uint32_t>(d.size() + 1))); break;
                default: d.insert(static_cast<int>(next() % static_cast<std::uint32_t>(d.size() + 1)), good.mid(static_cast<int>(next() % 64), 8));
                }
                if (d.isEmpty())
                    break;
            }
            rx.processDatagram(d);
            rx.takeDetections();
        }
        const InputStats &st = rx.stats();
        QCOMPARE(st.accepted + st.rejected(), std::uint64_t(20000));
        QVERIFY(st.malformed > 1000); // most mutations break the encoding
    }

    void runsOnItsOwnThread()
    {
        // As the engine will own it: created here, moved to a thread with its
        // own event loop, opened and drained there; signals arrive queued.
        QThread engine;
        auto *rx = new SslVisionReceiver(loopbackOptions());
        rx->moveToThread(&engine);
        connect(&engine, &QThread::finished, rx, &QObject::deleteLater);
        engine.start();
        bool opened = false;
        quint16 port = 0;
        QMetaObject::invokeMethod(rx, [&] { opened = rx->open(); port = rx->localPort(); },
                                  Qt::BlockingQueuedConnection);
        QVERIFY(opened);
        QSignalSpy available(rx, &SslVisionReceiver::detectionsAvailable);
        QUdpSocket s;
        DetectionFrame f;
        f.frameNumber = 99;
        s.writeDatagram(SslVisionPublisher::encode(&f, nullptr), kLoopback, port);
        QTRY_VERIFY_WITH_TIMEOUT(available.count() >= 1, 5000); // readyRead drained it on the engine thread
        std::vector<DetectionFrame> got;
        QMetaObject::invokeMethod(rx, [&] { got = rx->takeDetections(); }, Qt::BlockingQueuedConnection);
        QCOMPARE(got.size(), size_t(1));
        QCOMPARE(got[0].frameNumber, 99u);
        engine.quit();
        QVERIFY(engine.wait(5000));
    }

    void multicastPathBindsAndJoinsOnly()
    {
        // The multicast code path with a loopback-only configuration: bind
        // and join, never send to the group. Joining makes the kernel send an
        // IGMP membership report for the group on lo, so by the project's
        // network rule (tests send only to 127.0.0.1) this runs only when
        // asked for: SSL_TEST_MULTICAST_JOIN=1.
        if (!qEnvironmentVariableIsSet("SSL_TEST_MULTICAST_JOIN"))
            QSKIP("multicast join not run by default (set SSL_TEST_MULTICAST_JOIN=1)");
        SslVisionReceiver::Options o;
        o.endpoint = {QHostAddress(QStringLiteral("224.5.23.2")), 0, QStringLiteral("lo")};
        SslVisionReceiver rx(o);
        QString error;
        if (rx.open(&error)) {
            QVERIFY(rx.isOpen());
            QVERIFY(rx.takeDetections().empty());
            rx.close();
            QVERIFY(!rx.isOpen());
        } else {
            QVERIFY2(error.contains(QStringLiteral("224.5.23.2")), qPrintable(error));
        }
    }

    void multicastOnAMissingInterfaceFailsBeforeJoining()
    {
        // The multicast path up to the join (bind, interface lookup): an
        // interface that does not exist is refused, naming it, before any
        // membership is asked for, so nothing leaves the socket.
        SslVisionReceiver::Options o;
        o.endpoint = {QHostAddress(QStringLiteral("224.5.23.2")), 0, QStringLiteral("no-such-interface0")};
        QString error;
        SslVisionReceiver bad(o);
        QVERIFY(!bad.open(&error));
        QVERIFY2(error.contains(QStringLiteral("no-such-interface0")), qPrintable(error));
        QVERIFY(bad.takeDetections().empty()); // closed input: harmless
    }
};

QTEST_GUILESS_MAIN(TestSslVision)
#include "tst_sslvision.moc"
