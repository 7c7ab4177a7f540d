// SimulationTime, and SslVisionReceiver with it, against stamp streams built
// here: a simulation's time (grSim's 1/60 s per 17 ms tick, 2 % slow; and a
// wandering 0.70–0.95 of real time as measured against a real grSim on a
// loaded machine) and a real clock (200 ppm, jitter). Expected from the
// construction: a simulation is recognised within ~2 s of our time, its
// frames are then taken at their arrival (capture = arrival − the sender's
// own capture → send time), the rate is the one put in, no false jumps; a
// real clock is never called simulated; a restart counts once.
#include "net/SimulationTime.h"
#include "net/SslVisionReceiver.h"

#include "ssl_vision_wrapper.pb.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl;
using namespace ssl::net;

namespace {

constexpr double kTick_s = 1.0 / 60.0;      // sender time per frame
constexpr double kGrSimRate = kTick_s / 0.017; // grSim: one 1/60 s step per 17 ms timer tick

// Our seconds per sender second, changing every 2 s of ours between two rates.
struct SimulatedSender
{
    double slow, fast;
    double stamp_s = 0.0, ours_s = 0.0;
    std::mt19937 rng{11};
    std::exponential_distribution<double> jitter{1.0 / 0.0005};

    void next()
    {
        const double rate = static_cast<int>(ours_s / 2.0) % 2 == 0 ? slow : fast;
        stamp_s += kTick_s;
        ours_s += kTick_s / rate;
    }
    double received() { return ours_s + 0.0002 + jitter(rng); }
};

QByteArray packet(int camera, double tCapture, double tSent)
{
    SSL_WrapperPacket p;
    SSL_DetectionFrame *d = p.mutable_detection();
    d->set_frame_number(1);
    d->set_t_capture(tCapture);
    d->set_t_sent(tSent);
    d->set_camera_id(static_cast<std::uint32_t>(camera));
    const std::string s = p.SerializeAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}

} // namespace

class TestSimulationTime : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void recognisesASimulationsTime_data()
    {
        QTest::addColumn<double>("slow");
        QTest::addColumn<double>("fast");
        QTest::newRow("grSim, 17 ms ticks") << kGrSimRate << kGrSimRate;
        QTest::newRow("grSim on a loaded machine") << 0.70 << 0.95;
        QTest::newRow("twice as fast") << 2.0 << 2.0;
    }
    void recognisesASimulationsTime()
    {
        QFETCH(double, slow);
        QFETCH(double, fast);
        SimulationTime t;
        SimulatedSender s{slow, fast};
        s.ours_s = 1.7e9; // our clock: Unix time; the sender's: since its start
        const double start = s.ours_s;
        while (s.ours_s < start + 20.0) {
            s.next();
            const double r = s.received();
            t.observe(s.stamp_s, r);
            // Recognised once four 0.5 s bins span 1.5 s of ours (plus a bin of slack).
            if (s.ours_s > start + 2.1)
                QVERIFY2(t.simulated(), qPrintable(QString::number(s.ours_s - start)));
            // By the receive time: a stamp 4 ms before the last one is 4 ms before its arrival.
            QCOMPARE(t.toLocal(s.stamp_s - 0.004), r - 0.004);
        }
        // The drift is −(delay growth per sender second): 20 s of ours took stamp_s of its seconds.
        const double expected_ppm = -(20.0 / s.stamp_s - 1.0) * 1e6;
        QVERIFY2(std::abs(t.drift_ppm() - expected_ppm) < 0.03e6 + 0.01 * std::abs(expected_ppm),
                 qPrintable(QStringLiteral("%1 vs %2").arg(t.drift_ppm()).arg(expected_ppm)));
        QCOMPARE(t.restarts(), std::uint64_t(0));
        // sender − ours by the last packet: about −1.7e9 s.
        QVERIFY(std::abs(t.offset_s() - (s.stamp_s - start - 20.0)) < 1.0);
    }

    void aRealClockIsNotASimulation()
    {
        // 200 ppm fast, 3.5 s ahead, exponential jitter of 1 ms: a camera PC.
        SimulationTime t;
        std::mt19937 rng{3};
        std::exponential_distribution<double> jitter{1.0 / 0.001};
        for (int k = 0; k < 60 * 60; ++k) {
            const double ours = 1000.0 + k / 60.0;
            t.observe(ours + 3.5 + 200e-6 * ours, ours + 0.002 + jitter(rng));
            QVERIFY(!t.simulated());
        }
        QVERIFY(t.checked());
        QVERIFY2(std::abs(t.drift_ppm() - 200.0) < 300.0, qPrintable(QString::number(t.drift_ppm())));
    }

    void aRestartCountsOnceAndStaysSimulated()
    {
        SimulationTime t;
        SimulatedSender s{kGrSimRate, kGrSimRate};
        s.ours_s = 500.0;
        for (int k = 0; k < 300; ++k) {
            s.next();
            t.observe(s.stamp_s, s.received());
        }
        QVERIFY(t.simulated());
        s.stamp_s = 0.0; // grSim restarted: its time starts again
        for (int k = 0; k < 300; ++k) {
            s.next();
            t.observe(s.stamp_s, s.received());
            QVERIFY(t.simulated());
        }
        QCOMPARE(t.restarts(), std::uint64_t(1));
    }

    void theReceiverTakesASimulationsFramesAtArrival()
    {
        // Camera 0 is a grSim (2 % slow, since its start), camera 1 a real
        // clock 3.5 s ahead; both stamp t_sent 4 ms after t_capture.
        SslVisionReceiver::Options o;
        o.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}};
        SslVisionReceiver rx(o);
        SimulatedSender s{kGrSimRate, kGrSimRate};
        s.ours_s = 1.7e9;
        const double start = s.ours_s;
        double lastArrival = 0.0;
        while (s.ours_s < start + 4.0) {
            s.next();
            lastArrival = s.received();
            QVERIFY(rx.processDatagram(packet(0, s.stamp_s, s.stamp_s + 0.004), lastArrival));
            QVERIFY(rx.processDatagram(packet(1, s.ours_s + 3.5, s.ours_s + 3.504), s.ours_s + 0.006));
        }
        const std::vector<DetectionFrame> frames = rx.takeDetections();
        const DetectionFrame &grSim = frames[frames.size() - 2], &camera = frames.back();
        QCOMPARE(grSim.cameraId, 0);
        QVERIFY2(std::abs(grSim.captureTime_s - (lastArrival - 0.004)) < 1e-6, qPrintable(QString::number(grSim.captureTime_s - lastArrival)));
        QVERIFY(std::abs(grSim.sentTime_s - lastArrival) < 1e-6);
        // The real clock is still converted by its line: capture 4 ms before the 2 ms floor's arrival.
        QVERIFY(std::abs(camera.captureTime_s - (s.ours_s + 0.002)) < 1e-4);
        const auto clocks = rx.clocks();
        QVERIFY(SimulationTime::isSimulated(clocks.at(0)));
        QVERIFY(!SimulationTime::isSimulated(clocks.at(1)));
        QCOMPARE(clocks.at(0).jumps, std::uint64_t(0));
        const double expected_ppm = -(1.0 / kGrSimRate - 1.0) * 1e6; // −20 000 ppm
        QVERIFY2(std::abs(clocks.at(0).drift_ppm - expected_ppm) < 1000.0, qPrintable(QString::number(clocks.at(0).drift_ppm)));
        QVERIFY(clocks.at(0).absurd); // 57 years behind: still said
    }
};

QTEST_GUILESS_MAIN(TestSimulationTime)
#include "tst_simulationtime.moc"
