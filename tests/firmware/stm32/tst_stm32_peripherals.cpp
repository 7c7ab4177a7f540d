// TimerTick, StmAdc, Iwdg and TimerKicker against fake registers: reload
// and prescaler for the 2 ms tick (incl. the write order QEMU's timer model
// needs), ADC scaling through the dividers, IWDG prescaler/reload, and the
// kicker's one-pulse set-up and charger hand-over. Numbers by hand.
#include "FakeRegisters.h"

#include "firmware/ports/stm32f405/Iwdg.h"
#include "firmware/ports/stm32f405/StmAdc.h"
#include "firmware/ports/stm32f405/TimerKicker.h"
#include "firmware/ports/stm32f405/TimerTick.h"
#include "firmware/ports/stm32f405/boards/SslRobotF405.h"

#include <QtTest>

using namespace ssl::fw::stm32;
using fwtest::Fake;

class TestStm32Peripherals : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void tickOn32BitTimer()
    {
        Fake<TimRegs> tim;
        Fake<NvicRegs> nvic;
        tim->PSC = 0xDEAD; // sentinel: must stay unwritten (QEMU re-bases its alarm on PSC/CNT/EGR writes)
        TimerTick tick(*tim, nvic.regs, 50, 84000000, true); // TIM5
        tick.start(2000);
        QCOMPARE(tick.prescaler(), 0u);
        QCOMPARE(tick.reload(), 167999u); // 84 MHz x 2 ms - 1
        QCOMPARE(uint32_t(tim->ARR), 167999u);
        QCOMPARE(uint32_t(tim->PSC), 0xDEADu);
        QCOMPARE(uint32_t(tim->EGR), 0u);
        QCOMPARE(uint32_t(tim->DIER), 1u); // UIE
        QCOMPARE(uint32_t(tim->CR1), 1u);  // CEN
        QCOMPARE(uint32_t(nvic->ISER[1]), 1u << 18); // IRQ 50
        QCOMPARE(int(nvic->IP[50]), int(TimerTick::kIrqPriority));
        // the QEMU board: 1 GHz model clock, TIM2
        Fake<TimRegs> tim2;
        TimerTick qemu(*tim2, nvic.regs, 28, 1000000000, true);
        qemu.start(2000);
        QCOMPARE(uint32_t(tim2->ARR), 1999999u);
        QCOMPARE(uint32_t(nvic->ISER[0]), 1u << 28);
    }

    void tickOn16BitTimer()
    {
        Fake<TimRegs> tim;
        Fake<NvicRegs> nvic;
        TimerTick tick(*tim, nvic.regs, 29, 84000000, false); // TIM3
        tick.start(2000);
        // 168 000 counts do not fit 16 bits: divide by ceil(168000 / 65536) = 3
        QCOMPARE(tick.prescaler(), 2u);
        QCOMPARE(tick.reload(), 55999u);
        QCOMPARE(uint32_t(tim->PSC), 2u);
        QCOMPARE(uint32_t(tim->EGR), 1u); // UG loads PSC now
        QCOMPARE((tick.prescaler() + 1) * (tick.reload() + 1), 168000u);
    }

    void tickAcknowledge()
    {
        Fake<TimRegs> tim;
        Fake<NvicRegs> nvic;
        TimerTick tick(*tim, nvic.regs, 28, 84000000, true);
        QVERIFY(!tick.acknowledge());
        tim->SR = tim::kSrUif | (1u << 1);
        QVERIFY(tick.acknowledge());
        QCOMPARE(uint32_t(tim->SR) & tim::kSrUif, 0u); // rc_w0: 0 written to UIF only
        QCOMPARE(uint32_t(tim->SR) & (1u << 1), 1u << 1);
    }

    void adcScaling()
    {
        Fake<AdcRegs> adc;
        Reg ccr = 0;
        StmAdc a(*adc, ccr);
        a.init(board::kAdc);
        QCOMPARE(uint32_t(ccr), 1u << 16);             // ADCPRE /4: 21 MHz
        QCOMPARE(uint32_t(adc->SMPR1), 4u | (4u << 3)); // channels 10, 11: 84 cycles
        QCOMPARE(uint32_t(adc->SQR3), 10u);             // battery first
        QCOMPARE(uint32_t(adc->CR2), (1u << 30) | 1u);  // SWSTART | ADON
        adc->SR = adc::kSrEoc;
        adc->DR = 2048;
        a.service();
        // 2048 / 4095 x 3.3 V x (100k + 10k) / 10k = 18.154 V
        QCOMPARE(a.batteryMillivolts(), uint16_t(18154));
        QCOMPARE(uint32_t(adc->SQR3), 11u); // then the kicker
        QCOMPARE(a.eocMissing(), 0u);
        adc->SR = 0; // QEMU: never an EOC
        adc->DR = 4095;
        a.service();
        // full scale: 3.3 V x (1M + 10k) / 10k = 333.3 V
        QCOMPARE(a.kickerVolts(), uint16_t(333));
        QCOMPARE(a.eocMissing(), 1u);
        QCOMPARE(uint32_t(adc->SQR3), 10u);
        QCOMPARE(a.conversions(), 2u);
    }

    void watchdogSettings()
    {
        // LSI 32 kHz: 50 ms / (4 / 32 kHz) = 400 counts -> PR 0, RLR 399
        QCOMPARE(Iwdg::settingFor(50).prescalerCode, 0u);
        QCOMPARE(Iwdg::settingFor(50).reload, 399u);
        QCOMPARE(Iwdg::settingFor(250).reload, 1999u);
        // 1 s: /4 gives 8000 > 4096, /8 gives 4000 -> PR 1, RLR 3999
        QCOMPARE(Iwdg::settingFor(1000).prescalerCode, 1u);
        QCOMPARE(Iwdg::settingFor(1000).reload, 3999u);
        QCOMPARE(Iwdg::settingFor(100000).prescalerCode, 6u);
        QCOMPARE(Iwdg::settingFor(100000).reload, 0xFFFu);

        Fake<IwdgRegs> iwdg;
        Fake<RccRegs> rcc;
        rcc->CSR = rcc::kCsrIwdgRstf;
        Iwdg w(*iwdg, *rcc);
        w.captureResetCause();
        QVERIFY(w.causedLastReset());
        QVERIFY(rcc->CSR & rcc::kCsrRmvf);
        w.start(50);
        QCOMPARE(uint32_t(iwdg->PR), 0u);
        QCOMPARE(uint32_t(iwdg->RLR), 399u);
        QCOMPARE(uint32_t(iwdg->KR), 0xAAAAu);
        iwdg->KR = 0;
        w.refresh();
        QCOMPARE(uint32_t(iwdg->KR), 0xAAAAu);
    }

    void kickerPulse()
    {
        Fake<TimRegs> tim;
        fwtest::FakeGpioBank gpio;
        TimerKicker k(*tim, gpio);
        k.init(board::kKicker);
        QCOMPARE(uint32_t(tim->PSC), 83u);   // 84 MHz -> 1 us per count
        QCOMPARE(uint32_t(tim->CCER), 0x11u); // CC1E | CC2E
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(0, true)); // charger on
        QVERIFY(k.charging());
        k.fire(1000, false);
        QVERIFY(!k.charging());
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(0, false));
        // CH1 PWM mode 2 (0x70), CH2 forced inactive (0x40 << 8)
        QCOMPARE(uint32_t(tim->CCMR1), 0x4070u);
        QCOMPARE(uint32_t(tim->CCR[0]), 1u);
        QCOMPARE(uint32_t(tim->ARR), 1001u); // high from count 1 to 1001: 1000 us
        QCOMPARE(uint32_t(tim->CR1), 0x9u);  // OPM | CEN
        k.fire(500, true); // still pulsing: ignored
        QCOMPARE(k.pulses(), 1u);
        k.service();
        QVERIFY(!k.charging()); // the timer still runs
        tim->CR1 = 0;           // the hardware clears CEN at the update event
        k.service();
        QVERIFY(k.charging());
        QCOMPARE(uint32_t(gpio.port(PortD).BSRR), fwtest::bsrr(0, true));
        k.fire(500, true); // chip: CH2 PWM mode 2, CH1 forced inactive
        QCOMPARE(uint32_t(tim->CCMR1), 0x7040u);
        QCOMPARE(uint32_t(tim->CCR[1]), 1u);
        QCOMPARE(k.pulses(), 2u);
    }
};

QTEST_GUILESS_MAIN(TestStm32Peripherals)
#include "tst_stm32_peripherals.moc"
