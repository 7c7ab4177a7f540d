// Firmware image for the MPS2 AN386 board as QEMU emulates it
// (qemu-system-arm -M mps2-an386). UART0 is the XBee radio link. The board
// has no motors, so the simulated wheel plant of ports/host runs on-chip
// behind the very same MotorPwm/HallCapture interfaces a motor board has.
//
//   SysTick (2 ms)  : plant advances 2 ms, then RobotFirmware::controlTick()
//   UART0 RX IRQ    : bytes into the RX ring
//   main loop       : drain the TX ring into UART0 (and any RX byte whose
//                     interrupt was missed), refresh the watchdog, WFI
#include "firmware/core/RobotFirmware.h"
#include "firmware/ports/host/SimulatedDrive.h"
#include "firmware/ports/host/SimulatedPower.h"
#include "firmware/ports/mps2-an386/CmsdkUart.h"
#include "firmware/ports/mps2-an386/CmsdkWatchdog.h"
#include "firmware/ports/mps2-an386/Registers.h"
#include "firmware/ports/mps2-an386/SysTickSource.h"

#ifndef SSL_FW_ROBOT_ID
#define SSL_FW_ROBOT_ID 0
#endif
#ifndef SSL_FW_TEAM
#define SSL_FW_TEAM 0
#endif

namespace {

using namespace ssl::fw;

// QEMU is not real time: a host hiccup can stall the emulated CPU while the
// watchdog's clock keeps running, so this image uses a longer timeout than
// the 50 ms a real robot uses.
constexpr uint32_t kEmulatorWatchdogMs = 250;

WheelPlantParams plantParams()
{
    WheelPlantParams p;
    p.substepUs = 20; // 100 substeps per tick and wheel keeps the ISR short
    return p;
}

FirmwareConfig firmwareConfig()
{
    FirmwareConfig c;
    c.address.team = static_cast<TeamColor>(SSL_FW_TEAM);
    c.address.robotId = SSL_FW_ROBOT_ID;
    c.watchdogTimeoutMs = kEmulatorWatchdogMs;
    return c;
}

mps2::CmsdkUart g_uart;
mps2::CmsdkWatchdog g_watchdog;
mps2::SysTickSource g_tick;
SimulatedDrive g_drive(plantParams());
SimulatedPower g_power;
RobotFirmware g_firmware(FirmwareHal{g_drive, g_drive, g_uart, g_tick, g_watchdog, g_power, g_power},
                         firmwareConfig());

} // namespace

extern "C" void SysTick_Handler()
{
    g_drive.advance(kControlPeriodUs);
    g_power.advance(kControlPeriodUs);
    g_firmware.controlTick();
}

extern "C" void Uart0Rx_Handler() { g_uart.onRxInterrupt(); }

int main()
{
    g_watchdog.captureResetCause();
    g_uart.init();
    g_firmware.start();
    for (;;) {
        g_uart.pollRx();
        g_uart.pumpTx();
        g_firmware.mainLoopService();
        mps2::wfi();
    }
}
