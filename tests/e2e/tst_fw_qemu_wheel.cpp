// The wheel workflow end to end on the cross-compiled firmware booted in
// QEMU (mps2-an386: its on-chip plant is the thesis's wheel), the station's
// own radio sink (XBeeSerialLink) on the pseudo-terminal QEMU makes for the
// robot's UART: a step test whose fit recovers the thesis motor (K = 0.02 ×
// 45 = 0.9 Hz per duty step, τ = 46.5 ms), gains accepted with the robot's
// gains_sequence, gains outside the Jury region (eq. 3.46) rejected, and a
// closed-loop step with the accepted gains. QEMU runs on the wall clock:
// waits are generous and event-driven; QEMU's output is read in complete
// lines only (a loaded machine delivers them in pieces).
#include "loop/Engine.h"
#include "loop/PortFactory.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <functional>

using namespace ssl;
using namespace ssl::loop;

namespace {
constexpr int kStartTimeoutMs = 10000;
constexpr int kWaitMs = 30000; // per step: generous, QEMU may run slower than real time
const RobotId kRobot{Team::Blue, SSL_FW_QEMU_ROBOT_ID};
constexpr double kThesisGain_HzPerStep = 0.02 * 45.0;
constexpr double kThesisTau_s = 0.0465;
} // namespace

class TestFwQemuWheel : public QObject
{
    Q_OBJECT

    QProcess m_qemu;
    QString m_pty;
    QByteArray m_output;
    std::unique_ptr<Engine> m_engine;

    bool waitFor(const std::function<bool()> &done, int timeoutMs = kWaitMs)
    {
        QElapsedTimer t;
        t.start();
        while (!done() && t.elapsed() < timeoutMs && m_qemu.state() == QProcess::Running)
            QTest::qWait(10);
        return done();
    }

    const WheelTestReport &report() const { return m_engine->wheelTests().report(); }

private Q_SLOTS:
    void initTestCase()
    {
        m_qemu.setProcessChannelMode(QProcess::MergedChannels);
        m_qemu.start(SSL_QEMU_SYSTEM_ARM, {"-M", SSL_FW_QEMU_MACHINE, "-nographic", "-monitor", "none", "-chardev",
                                           "pty,id=radio", "-serial", "chardev:radio", "-kernel", SSL_FW_QEMU_ELF});
        QVERIFY2(m_qemu.waitForStarted(kStartTimeoutMs), qPrintable(m_qemu.errorString()));
        // "char device redirected to /dev/pts/N (label radio)", read as whole lines
        static const QRegularExpression redirected(QStringLiteral("redirected to (/dev/pts/\\d+)"));
        QElapsedTimer t;
        t.start();
        while (m_pty.isEmpty() && t.elapsed() < kStartTimeoutMs && m_qemu.state() == QProcess::Running) {
            m_qemu.waitForReadyRead(100);
            m_output += m_qemu.readAll();
            int nl;
            while ((nl = m_output.indexOf('\n')) >= 0) {
                const QString line = QString::fromLocal8Bit(m_output.left(nl));
                m_output.remove(0, nl + 1);
                const auto m = redirected.match(line);
                if (m.hasMatch())
                    m_pty = m.captured(1);
            }
        }
        QVERIFY2(!m_pty.isEmpty(), "QEMU did not report its pty");
        QString error;
        const auto sink = PortFactory::createSink(QStringLiteral("radio:%1").arg(m_pty), nullptr, &error);
        QVERIFY2(sink, qPrintable(error));
        m_engine = std::make_unique<Engine>();
        m_engine->setSink(sink->sink);
        m_engine->start();
        QVERIFY2(waitFor([&] {
                     const auto *page = m_engine->radio().page(kRobot);
                     return page && page->telemetry;
                 }),
                 "no telemetry from the emulated robot over the pty");
    }

    void cleanupTestCase()
    {
        m_engine.reset(); // halts, closes the port
        m_qemu.kill();
        m_qemu.waitForFinished(5000);
    }

    void stepTestIdentifiesTheThesisWheel()
    {
        WheelStepRequest r;
        r.robot = kRobot;
        r.wheel = 1;
        r.dutySteps = 300;
        r.duration_s = 0.4;
        r.robotLifted = true;
        m_engine->wheelTest(r);
        QVERIFY2(report().refusal.isEmpty(), qPrintable(report().refusal));
        QVERIFY(waitFor([&] { return report().step.finished(); }));
        const WheelStepStatus &s = report().step;
        QVERIFY2(s.state == WheelStepStatus::State::Done, qPrintable(s.message));
        QCOMPARE(s.samples.size(), size_t(400));
        QVERIFY(s.fit && s.fit->model);
        const lti::FopdtModel &f = *s.fit->model;
        qInfo("QEMU fit: K = %.4f Hz/step, tau = %.2f ms, delay = %.2f ms (%d resend requests, %d repeats)", f.gain,
              f.tau_s * 1e3, f.delay_s * 1e3, s.resendRequests, s.requestRepeats);
        QVERIFY(std::abs(f.gain / kThesisGain_HzPerStep - 1.0) < 0.05);
        QVERIFY(std::abs(f.tau_s / kThesisTau_s - 1.0) < 0.05);
    }

    void gainsLoadAndVerify()
    {
        WheelGainsRequest g;
        g.robots = {kRobot};
        g.kpDis = 0.1;
        g.kdDis = 0.002;
        m_engine->wheelTest(g);
        QVERIFY(waitFor([&] { return report().gains && report().gains->finished(); }));
        const GainsVerdict accepted = report().gains->robots.at(0);
        QCOMPARE(accepted.state, GainsVerdict::State::Accepted);
        QCOMPARE(accepted.reportedSequence, accepted.sequence);

        // closed loop with them: the PI reaches the setpoint
        WheelStepRequest r;
        r.robot = kRobot;
        r.wheel = 0;
        r.setpoint_hz = 200.0;
        r.duration_s = 0.5;
        r.robotLifted = true;
        m_engine->wheelTest(r);
        QVERIFY(waitFor([&] { return report().step.finished(); }));
        QVERIFY2(report().step.state == WheelStepStatus::State::Done, qPrintable(report().step.message));
        QVERIFY(std::abs(report().step.samples.value.back() - 200.0) < 4.0);

        // outside the region: refused, the accepted sequence stays
        g.kdDis = 0.2;
        m_engine->wheelTest(g);
        QVERIFY(waitFor([&] { return report().gains && report().gains->finished(); }));
        QCOMPARE(report().gains->robots.at(0).state, GainsVerdict::State::Rejected);
        QCOMPARE(report().gains->robots.at(0).reportedSequence, accepted.sequence);
    }
};

QTEST_GUILESS_MAIN(TestFwQemuWheel)
#include "tst_fw_qemu_wheel.moc"
