#pragma once
// Board: Netduino Plus 2 (STM32F405RG, 8 MHz crystal) as QEMU 7.2 emulates it
// (qemu-system-arm -M netduinoplus2). No motors: the image runs the
// simulated wheel plant of ports/host behind MotorPwm/HallCapture.
// QEMU's -serial #1 is USART1 (radio), #2 is USART2 (console).
#include "firmware/ports/stm32f405/AdvancedTimerPwm.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/ClockTree.h"
#include "firmware/ports/stm32f405/ExtiHallCapture.h"
#include "firmware/ports/stm32f405/Registers.h"
#include "firmware/ports/stm32f405/StmAdc.h"
#include "firmware/ports/stm32f405/TimerKicker.h"

namespace ssl::fw::stm32::board {

constexpr const char* kName = "netduinoplus2-qemu";
constexpr bool kSimulatedDrive = true;
constexpr ClockConfig kClock{}; // 8 MHz crystal -> 168 MHz

// control tick: TIM2 (32 bit), IRQ 28
constexpr uint32_t kTickTimer = addr::kTim2;
constexpr uint32_t kTickIrq = 28;
constexpr bool kTickTimer32Bit = true;
constexpr uint32_t kTickTimerApb1Bit = 0; // TIM2EN
// QEMU's timer model counts at a fixed 1 GHz whatever RCC says
// (hw/timer/stm32f2xx_timer.c); 0 = use the clock tree's APB1 timer clock.
constexpr uint32_t kTimerClockOverrideHz = 1000000000;

// radio: USART1 on PA9/PA10 (AF7), IRQ 37; QEMU has no DMA model
constexpr uint32_t kRadioUsart = addr::kUsart1;
constexpr uint32_t kRadioIrq = 37;
constexpr bool kRadioOnApb2 = true;
constexpr RxMode kRadioRxMode = RxMode::Interrupt;
constexpr DmaStream kRadioDma{2, 2, 4}; // USART1_RX: DMA2 stream 2 channel 4
constexpr AfPin kRadioTx{{PortA, 9}, 7};
constexpr AfPin kRadioRx{{PortA, 10}, 7};

// console: USART2 TX on PA2 (AF7)
constexpr uint32_t kConsoleUsart = addr::kUsart2;
constexpr AfPin kConsoleTx{{PortA, 2}, 7};

// battery on PC0 (ADC123_IN10), 100k/10k; kicker on PC1 (IN11), 1M/10k
constexpr AdcConfig kAdc{3300, {10, 100000, 10000}, {11, 1000000, 10000}};

// kicker: TIM3 CH1 (PB4) kick, CH2 (PB5) chip, AF2; charger enable PB0
constexpr uint32_t kKickTimer = addr::kTim3;
constexpr KickerConfig kKicker{84000000, 1, 2, {{PortB, 4}, 2}, {{PortB, 5}, 2}, {PortB, 0}};

// unused here (simulated drive), kept so the same main() compiles
constexpr uint32_t kHallTimer = addr::kTim4;
constexpr PwmConfig kPwm{};
constexpr HallPinConfig kHall{};
constexpr uint32_t kEmulatorWatchdogMs = 250; // QEMU can stall; no IWDG model anyway
constexpr uint32_t kWatchdogMs = kEmulatorWatchdogMs;

} // namespace ssl::fw::stm32::board
