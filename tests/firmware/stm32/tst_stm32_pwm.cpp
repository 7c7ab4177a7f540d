// AdvancedTimerPwm against fake TIM1/TIM8/GPIO: the timer set-up for 20 kHz
// centre-aligned PWM with complementary outputs and dead time, the dead-time
// generator encoding of RM0090 17.4.18 (values worked out by hand), and
// duty/direction per channel of the robot board.
#include "FakeRegisters.h"

#include "firmware/ports/stm32f405/AdvancedTimerPwm.h"
#include "firmware/ports/stm32f405/boards/SslRobotF405.h"

#include <QtTest>

using namespace ssl::fw::stm32;
using fwtest::Fake;

class TestStm32Pwm : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void deadTimeEncoding()
    {
        // 500 ns at 168 MHz = 84 clocks: range 1, DTG = 84
        QCOMPARE(AdvancedTimerPwm::deadTimeGenerator(500, 168000000), uint8_t(84));
        // 1 us = 168 clocks: range 2, (64 + 20) x 2 -> 0x80 | 20
        QCOMPARE(AdvancedTimerPwm::deadTimeGenerator(1000, 168000000), uint8_t(0x94));
        QCOMPARE(AdvancedTimerPwm::deadTimeClocks(0x94), 168u);
        // 2 us = 336 clocks: range 3, (32 + 10) x 8 -> 0xC0 | 10
        QCOMPARE(AdvancedTimerPwm::deadTimeGenerator(2000, 168000000), uint8_t(0xCA));
        QCOMPARE(AdvancedTimerPwm::deadTimeClocks(0xCA), 336u);
        // 5 us = 840 clocks: range 4, (32 + 21) x 16 = 848 >= 840 -> 0xE0 | 21
        QCOMPARE(AdvancedTimerPwm::deadTimeGenerator(5000, 168000000), uint8_t(0xF5));
        QCOMPARE(AdvancedTimerPwm::deadTimeClocks(0xF5), 848u);
        // beyond 1008 clocks: the longest
        QCOMPARE(AdvancedTimerPwm::deadTimeGenerator(10000, 168000000), uint8_t(0xFF));
        QCOMPARE(AdvancedTimerPwm::deadTimeClocks(0xFF), 1008u);
        // every request up to the maximum: never shorter, and less than one step longer
        for (uint32_t clocks = 0; clocks <= 1008; ++clocks) {
            const uint32_t ns = clocks * 1000u / 168u; // rounds down, so >= clocks - 1 after rounding up
            const uint64_t need = (uint64_t(ns) * 168000000u + 999999999u) / 1000000000u;
            const uint32_t got = AdvancedTimerPwm::deadTimeClocks(AdvancedTimerPwm::deadTimeGenerator(ns, 168000000));
            const uint32_t step = need <= 127 ? 1 : need <= 254 ? 2 : need <= 504 ? 8 : 16;
            QVERIFY2(got >= need && got < need + step, qPrintable(QString("%1 ns: %2 / %3").arg(ns).arg(got).arg(need)));
        }
    }

    void timersForTwentyKilohertz()
    {
        Fake<TimRegs> tim1, tim8;
        fwtest::FakeGpioBank gpio;
        AdvancedTimerPwm pwm(*tim1, *tim8, gpio);
        pwm.init(board::kPwm);
        // 168 MHz / (PSC + 1) / (2 x 600) = 20 kHz -> PSC + 1 = 7
        QCOMPARE(pwm.prescaler(), 6u);
        for (Fake<TimRegs>* t : {&tim1, &tim8}) {
            QCOMPARE(uint32_t((*t)->PSC), 6u);
            QCOMPARE(uint32_t((*t)->ARR), 600u);
            // MOE | OSSR | OSSI | DTG 84 (500 ns)
            QCOMPARE(uint32_t((*t)->BDTR), 0x8000u | 0x800u | 0x400u | 84u);
            // centre-aligned mode 1 | ARPE | CEN
            QCOMPARE(uint32_t((*t)->CR1), 0x20u | 0x80u | 0x1u);
            QCOMPARE(uint32_t((*t)->EGR), 1u);
        }
        // TIM1 CH1..3: PWM mode 1 (0b110 << 4) with preload (1 << 3) = 0x68 each
        QCOMPARE(uint32_t(tim1->CCMR1), 0x6868u);
        QCOMPARE(uint32_t(tim1->CCMR2), 0x68u);
        // CCxE and CCxNE for channels 1..3: bits 0,2, 4,6, 8,10
        QCOMPARE(uint32_t(tim1->CCER), 0x555u);
        // TIM8 CH1 (wheel 3), CH2 (dribbler)
        QCOMPARE(uint32_t(tim8->CCMR1), 0x6868u);
        QCOMPARE(uint32_t(tim8->CCER), 0x55u);
        // PE9 = TIM1_CH1: AF1 in AFRH bits 4..7, mode alternate (0b10) at bits 18..19
        QCOMPARE((uint32_t(gpio.port(PortE).AFR[1]) >> 4) & 0xFu, 1u);
        QCOMPARE((uint32_t(gpio.port(PortE).MODER) >> 18) & 3u, 2u);
        // PA7 = TIM8_CH1N: AF3 in AFRL bits 28..31
        QCOMPARE((uint32_t(gpio.port(PortA).AFR[0]) >> 28) & 0xFu, 3u);
        // direction PD8..PD12 are outputs (0b01)
        for (uint32_t pin = 8; pin <= 12; ++pin) {
            QCOMPARE((uint32_t(gpio.port(PortD).MODER) >> (2 * pin)) & 3u, 1u);
        }
    }

    void dutyAndDirection()
    {
        Fake<TimRegs> tim1, tim8;
        fwtest::FakeGpioBank gpio;
        AdvancedTimerPwm pwm(*tim1, *tim8, gpio);
        pwm.init(board::kPwm);
        pwm.setWheelDuty(0, 300);
        QCOMPARE(uint32_t(tim1->CCR[0]), 300u);
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(8, false)); // forward: direction low
        pwm.setWheelDuty(2, -45);
        QCOMPARE(uint32_t(tim1->CCR[2]), 45u);
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(10, true));
        pwm.setWheelDuty(3, -700); // clamped to the 600 of thesis 3.2.1
        QCOMPARE(uint32_t(tim8->CCR[0]), 600u);
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(11, true));
        pwm.setWheelDuty(1, 32767);
        QCOMPARE(uint32_t(tim1->CCR[1]), 600u);
        pwm.setDribblerDuty(150);
        QCOMPARE(uint32_t(tim8->CCR[1]), 150u);
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(12, false));
        pwm.setWheelDuty(4, 100); // no such wheel: nothing written
        QCOMPARE(uint32_t(tim8->CCR[1]), 150u);
        QCOMPARE(uint32_t(tim1->CCR[3]), 0u);
    }
};

QTEST_GUILESS_MAIN(TestStm32Pwm)
#include "tst_stm32_pwm.moc"
