#pragma once
// STM32F405 register map (RM0090 rev 19), own definitions, no vendor
// library. Every peripheral is a struct laid out like its register block;
// drivers take a reference to one, so host tests point them at a block in
// RAM (tests/firmware/stm32/) and the image at the real address (Board.h).
// Only this folder touches registers.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::stm32 {

using Reg = volatile uint32_t;

struct RccRegs
{
    Reg CR;         // 0x00
    Reg PLLCFGR;    // 0x04
    Reg CFGR;       // 0x08
    Reg CIR;        // 0x0C
    Reg AHB1RSTR;   // 0x10
    Reg AHB2RSTR;   // 0x14
    Reg AHB3RSTR;   // 0x18
    Reg reserved0;  // 0x1C
    Reg APB1RSTR;   // 0x20
    Reg APB2RSTR;   // 0x24
    Reg reserved1[2];
    Reg AHB1ENR;    // 0x30
    Reg AHB2ENR;    // 0x34
    Reg AHB3ENR;    // 0x38
    Reg reserved2;
    Reg APB1ENR;    // 0x40
    Reg APB2ENR;    // 0x44
    Reg reserved3[2];
    Reg AHB1LPENR;  // 0x50
    Reg AHB2LPENR;  // 0x54
    Reg AHB3LPENR;  // 0x58
    Reg reserved4;
    Reg APB1LPENR;  // 0x60
    Reg APB2LPENR;  // 0x64
    Reg reserved5[2];
    Reg BDCR;       // 0x70
    Reg CSR;        // 0x74
};
static_assert(offsetof(RccRegs, CSR) == 0x74);

namespace rcc {
constexpr uint32_t kCrHsiOn = 1u << 0;
constexpr uint32_t kCrHsiRdy = 1u << 1;
constexpr uint32_t kCrHseOn = 1u << 16;
constexpr uint32_t kCrHseRdy = 1u << 17;
constexpr uint32_t kCrHseBypass = 1u << 18;
constexpr uint32_t kCrPllOn = 1u << 24;
constexpr uint32_t kCrPllRdy = 1u << 25;
constexpr uint32_t kPllcfgrSrcHse = 1u << 22;
constexpr uint32_t kCfgrSwMask = 3u << 0;
constexpr uint32_t kCfgrSwHsi = 0u;
constexpr uint32_t kCfgrSwPll = 2u;
constexpr uint32_t kCfgrSwsMask = 3u << 2;
constexpr uint32_t kCfgrSwsPll = 2u << 2;
constexpr uint32_t kCfgrHpreMask = 0xFu << 4;
constexpr uint32_t kCfgrPpre1Mask = 7u << 10;
constexpr uint32_t kCfgrPpre1Div4 = 5u << 10;
constexpr uint32_t kCfgrPpre2Mask = 7u << 13;
constexpr uint32_t kCfgrPpre2Div2 = 4u << 13;
constexpr uint32_t kCsrRmvf = 1u << 24;
constexpr uint32_t kCsrIwdgRstf = 1u << 29;
// AHB1ENR
constexpr uint32_t kAhb1GpioEn(uint32_t port) { return 1u << port; }
constexpr uint32_t kAhb1Dma1En = 1u << 21;
constexpr uint32_t kAhb1Dma2En = 1u << 22;
// APB1ENR
constexpr uint32_t kApb1Tim2En = 1u << 0; // TIM2..TIM5: bits 0..3
constexpr uint32_t kApb1Usart2En = 1u << 17;
constexpr uint32_t kApb1Usart3En = 1u << 18;
// APB2ENR
constexpr uint32_t kApb2Tim1En = 1u << 0;
constexpr uint32_t kApb2Tim8En = 1u << 1;
constexpr uint32_t kApb2Usart1En = 1u << 4;
constexpr uint32_t kApb2Usart6En = 1u << 5;
constexpr uint32_t kApb2Adc1En = 1u << 8;
constexpr uint32_t kApb2SyscfgEn = 1u << 14;
} // namespace rcc

