#pragma once
// hal::SerialPort on CMSDK APB UART0: received bytes are moved into a ring
// buffer by the RX interrupt; written bytes go into a ring buffer that the
// main loop drains into the TX register (pumpTx()). Both rings are
// single-producer/single-consumer, so no locking is needed.
#include "firmware/hal/SerialPort.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::mps2 {

class CmsdkUart final : public hal::SerialPort
{
public:
    static constexpr size_t kRxCapacity = 512;  // power of two
    static constexpr size_t kTxCapacity = 2048; // power of two
    static constexpr uint32_t kBaud = 115200;

    void init();
    void onRxInterrupt();
    // Main-loop safety net: drains a byte whose interrupt was missed.
    void pollRx();
    void pumpTx();

    size_t read(uint8_t* out, size_t max) override;
    size_t write(const uint8_t* data, size_t length) override;

    uint32_t rxOverflows() const { return m_rxOverflows; }

private:
    // No initialisers: the one instance is a static object, so it is zeroed
    // with .bss instead of taking 2.5 KiB of .data (flash) for zeros.
    uint8_t m_rx[kRxCapacity];
    volatile uint32_t m_rxHead; // written by the ISR
    volatile uint32_t m_rxTail; // written by read()
    uint8_t m_tx[kTxCapacity];
    volatile uint32_t m_txHead; // written by write()
    volatile uint32_t m_txTail; // written by pumpTx()
    uint32_t m_rxOverflows;
};

} // namespace ssl::fw::mps2
