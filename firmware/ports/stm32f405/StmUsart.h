#pragma once
// hal::SerialPort on a USART (8N1). Receive into a ring buffer either by the
// RXNE interrupt (one interrupt per byte) or by a DMA stream in circular
// mode (no CPU per byte; the write position is the stream's NDTR). The board
// header selects which. Transmit: a ring drained into DR by the main loop
// (pumpTx()). All rings are single-producer/single-consumer.
#include "firmware/hal/SerialPort.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::stm32 {

struct UsartConfig
{
    uint32_t pclkHz = 16000000;
    uint32_t baud = 115200;
    uint32_t irq = 0;
    RxMode rxMode = RxMode::Interrupt;
    DmaStream dma; // only for RxMode::Dma
};

class StmUsart final : public hal::SerialPort
{
public:
    static constexpr size_t kRxCapacity = 512;  // power of two; 44 ms at 115200 baud
    static constexpr size_t kTxCapacity = 2048; // power of two
    static constexpr uint8_t kIrqPriority = 0x40;

    // dma may be null for RxMode::Interrupt.
    StmUsart(UsartRegs& usart, NvicRegs& nvic, DmaRegs* dma) : m_usart(usart), m_nvic(nvic), m_dma(dma) {}

    void init(const UsartConfig& config);
    // RXNE interrupt (RxMode::Interrupt); returns the bytes moved.
    uint32_t onRxInterrupt();
    void pumpTx();

    size_t read(uint8_t* out, size_t max) override;
    size_t write(const uint8_t* data, size_t length) override;

    uint32_t rxOverflows() const { return m_rxOverflows; }
    RxMode rxMode() const { return m_mode; }
    // The DMA target (tests play the DMA controller through it).
    uint8_t* rxRing() { return m_rx; }
    static uint32_t brrFor(uint32_t pclkHz, uint32_t baud) { return (pclkHz + baud / 2) / baud; } // OVER8 = 0

private:
    uint32_t dmaWritePosition() const;

    UsartRegs& m_usart;
    NvicRegs& m_nvic;
    DmaRegs* m_dma;
    DmaStreamRegs* m_stream = nullptr;
    RxMode m_mode = RxMode::Interrupt;
    // No initialisers below: the instance is static, zeroed with .bss.
    uint8_t m_rx[kRxCapacity];
    volatile uint32_t m_rxHead; // interrupt mode: written by the ISR
    volatile uint32_t m_rxTail; // written by read()
    uint8_t m_tx[kTxCapacity];
    volatile uint32_t m_txHead;
    volatile uint32_t m_txTail;
    uint32_t m_rxOverflows;
};

} // namespace ssl::fw::stm32