struct FlashRegs
{
    Reg ACR; // 0x00
    Reg KEYR;
    Reg OPTKEYR;
    Reg SR;
    Reg CR;
    Reg OPTCR;
};
namespace flash {
constexpr uint32_t kAcrLatencyMask = 7u;
constexpr uint32_t kAcrPrefetch = 1u << 8;
constexpr uint32_t kAcrICache = 1u << 9;
constexpr uint32_t kAcrDCache = 1u << 10;
} // namespace flash

struct GpioRegs
{
    Reg MODER;   // 0x00
    Reg OTYPER;  // 0x04
    Reg OSPEEDR; // 0x08
    Reg PUPDR;   // 0x0C
    Reg IDR;     // 0x10
    Reg ODR;     // 0x14
    Reg BSRR;    // 0x18
    Reg LCKR;    // 0x1C
    Reg AFR[2];  // 0x20, 0x24
};
static_assert(offsetof(GpioRegs, AFR) == 0x20);
namespace gpio {
constexpr uint32_t kModeInput = 0u;
constexpr uint32_t kModeOutput = 1u;
constexpr uint32_t kModeAlternate = 2u;
constexpr uint32_t kModeAnalog = 3u;
constexpr uint32_t kPullDown = 2u;
constexpr uint32_t kPullUp = 1u;
constexpr uint32_t kSpeedHigh = 2u;
} // namespace gpio

// TIM1..TIM5, TIM8 (a superset: RCR and BDTR exist only on TIM1/TIM8).
struct TimRegs
{
    Reg CR1;   // 0x00
    Reg CR2;   // 0x04
    Reg SMCR;  // 0x08
    Reg DIER;  // 0x0C
    Reg SR;    // 0x10
    Reg EGR;   // 0x14
    Reg CCMR1; // 0x18
    Reg CCMR2; // 0x1C
    Reg CCER;  // 0x20
    Reg CNT;   // 0x24
    Reg PSC;   // 0x28
    Reg ARR;   // 0x2C
    Reg RCR;   // 0x30
    Reg CCR[4]; // 0x34..0x40
    Reg BDTR;  // 0x44
    Reg DCR;   // 0x48
    Reg DMAR;  // 0x4C
    Reg OR;    // 0x50
};
static_assert(offsetof(TimRegs, BDTR) == 0x44);
namespace tim {
constexpr uint32_t kCr1Cen = 1u << 0;
constexpr uint32_t kCr1Opm = 1u << 3;
constexpr uint32_t kCr1CmsCenter1 = 1u << 5;
constexpr uint32_t kCr1Arpe = 1u << 7;
constexpr uint32_t kDierUie = 1u << 0;
constexpr uint32_t kSrUif = 1u << 0;
constexpr uint32_t kEgrUg = 1u << 0;
// CCMRx: one byte per channel (1/3 low byte, 2/4 high byte)
constexpr uint32_t kOcPreload = 1u << 3;
constexpr uint32_t kOcModeForcedInactive = 4u << 4;
constexpr uint32_t kOcModePwm1 = 6u << 4;
constexpr uint32_t kOcModePwm2 = 7u << 4;
constexpr uint32_t kOcByteMask = 0xFFu;
// CCER: four bits per channel
constexpr uint32_t kCcerCcE(uint32_t ch) { return 1u << (4u * (ch - 1u)); }
constexpr uint32_t kCcerCcNE(uint32_t ch) { return 1u << (4u * (ch - 1u) + 2u); }
constexpr uint32_t kBdtrMoe = 1u << 15;
constexpr uint32_t kBdtrOssr = 1u << 11;
constexpr uint32_t kBdtrOssi = 1u << 10;
constexpr uint32_t kBdtrDtgMask = 0xFFu;
} // namespace tim

