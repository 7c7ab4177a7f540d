// Firmware image for STM32F405 boards. The board header (boards/*.h, chosen
// by SSL_FW_STM32_BOARD) says which timer, USART, DMA stream and pins are
// used; on a board without motors (QEMU) the simulated wheel plant of
// ports/host runs on-chip behind the same MotorPwm/HallCapture interfaces.
//
//   tick timer IRQ (2 ms): [plant advances 2 ms,] ADC service, controlTick()
//   radio USART RX IRQ   : one byte into the RX ring (RxMode::Interrupt)
//   EXTI IRQs            : Hall edges stamped (real drive)
//   main loop            : TX ring -> USART, watchdog, kicker charger,
//                          console report every second, WFI
#include "firmware/core/RobotFirmware.h"
#include "firmware/ports/stm32f405/AdvancedTimerPwm.h"
#include "firmware/ports/stm32f405/ClockTree.h"
#include "firmware/ports/stm32f405/Console.h"
#include "firmware/ports/stm32f405/CycleCounter.h"
#include "firmware/ports/stm32f405/ExtiHallCapture.h"
#include "firmware/ports/stm32f405/Gpio.h"
#include "firmware/ports/stm32f405/IrqTable.h"
#include "firmware/ports/stm32f405/Iwdg.h"
#include "firmware/ports/stm32f405/Registers.h"
#include "firmware/ports/stm32f405/StmAdc.h"
#include "firmware/ports/stm32f405/StmUsart.h"
#include "firmware/ports/stm32f405/TimerKicker.h"
#include "firmware/ports/stm32f405/TimerTick.h"

#ifndef SSL_FW_STM32_BOARD
#define SSL_FW_STM32_BOARD "firmware/ports/stm32f405/boards/Netduinoplus2Qemu.h"
#endif
#include SSL_FW_STM32_BOARD

#include "firmware/ports/host/SimulatedDrive.h"

#ifndef SSL_FW_ROBOT_ID
#define SSL_FW_ROBOT_ID 0
#endif
#ifndef SSL_FW_TEAM
#define SSL_FW_TEAM 0
#endif

