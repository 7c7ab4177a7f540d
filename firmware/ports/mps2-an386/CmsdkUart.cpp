#include "firmware/ports/mps2-an386/CmsdkUart.h"

#include "firmware/ports/mps2-an386/Registers.h"

namespace ssl::fw::mps2 {

static_assert((CmsdkUart::kRxCapacity & (CmsdkUart::kRxCapacity - 1)) == 0);
static_assert((CmsdkUart::kTxCapacity & (CmsdkUart::kTxCapacity - 1)) == 0);

void CmsdkUart::init()
{
    uartBaudDiv() = kSystemClockHz / kBaud; // 217: 115200 baud (QEMU needs >= 16)
    uartCtrl() = kUartCtrlTxEnable | kUartCtrlRxEnable | kUartCtrlRxIntEnable;
    nvicIpr(kUart0RxIrq) = 0x40; // above SysTick (0x80): bytes are never held up by the control tick
    nvicIser0() = 1u << kUart0RxIrq;
}

void CmsdkUart::onRxInterrupt()
{
    // Clear first, then drain: a byte that lands after the last RXFULL check
    // sets the flag again and re-raises the interrupt. (Clearing after the
    // loop can swallow that byte's interrupt; with a one-byte RX register the
    // link then stalls for good.)
    uartIntStatus() = kUartIntRx;
    while ((uartState() & kUartStateRxFull) != 0) {
        const uint8_t byte = static_cast<uint8_t>(uartData() & 0xFFu);
        const uint32_t head = m_rxHead;
        if (head - m_rxTail < kRxCapacity) {
            m_rx[head & (kRxCapacity - 1)] = byte;
            m_rxHead = head + 1;
        } else {
            ++m_rxOverflows;
        }
    }
}

void CmsdkUart::pollRx()
{
    disableIrq();
    if ((uartState() & kUartStateRxFull) != 0) {
        onRxInterrupt();
    }
    enableIrq();
}

size_t CmsdkUart::read(uint8_t* out, size_t max)
{
    size_t n = 0;
    uint32_t tail = m_rxTail;
    const uint32_t head = m_rxHead;
    while (n < max && tail != head) {
        out[n++] = m_rx[tail & (kRxCapacity - 1)];
        ++tail;
    }
    m_rxTail = tail;
    return n;
}

size_t CmsdkUart::write(const uint8_t* data, size_t length)
{
    uint32_t head = m_txHead;
    if (kTxCapacity - (head - m_txTail) < length) {
        return 0; // whole frames only: a partial frame would only be garbage
    }
    for (size_t i = 0; i < length; ++i) {
        m_tx[head & (kTxCapacity - 1)] = data[i];
        ++head;
    }
    m_txHead = head;
    return length;
}

void CmsdkUart::pumpTx()
{
    uint32_t tail = m_txTail;
    while (tail != m_txHead && (uartState() & kUartStateTxFull) == 0) {
        uartData() = m_tx[tail & (kTxCapacity - 1)];
        ++tail;
        m_txTail = tail;
    }
}

} // namespace ssl::fw::mps2