struct UsartRegs
{
    Reg SR;   // 0x00
    Reg DR;   // 0x04
    Reg BRR;  // 0x08
    Reg CR1;  // 0x0C
    Reg CR2;  // 0x10
    Reg CR3;  // 0x14
    Reg GTPR; // 0x18
};
namespace usart {
constexpr uint32_t kSrOre = 1u << 3;
constexpr uint32_t kSrRxne = 1u << 5;
constexpr uint32_t kSrTxe = 1u << 7;
constexpr uint32_t kCr1Re = 1u << 2;
constexpr uint32_t kCr1Te = 1u << 3;
constexpr uint32_t kCr1RxneIe = 1u << 5;
constexpr uint32_t kCr1Ue = 1u << 13;
constexpr uint32_t kCr3Dmar = 1u << 6;
} // namespace usart

struct AdcRegs
{
    Reg SR;      // 0x00
    Reg CR1;     // 0x04
    Reg CR2;     // 0x08
    Reg SMPR1;   // 0x0C
    Reg SMPR2;   // 0x10
    Reg JOFR[4]; // 0x14
    Reg HTR;     // 0x24
    Reg LTR;     // 0x28
    Reg SQR1;    // 0x2C
    Reg SQR2;    // 0x30
    Reg SQR3;    // 0x34
    Reg JSQR;    // 0x38
    Reg JDR[4];  // 0x3C
    Reg DR;      // 0x4C
};
static_assert(offsetof(AdcRegs, DR) == 0x4C);
namespace adc {
constexpr uint32_t kSrEoc = 1u << 1;
constexpr uint32_t kCr2Adon = 1u << 0;
constexpr uint32_t kCr2Swstart = 1u << 30;
constexpr uint32_t kCcrAdcpreDiv4 = 1u << 16; // in ADC common CCR (base + 0x304)
constexpr uint32_t kSmp84Cycles = 4u;
} // namespace adc

struct DmaStreamRegs
{
    Reg CR;   // 0x00
    Reg NDTR; // 0x04
    Reg PAR;  // 0x08
    Reg M0AR; // 0x0C
    Reg M1AR; // 0x10
    Reg FCR;  // 0x14
};
struct DmaRegs
{
    Reg LISR;  // 0x00
    Reg HISR;  // 0x04
    Reg LIFCR; // 0x08
    Reg HIFCR; // 0x0C
    DmaStreamRegs S[8]; // 0x10 + 0x18 n
};
static_assert(offsetof(DmaRegs, S[1]) == 0x28);
namespace dma {
constexpr uint32_t kCrEn = 1u << 0;
constexpr uint32_t kCrCirc = 1u << 8;
constexpr uint32_t kCrMinc = 1u << 10;
constexpr uint32_t kCrPlHigh = 2u << 16;
constexpr uint32_t kCrChselShift = 25;
// The six flags of stream n in LIFCR/HIFCR: bit offsets 0, 6, 16, 22.
constexpr uint32_t kFlagShift[4] = {0, 6, 16, 22};
constexpr uint32_t kAllFlags = 0x3Du;
} // namespace dma

struct IwdgRegs
{
    Reg KR;  // 0x00
    Reg PR;  // 0x04
    Reg RLR; // 0x08
    Reg SR;  // 0x0C
};
namespace iwdg {
constexpr uint32_t kKeyUnlock = 0x5555u;
constexpr uint32_t kKeyRefresh = 0xAAAAu;
constexpr uint32_t kKeyStart = 0xCCCCu;
constexpr uint32_t kLsiHz = 32000; // 17..47 kHz over temperature and parts (datasheet)
} // namespace iwdg

struct ExtiRegs
{
    Reg IMR;   // 0x00
    Reg EMR;   // 0x04
    Reg RTSR;  // 0x08
    Reg FTSR;  // 0x0C
    Reg SWIER; // 0x10
    Reg PR;    // 0x14 (write 1 to clear)
};
struct SyscfgRegs
{
    Reg MEMRMP;    // 0x00
    Reg PMC;       // 0x04
    Reg EXTICR[4]; // 0x08..0x14
    Reg reserved[2];
    Reg CMPCR;     // 0x20
};