namespace {

using namespace ssl::fw;
using namespace ssl::fw::stm32;

constexpr uint32_t kConsoleBaud = 115200;
constexpr uint32_t kReportEveryTicks = 500; // 1 s

#if defined(SSL_FW_SIMULATED_DRIVE)
WheelPlantParams plantParams()
{
    WheelPlantParams p;
    p.substepUs = 20; // as the mps2 image: 100 substeps per tick and wheel
    return p;
}
#endif

FirmwareConfig firmwareConfig()
{
    FirmwareConfig c;
    c.address.team = static_cast<TeamColor>(SSL_FW_TEAM);
    c.address.robotId = SSL_FW_ROBOT_ID;
    c.watchdogTimeoutMs = board::kWatchdogMs;
    return c;
}

DmaRegs& radioDma() { return periph<DmaRegs>(board::kRadioDma.controller == 2 ? addr::kDma2 : addr::kDma1); }

McuGpioBank g_gpio;
NvicRegs& g_nvic = periph<NvicRegs>(addr::kNvic);
RccRegs& g_rcc = periph<RccRegs>(addr::kRcc);
ClockReport g_clock;
CycleCounter g_cycles;
Console g_console(periph<UsartRegs>(board::kConsoleUsart));
StmUsart g_radio(periph<UsartRegs>(board::kRadioUsart), g_nvic, &radioDma());
TimerTick g_tick(periph<TimRegs>(board::kTickTimer), g_nvic, board::kTickIrq, 0, board::kTickTimer32Bit);
StmAdc g_adc(periph<AdcRegs>(addr::kAdc1), reg32(addr::kAdcCommonCcr));
Iwdg g_iwdg(periph<IwdgRegs>(addr::kIwdg), g_rcc);
TimerKicker g_kicker(periph<TimRegs>(board::kKickTimer), g_gpio);
#if defined(SSL_FW_SIMULATED_DRIVE)
SimulatedDrive g_drive(plantParams());
hal::MotorPwm& g_pwmHal = g_drive;
hal::HallCapture& g_hallHal = g_drive;
#else
AdvancedTimerPwm g_pwm(periph<TimRegs>(addr::kTim1), periph<TimRegs>(addr::kTim8), g_gpio);
ExtiHallCapture g_hall(periph<ExtiRegs>(addr::kExti), periph<SyscfgRegs>(addr::kSyscfg),
                       periph<TimRegs>(board::kHallTimer), g_gpio);
hal::MotorPwm& g_pwmHal = g_pwm;
hal::HallCapture& g_hallHal = g_hall;
#endif
RobotFirmware g_firmware(FirmwareHal{g_pwmHal, g_hallHal, g_radio, g_tick, g_iwdg, g_adc, g_kicker},
                         firmwareConfig());

// measured costs, in g_cycles units
CostStats g_plantCost; // plant + ADC service (plant only on the simulated drive)
CostStats g_tickCost;  // RobotFirmware::controlTick()
CostStats g_rxCost;    // one RX interrupt (one byte)
CostStats g_period;    // from one tick to the next
uint32_t g_lastTickAt;
volatile uint32_t g_ticks;

void onTick()
{
    if (!g_tick.acknowledge()) {
        return;
    }
    const uint32_t t0 = g_cycles.now();
    if (g_ticks != 0) {
        g_period.add(t0 - g_lastTickAt);
    }
    g_lastTickAt = t0;
#if defined(SSL_FW_SIMULATED_DRIVE)
    g_drive.advance(kControlPeriodUs);
#endif
    g_adc.service();
    const uint32_t t1 = g_cycles.now();
    g_firmware.controlTick();
    const uint32_t t2 = g_cycles.now();
    g_plantCost.add(t1 - t0);
    g_tickCost.add(t2 - t1);
    g_ticks = g_ticks + 1;
}

void onRadioRx()
{
    const uint32_t t0 = g_cycles.now();
    if (g_radio.onRxInterrupt() != 0) {
        g_rxCost.add(g_cycles.now() - t0);
    }
}

void enablePeripheralClocks()
{
    g_rcc.AHB1ENR = g_rcc.AHB1ENR | 0x1FFu /* GPIOA..I */ | rcc::kAhb1Dma1En | rcc::kAhb1Dma2En;
    g_rcc.APB1ENR = g_rcc.APB1ENR | 0xFu /* TIM2..5 */ | rcc::kApb1Usart2En | rcc::kApb1Usart3En;
    g_rcc.APB2ENR = g_rcc.APB2ENR | rcc::kApb2Tim1En | rcc::kApb2Tim8En | rcc::kApb2Usart1En | rcc::kApb2Usart6En
                    | rcc::kApb2Adc1En | rcc::kApb2SyscfgEn;
    (void)g_rcc.APB2ENR; // read back: the clock is on before the first access (errata 2.1.13)
}

void reportBoot()
{
    g_console.print("ssl-fw stm32f405 board=");
    g_console.print(board::kName);
    g_console.print("\r\nclock ");
    if (g_clock.onPll()) {
        g_console.print("source=PLL(HSE) ");
    } else {
        g_console.print("source=HSI fallback=timeout:");
        g_console.print(clockStepName(g_clock.failedAt));
        g_console.put(' ');
    }
    g_console.field("sysclk_hz", g_clock.sysclkHz);
    g_console.field("apb1_timer_hz", g_clock.apb1TimerHz);
    g_console.field("hse_polls", g_clock.hseReadyPolls);
    g_console.print("\r\nprofile unit=");
    g_console.print(g_cycles.usesDwt() ? "dwt_cycles" : "tim_counts");
    g_console.print(g_radio.rxMode() == RxMode::Dma ? " radio_rx=dma" : " radio_rx=interrupt");
    g_console.print(g_iwdg.causedLastReset() ? " reset=watchdog\r\n" : " reset=power\r\n");
}

void reportCosts()
{
    g_console.print("cost ");
    g_console.field("ticks", g_ticks);
    g_console.field("period_mean", g_period.mean());
    g_console.field("period_max", g_period.max);
    g_console.field("tick_max", g_tickCost.max);
    g_console.field("tick_mean", g_tickCost.mean());
    g_console.field("plant_max", g_plantCost.max);
    g_console.field("plant_mean", g_plantCost.mean());
    g_console.field("rx_bytes", g_rxCost.count);
    g_console.field("rx_max", g_rxCost.max);
    g_console.field("rx_mean", g_rxCost.mean());
    g_console.field("rx_overflows", g_radio.rxOverflows());
    g_console.field("adc_battery_raw", g_adc.rawBattery());
    g_console.field("adc_eoc_missing", g_adc.eocMissing());
    g_console.print("\r\n");
}

} // namespace

