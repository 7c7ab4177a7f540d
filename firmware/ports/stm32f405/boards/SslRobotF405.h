#pragma once
// Board: a four-wheel SSL robot main board with an STM32F405VG (LQFP100,
// 8 MHz crystal): four BLDC drivers (PWM + direction, Hall feedback),
// dribbler, kicker/chipper with a flyback charger, XBee on USART3 with DMA.
// Another STM32F4 board is another file like this one.
#include "firmware/ports/stm32f405/AdvancedTimerPwm.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/ClockTree.h"
#include "firmware/ports/stm32f405/ExtiHallCapture.h"
#include "firmware/ports/stm32f405/Registers.h"
#include "firmware/ports/stm32f405/StmAdc.h"
#include "firmware/ports/stm32f405/TimerKicker.h"

namespace ssl::fw::stm32::board {

constexpr const char* kName = "ssl-robot-f405";
constexpr bool kSimulatedDrive = false;
constexpr ClockConfig kClock{};

// control tick: TIM5 (32 bit), IRQ 50
constexpr uint32_t kTickTimer = addr::kTim5;
constexpr uint32_t kTickIrq = 50;
constexpr bool kTickTimer32Bit = true;
constexpr uint32_t kTickTimerApb1Bit = 3; // TIM5EN
constexpr uint32_t kTimerClockOverrideHz = 0;

// radio: USART3 on PB10/PB11 (AF7), IRQ 39, RX by DMA1 stream 1 channel 4
constexpr uint32_t kRadioUsart = addr::kUsart3;
constexpr uint32_t kRadioIrq = 39;
constexpr bool kRadioOnApb2 = false;
constexpr RxMode kRadioRxMode = RxMode::Dma;
constexpr DmaStream kRadioDma{1, 1, 4};
constexpr AfPin kRadioTx{{PortB, 10}, 7};
constexpr AfPin kRadioRx{{PortB, 11}, 7};

// console: USART2 TX on PA2 (AF7), debug header
constexpr uint32_t kConsoleUsart = addr::kUsart2;
constexpr AfPin kConsoleTx{{PortA, 2}, 7};

constexpr AdcConfig kAdc{3300, {10, 100000, 10000}, {11, 1000000, 10000}};

// kicker: TIM3 CH1 PB4 kick, CH2 PB5 chip (AF2); charger enable PD0
constexpr uint32_t kKickTimer = addr::kTim3;
constexpr KickerConfig kKicker{84000000, 1, 2, {{PortB, 4}, 2}, {{PortB, 5}, 2}, {PortD, 0}};

// PWM: TIM1 CH1..3 (PE9/PE8, PE11/PE10, PE13/PE12, AF1) wheels 0..2,
// TIM8 CH1 (PC6/PA7, AF3) wheel 3, TIM8 CH2 (PC7/PB0, AF3) dribbler;
// direction lines PD8..PD12. 20 kHz, 500 ns dead time.
constexpr PwmConfig kPwm{168000000,
                         20000,
                         500,
                         {{1, 1, {{PortE, 9}, 1}, {{PortE, 8}, 1}, {PortD, 8}},
                          {1, 2, {{PortE, 11}, 1}, {{PortE, 10}, 1}, {PortD, 9}},
                          {1, 3, {{PortE, 13}, 1}, {{PortE, 12}, 1}, {PortD, 10}},
                          {8, 1, {{PortC, 6}, 3}, {{PortA, 7}, 3}, {PortD, 11}}},
                         {8, 2, {{PortC, 7}, 3}, {{PortB, 0}, 3}, {PortD, 12}}};

// Hall lines (EXTI needs distinct pin numbers): PE0..PE7, PB12..PB15.
constexpr HallPinConfig kHall{{{{PortE, 0}, {PortE, 1}, {PortE, 2}},
                            {{PortE, 3}, {PortE, 4}, {PortE, 5}},
                            {{PortE, 6}, {PortE, 7}, {PortB, 12}},
                            {{PortB, 13}, {PortB, 14}, {PortB, 15}}},
                           84000000,
                           1000000};
// free-running 1 MHz capture counter: TIM4 (16 bit)
constexpr uint32_t kHallTimer = addr::kTim4;
constexpr uint32_t kWatchdogMs = 50;

} // namespace ssl::fw::stm32::board