// Cortex-M4 core
struct NvicRegs
{
    Reg ISER[8];   // 0xE000E100
    Reg r0[24];
    Reg ICER[8];   // 0xE000E180
    Reg r1[24];
    Reg ISPR[8];   // 0xE000E200
    Reg r2[24];
    Reg ICPR[8];   // 0xE000E280
    Reg r3[24];
    Reg IABR[8];   // 0xE000E300
    Reg r4[56];
    volatile uint8_t IP[240]; // 0xE000E400
};
static_assert(offsetof(NvicRegs, IP) == 0x300);

inline void nvicEnable(NvicRegs& nvic, uint32_t irq, uint8_t priority)
{
    nvic.IP[irq] = priority;
    nvic.ISER[irq >> 5] = 1u << (irq & 31u);
}

// Base addresses (RM0090 table 1)
namespace addr {
constexpr uint32_t kTim2 = 0x40000000u;
constexpr uint32_t kTim3 = 0x40000400u;
constexpr uint32_t kTim4 = 0x40000800u;
constexpr uint32_t kTim5 = 0x40000C00u;
constexpr uint32_t kIwdg = 0x40003000u;
constexpr uint32_t kUsart2 = 0x40004400u;
constexpr uint32_t kUsart3 = 0x40004800u;
constexpr uint32_t kTim1 = 0x40010000u;
constexpr uint32_t kTim8 = 0x40010400u;
constexpr uint32_t kUsart1 = 0x40011000u;
constexpr uint32_t kUsart6 = 0x40011400u;
constexpr uint32_t kAdc1 = 0x40012000u;
constexpr uint32_t kAdcCommonCcr = 0x40012304u;
constexpr uint32_t kSyscfg = 0x40013800u;
constexpr uint32_t kExti = 0x40013C00u;
constexpr uint32_t kGpioA = 0x40020000u; // port n at + 0x400 n
constexpr uint32_t kRcc = 0x40023800u;
constexpr uint32_t kFlash = 0x40023C00u;
constexpr uint32_t kDma1 = 0x40026000u;
constexpr uint32_t kDma2 = 0x40026400u;
constexpr uint32_t kNvic = 0xE000E100u;
constexpr uint32_t kScbIcsr = 0xE000ED04u;
constexpr uint32_t kScbAircr = 0xE000ED0Cu;
constexpr uint32_t kScbCpacr = 0xE000ED88u;
constexpr uint32_t kDemcr = 0xE000EDFCu;
constexpr uint32_t kDwtCtrl = 0xE0001000u;
constexpr uint32_t kDwtCyccnt = 0xE0001004u;
} // namespace addr

template <class T>
inline T& periph(uint32_t address)
{
    return *reinterpret_cast<T*>(static_cast<uintptr_t>(address));
}
inline Reg& reg32(uint32_t address) { return *reinterpret_cast<Reg*>(static_cast<uintptr_t>(address)); }

constexpr uint32_t kAircrVectKey = 0x05FAu << 16;
constexpr uint32_t kAircrSysResetReq = 1u << 2;
constexpr uint32_t kCpacrCp10Cp11Full = 0xFu << 20;
constexpr uint32_t kDemcrTrcena = 1u << 24;
constexpr uint32_t kDwtCtrlCyccntEna = 1u << 0;
constexpr uint32_t kDwtCtrlNoCyccnt = 1u << 25;

#if defined(__arm__)
inline void dsb() { __asm volatile("dsb 0xF" ::: "memory"); }
inline void isb() { __asm volatile("isb 0xF" ::: "memory"); }
inline void wfi() { __asm volatile("wfi"); }
inline void disableIrq() { __asm volatile("cpsid i" ::: "memory"); }
inline void enableIrq() { __asm volatile("cpsie i" ::: "memory"); }
#else // host tests: no core, no interrupts
inline void dsb() {}
inline void isb() {}
inline void wfi() {}
inline void disableIrq() {}
inline void enableIrq() {}
#endif

} // namespace ssl::fw::stm32