int main()
{
    g_iwdg.captureResetCause();
    g_clock = ClockTree(g_rcc, periph<FlashRegs>(addr::kFlash)).configure(board::kClock);
    enablePeripheralClocks();
    const uint32_t timerHz = board::kTimerClockOverrideHz != 0 ? board::kTimerClockOverrideHz : g_clock.apb1TimerHz;
    g_tick.setClockHz(timerHz);
    g_cycles.init(&periph<TimRegs>(board::kTickTimer).CNT);

    configureAlternate(g_gpio, board::kConsoleTx);
    g_console.init(g_clock.pclk1Hz, kConsoleBaud);
    reportBoot();

    configureAlternate(g_gpio, board::kRadioTx);
    configureAlternate(g_gpio, board::kRadioRx);
    UsartConfig radio;
    radio.pclkHz = board::kRadioOnApb2 ? g_clock.pclk2Hz : g_clock.pclk1Hz;
    radio.irq = board::kRadioIrq;
    radio.rxMode = board::kRadioRxMode;
    radio.dma = board::kRadioDma;
    g_radio.init(radio);
    attachIrq(board::kRadioIrq, onRadioRx);

    setMode(g_gpio.port(PortC), board::kAdc.battery.channel - 10u, gpio::kModeAnalog); // IN10.. = PC0..
    setMode(g_gpio.port(PortC), board::kAdc.kicker.channel - 10u, gpio::kModeAnalog);
    g_adc.init(board::kAdc);
    KickerConfig kicker = board::kKicker;
    kicker.timerClockHz = timerHz;
    g_kicker.init(kicker);

#if !defined(SSL_FW_SIMULATED_DRIVE)
    PwmConfig pwm = board::kPwm;
    pwm.timerClockHz = g_clock.apb2TimerHz;
    g_pwm.init(pwm);
    HallPinConfig hall = board::kHall;
    hall.captureTimerClockHz = g_clock.apb1TimerHz;
    g_hall.init(hall);
    for (uint32_t line = 0; line < 16; ++line) {
        if ((g_hall.lineMask() & (1u << line)) != 0) {
            attachIrq(extiIrqForLine(line), [] { g_hall.onExtiInterrupt(); });
            nvicEnable(g_nvic, extiIrqForLine(line), ExtiHallCapture::kIrqPriority);
        }
    }
#endif

    attachIrq(board::kTickIrq, onTick);
    g_firmware.start(); // motors off, watchdog and tick started
    uint32_t reportedAt = 0;
    for (;;) {
        g_radio.pumpTx();
        g_firmware.mainLoopService();
        g_kicker.service();
        const uint32_t ticks = g_ticks;
        if (ticks - reportedAt >= kReportEveryTicks) {
            reportedAt = ticks;
            reportCosts();
        }
        wfi();
    }
}
