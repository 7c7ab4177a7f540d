// ExtiHallCapture against fake EXTI/SYSCFG/TIM/GPIO with the robot board's
// pins: EXTI routing, both edges, stamps from the capture counter, per-wheel
// queues, glitch rejection, overflow; and the captured edges give the speed
// of thesis eq. 3.2 through the firmware's own HallSpeedEstimator.
#include "FakeRegisters.h"

#include "firmware/core/HallSpeedEstimator.h"
#include "firmware/core/HallTransitionTable.h"
#include "firmware/ports/stm32f405/ExtiHallCapture.h"
#include "firmware/ports/stm32f405/boards/SslRobotF405.h"

#include <QtTest>

using namespace ssl::fw;
using namespace ssl::fw::stm32;
using fwtest::Fake;

namespace {
struct Rig
{
    Fake<ExtiRegs> exti;
    Fake<SyscfgRegs> syscfg;
    Fake<TimRegs> tim;
    fwtest::FakeGpioBank gpio;
    ExtiHallCapture hall{*exti, *syscfg, *tim, gpio};

    Rig() { hall.init(board::kHall); }

    // Wheel 0 lines are PE0..2: state bits straight into IDR.
    void wheel0(uint8_t state, uint16_t stamp)
    {
        gpio.port(PortE).IDR = (gpio.port(PortE).IDR & ~7u) | state;
        tim->CNT = stamp;
        exti->PR = 0x7u; // a line of the wheel changed
        hall.onExtiInterrupt();
    }
};
} // namespace

class TestStm32Hall : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void routingAndTimer()
    {
        Rig rig;
        // PE0..PE7 -> EXTICR[0], [1] = port E (4) in every nibble; PB12..15 -> EXTICR[3] = port B (1)
        QCOMPARE(uint32_t(rig.syscfg->EXTICR[0]), 0x4444u);
        QCOMPARE(uint32_t(rig.syscfg->EXTICR[1]), 0x4444u);
        QCOMPARE(uint32_t(rig.syscfg->EXTICR[2]), 0u);
        QCOMPARE(uint32_t(rig.syscfg->EXTICR[3]), 0x1111u);
        QCOMPARE(rig.hall.lineMask(), 0xF0FFu);
        QCOMPARE(uint32_t(rig.exti->RTSR), 0xF0FFu);
        QCOMPARE(uint32_t(rig.exti->FTSR), 0xF0FFu);
        QCOMPARE(uint32_t(rig.exti->IMR), 0xF0FFu);
        // 84 MHz / 84 = 1 MHz, free-running over 16 bits
        QCOMPARE(uint32_t(rig.tim->PSC), 83u);
        QCOMPARE(uint32_t(rig.tim->ARR), 0xFFFFu);
        QCOMPARE(uint32_t(rig.tim->CR1) & 1u, 1u);
        // pull-ups on the Hall inputs (0b01), inputs (0b00)
        QCOMPARE(uint32_t(rig.gpio.port(PortE).PUPDR), 0x5555u);
        QCOMPARE(uint32_t(rig.gpio.port(PortE).MODER), 0u);
        QCOMPARE(extiIrqForLine(0), 6u);
        QCOMPARE(extiIrqForLine(4), 10u);
        QCOMPARE(extiIrqForLine(7), 23u);
        QCOMPARE(extiIrqForLine(13), 40u);
    }

    void edgesAreStampedPerWheel()
    {
        Rig rig;
        rig.wheel0(1, 1234);
        QCOMPARE(uint32_t(rig.exti->PR), 0x7u); // the pending lines written back (write 1 to clear)
        // wheel 3: PB13 (A), PB14 (B), PB15 (C) -> state 5 = A + C
        rig.gpio.port(PortB).IDR = (1u << 13) | (1u << 15);
        rig.tim->CNT = 0xFFF0;
        rig.exti->PR = (1u << 13) | (1u << 15);
        rig.hall.onExtiInterrupt();
        hal::HallEdge e[8];
        QCOMPARE(rig.hall.drainEdges(0, e, 8), size_t(1));
        QCOMPARE(e[0].state, uint8_t(1));
        QCOMPARE(e[0].captureCount, uint16_t(1234));
        QCOMPARE(rig.hall.drainEdges(3, e, 8), size_t(1));
        QCOMPARE(e[0].state, uint8_t(5));
        QCOMPARE(e[0].captureCount, uint16_t(0xFFF0));
        QCOMPARE(rig.hall.drainEdges(1, e, 8), size_t(0));
        QCOMPARE(rig.hall.hallState(3), uint8_t(5));
        // the same state again (a glitch shorter than the latency): no edge
        rig.wheel0(1, 1300);
        QCOMPARE(rig.hall.drainEdges(0, e, 8), size_t(0));
        // an interrupt for lines that are not Hall lines: nothing
        rig.exti->PR = 1u << 9;
        rig.hall.onExtiInterrupt();
        QCOMPARE(uint32_t(rig.exti->PR), 0u);
    }

    void queueOverflowIsCounted()
    {
        Rig rig;
        for (int i = 0; i < 33; ++i) {
            rig.wheel0(i % 2 == 0 ? 1 : 3, uint16_t(i * 100));
        }
        hal::HallEdge e[40];
        QCOMPARE(rig.hall.drainEdges(0, e, 40), ExtiHallCapture::kQueue);
        QCOMPARE(rig.hall.queueOverflows(), 1u);
        QCOMPARE(e[31].captureCount, uint16_t(3100)); // oldest first, the 33rd dropped
    }

    void capturedEdgesGiveTheSpeed()
    {
        // 200 Hz electrical: six transitions 1000000 / (6 x 200) = 833 us apart
        // (eq. 3.2: f_hall = f_c / (6 x gap)); the stamp counter wraps on the way.
        Rig rig;
        HallSpeedEstimator est;
        est.reset(1, 60000);
        uint16_t stamp = 60000;
        for (int k = 1; k <= 18; ++k) {
            stamp = uint16_t(stamp + 833);
            rig.wheel0(kHallSequence[k % 6], stamp);
            hal::HallEdge e[4];
            const size_t n = rig.hall.drainEdges(0, e, 4);
            for (size_t i = 0; i < n; ++i) {
                est.onEdge(e[i].state, e[i].captureCount);
            }
        }
        QVERIFY(std::abs(est.hallHz() - 1000000.0f / (6 * 833)) < 0.01f);
        QCOMPARE(est.invalidTransitions(), 0u);
    }
};

QTEST_GUILESS_MAIN(TestStm32Hall)
#include "tst_stm32_hall.moc"
