#include "firmware/ports/stm32f405/StmUsart.h"

namespace ssl::fw::stm32 {

static_assert((StmUsart::kRxCapacity & (StmUsart::kRxCapacity - 1)) == 0);
static_assert((StmUsart::kTxCapacity & (StmUsart::kTxCapacity - 1)) == 0);

void StmUsart::init(const UsartConfig& c)
{
    m_mode = (c.rxMode == RxMode::Dma && m_dma != nullptr) ? RxMode::Dma : RxMode::Interrupt;
    m_rxHead = 0;
    m_rxTail = 0;
    m_txHead = 0;
    m_txTail = 0;
    m_rxOverflows = 0;
    m_usart.CR1 = 0;
    m_usart.BRR = brrFor(c.pclkHz, c.baud);
    m_usart.CR2 = 0; // 1 stop bit
    if (m_mode == RxMode::Dma) {
        m_stream = &m_dma->S[c.dma.stream];
        m_stream->CR = 0;
        // clear the stream's old flags (LIFCR for streams 0..3, HIFCR for 4..7)
        Reg& ifcr = c.dma.stream < 4 ? m_dma->LIFCR : m_dma->HIFCR;
        ifcr = dma::kAllFlags << dma::kFlagShift[c.dma.stream & 3u];
        m_stream->PAR = uint32_t(reinterpret_cast<uintptr_t>(&m_usart.DR));
        m_stream->M0AR = uint32_t(reinterpret_cast<uintptr_t>(m_rx));
        m_stream->NDTR = kRxCapacity;
        m_stream->FCR = 0; // direct mode
        // peripheral -> memory, byte to byte, memory increment, circular
        m_stream->CR = (uint32_t(c.dma.channel) << dma::kCrChselShift) | dma::kCrPlHigh | dma::kCrMinc | dma::kCrCirc
                       | dma::kCrEn;
        m_usart.CR3 = usart::kCr3Dmar;
        m_usart.CR1 = usart::kCr1Ue | usart::kCr1Te | usart::kCr1Re;
    } else {
        m_usart.CR3 = 0;
        m_usart.CR1 = usart::kCr1Ue | usart::kCr1Te | usart::kCr1Re | usart::kCr1RxneIe;
        nvicEnable(m_nvic, c.irq, kIrqPriority);
    }
}

uint32_t StmUsart::onRxInterrupt()
{
    // DR holds one byte: one per interrupt. Reading SR then DR clears RXNE and
    // an overrun (ORE, a byte lost in hardware: counted).
    const uint32_t sr = m_usart.SR;
    if ((sr & (usart::kSrRxne | usart::kSrOre)) == 0) {
        return 0;
    }
    const uint8_t byte = uint8_t(m_usart.DR & 0xFFu);
    if ((sr & usart::kSrOre) != 0) {
        ++m_rxOverflows;
    }
    if ((sr & usart::kSrRxne) == 0) {
        return 0;
    }
    const uint32_t head = m_rxHead;
    if (head - m_rxTail < kRxCapacity) {
        m_rx[head & (kRxCapacity - 1)] = byte;
        m_rxHead = head + 1;
    } else {
        ++m_rxOverflows;
    }
    return 1;
}

uint32_t StmUsart::dmaWritePosition() const
{
    // NDTR counts down from kRxCapacity and reloads at 0 (circular mode).
    const uint32_t remaining = m_stream->NDTR & 0xFFFFu;
    return (kRxCapacity - remaining) & (kRxCapacity - 1);
}

size_t StmUsart::read(uint8_t* out, size_t max)
{
    size_t n = 0;
    if (m_mode == RxMode::Dma) {
        // Positions modulo the ring; the reader (every 2 ms tick, <= 24 bytes at
        // 115200 baud) must not fall a whole ring (44 ms) behind: the DMA
        // cannot tell, and the loop watchdog (50 ms) resets a stalled MCU first.
        const uint32_t head = dmaWritePosition();
        uint32_t tail = m_rxTail & (kRxCapacity - 1);
        while (n < max && tail != head) {
            out[n++] = m_rx[tail];
            tail = (tail + 1) & (kRxCapacity - 1);
        }
        m_rxTail = tail;
        return n;
    }
    uint32_t tail = m_rxTail;
    const uint32_t head = m_rxHead;
    while (n < max && tail != head) {
        out[n++] = m_rx[tail & (kRxCapacity - 1)];
        ++tail;
    }
    m_rxTail = tail;
    return n;
}

size_t StmUsart::write(const uint8_t* data, size_t length)
{
    uint32_t head = m_txHead;
    if (kTxCapacity - (head - m_txTail) < length) {
        return 0; // whole frames only
    }
    for (size_t i = 0; i < length; ++i) {
        m_tx[head & (kTxCapacity - 1)] = data[i];
        ++head;
    }
    m_txHead = head;
    return length;
}

void StmUsart::pumpTx()
{
    uint32_t tail = m_txTail;
    while (tail != m_txHead && (m_usart.SR & usart::kSrTxe) != 0) {
        m_usart.DR = m_tx[tail & (kTxCapacity - 1)];
        ++tail;
        m_txTail = tail;
    }
}

} // namespace ssl::fw::stm32
