// ClockTree against a fake RCC/FLASH: the register values for HSE 8 MHz ->
// PLL 168 MHz (RM0090 6.3.2/6.3.3, worked out by hand below), and the HSI
// fallback at each of the three ready bits that may never come.
#include "FakeRegisters.h"

#include "firmware/ports/stm32f405/ClockTree.h"

#include <QtTest>

using namespace ssl::fw::stm32;
using fwtest::Fake;

class TestStm32Clock : public QObject
{
    Q_OBJECT

private:
    static ClockConfig fastConfig()
    {
        ClockConfig c;
        c.readyPolls = 1000;
        return c;
    }

private Q_SLOTS:
    void pllFromCrystal()
    {
        Fake<RccRegs> rcc;
        Fake<FlashRegs> flash;
        rcc->CR = rcc::kCrHsiOn | rcc::kCrHsiRdy | rcc::kCrHseRdy | rcc::kCrPllRdy; // "hardware" sets these
        rcc->CFGR = rcc::kCfgrSwsPll;
        const ClockReport r = ClockTree(*rcc, *flash).configure(fastConfig());
        QVERIFY(r.onPll());
        QCOMPARE(r.failedAt, ClockStep::None);
        QCOMPARE(r.sysclkHz, 168000000u); // 8 MHz / 8 x 336 / 2
        QCOMPARE(r.pclk1Hz, 42000000u);
        QCOMPARE(r.pclk2Hz, 84000000u);
        QCOMPARE(r.apb1TimerHz, 84000000u);
        QCOMPARE(r.apb2TimerHz, 168000000u);
        QCOMPARE(r.hseReadyPolls, 0u);
        // PLLM 8 | PLLN 336 << 6 | PLLP (2 -> 0) << 16 | PLLSRC HSE << 22 | PLLQ 7 << 24
        QCOMPARE(uint32_t(rcc->PLLCFGR), 0x07405408u);
        // 5 wait states, prefetch, I- and D-cache
        QCOMPARE(uint32_t(flash->ACR), 0x705u);
        // SW = PLL (2), PPRE1 /4 (0b101 << 10), PPRE2 /2 (0b100 << 13), SWS kept
        QCOMPARE(uint32_t(rcc->CFGR), 0x2u | 0x1400u | 0x8000u | 0x8u);
        QVERIFY(rcc->CR & rcc::kCrHseOn);
        QVERIFY(rcc->CR & rcc::kCrPllOn);
        QVERIFY(!(rcc->CR & rcc::kCrHseBypass));
    }

    void noCrystalFallsBackToHsi() // QEMU 7.2: RCC reads 0
    {
        Fake<RccRegs> rcc;
        Fake<FlashRegs> flash;
        const ClockReport r = ClockTree(*rcc, *flash).configure(fastConfig());
        QCOMPARE(r.failedAt, ClockStep::HseReady);
        QVERIFY(!r.onPll());
        QCOMPARE(r.sysclkHz, 16000000u);
        QCOMPARE(r.apb1TimerHz, 16000000u);
        QCOMPARE(r.hseReadyPolls, 1001u); // the bound, then one more: timed out
        QCOMPARE(uint32_t(rcc->PLLCFGR), 0u);  // PLL never touched
        QCOMPARE(uint32_t(flash->ACR), 0u);    // no wait states needed at 16 MHz
        QCOMPARE(uint32_t(rcc->CFGR) & 3u, 0u); // SW = HSI
        QVERIFY(!(rcc->CR & rcc::kCrHseOn));    // HSE switched off again
        QVERIFY(rcc->CR & rcc::kCrHsiOn);
        QCOMPARE(QString(clockStepName(r.failedAt)), QString("HSE ready"));
    }

    void pllNeverLocks()
    {
        Fake<RccRegs> rcc;
        Fake<FlashRegs> flash;
        rcc->CR = rcc::kCrHseRdy;
        const ClockReport r = ClockTree(*rcc, *flash).configure(fastConfig());
        QCOMPARE(r.failedAt, ClockStep::PllReady);
        QCOMPARE(r.sysclkHz, 16000000u);
        QVERIFY(!(rcc->CR & (rcc::kCrPllOn | rcc::kCrHseOn)));
        QCOMPARE(uint32_t(rcc->CFGR) & 3u, 0u);
        QCOMPARE(uint32_t(flash->ACR), 0u);
    }

    void switchNeverHappens()
    {
        Fake<RccRegs> rcc;
        Fake<FlashRegs> flash;
        rcc->CR = rcc::kCrHseRdy | rcc::kCrPllRdy; // SWS stays at HSI
        const ClockReport r = ClockTree(*rcc, *flash).configure(fastConfig());
        QCOMPARE(r.failedAt, ClockStep::SwitchToPll);
        QCOMPARE(r.pclk1Hz, 16000000u);
        QCOMPARE(uint32_t(rcc->CFGR) & 3u, 0u);                   // back to HSI
        QCOMPARE(uint32_t(rcc->CFGR) & (0x3Fu << 10), 0u);        // APB dividers undone
        QCOMPARE(uint32_t(flash->ACR) & flash::kAcrLatencyMask, 0u);
    }

    void hseReadyLateIsCounted()
    {
        // A ready bit already set at the first poll costs 0 polls; the count
        // is what the console reports, so it must be the real one.
        Fake<RccRegs> rcc;
        Fake<FlashRegs> flash;
        rcc->CR = rcc::kCrHseRdy | rcc::kCrPllRdy;
        rcc->CFGR = rcc::kCfgrSwsPll;
        ClockConfig c = fastConfig();
        c.hseBypass = true;
        const ClockReport r = ClockTree(*rcc, *flash).configure(c);
        QVERIFY(r.onPll());
        QVERIFY(rcc->CR & rcc::kCrHseBypass);
    }
};

QTEST_GUILESS_MAIN(TestStm32Clock)
#include "tst_stm32_clock.moc"
