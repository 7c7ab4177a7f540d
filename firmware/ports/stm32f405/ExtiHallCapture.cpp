#include "firmware/ports/stm32f405/ExtiHallCapture.h"

namespace ssl::fw::stm32 {

void ExtiHallCapture::init(const HallPinConfig& config)
{
    m_config = config;
    m_lineMask = 0;
    for (size_t w = 0; w < kWheels; ++w) {
        const GpioPin lines[3] = {config.wheels[w].a, config.wheels[w].b, config.wheels[w].c};
        m_wheelMask[w] = 0;
        for (const GpioPin& p : lines) {
            GpioRegs& g = m_gpio.port(p.port);
            setMode(g, p.pin, gpio::kModeInput);
            setPull(g, p.pin, gpio::kPullUp); // open-collector Hall sensors
            Reg& cr = m_syscfg.EXTICR[p.pin >> 2];
            const uint32_t shift = 4u * (p.pin & 3u);
            cr = (cr & ~(0xFu << shift)) | (uint32_t(p.port) << shift);
            m_wheelMask[w] |= 1u << p.pin;
        }
        m_lineMask |= m_wheelMask[w];
        m_lastState[w] = hallState(w);
        m_head[w] = m_tail[w] = 0;
    }
    // free-running 16-bit capture counter at captureHz
    m_timer.CR1 = 0;
    m_timer.PSC = config.captureTimerClockHz / config.captureHz - 1u;
    m_timer.ARR = 0xFFFFu;
    m_timer.EGR = tim::kEgrUg;
    m_timer.CR1 = tim::kCr1Cen;
    // both edges, unmasked, old pending cleared
    m_exti.RTSR = m_exti.RTSR | m_lineMask;
    m_exti.FTSR = m_exti.FTSR | m_lineMask;
    m_exti.PR = m_lineMask;
    m_exti.IMR = m_exti.IMR | m_lineMask;
}

void ExtiHallCapture::onExtiInterrupt()
{
    const uint16_t stamp = captureNow(); // first: the edge was just now
    const uint32_t pending = m_exti.PR & m_lineMask;
    m_exti.PR = pending; // write 1 to clear
    for (size_t w = 0; w < kWheels; ++w) {
        if ((pending & m_wheelMask[w]) == 0) {
            continue;
        }
        const uint8_t state = hallState(w);
        if (state == m_lastState[w]) {
            continue; // a glitch shorter than the interrupt latency
        }
        m_lastState[w] = state;
        const uint32_t head = m_head[w];
        if (head - m_tail[w] >= kQueue) {
            ++m_overflows;
            continue;
        }
        m_queue[w][head & (kQueue - 1)] = hal::HallEdge{state, stamp};
        m_head[w] = head + 1;
    }
}

size_t ExtiHallCapture::drainEdges(size_t wheel, hal::HallEdge* out, size_t max)
{
    if (wheel >= kWheels) {
        return 0;
    }
    size_t n = 0;
    uint32_t tail = m_tail[wheel];
    const uint32_t head = m_head[wheel];
    while (n < max && tail != head) {
        out[n++] = m_queue[wheel][tail & (kQueue - 1)];
        ++tail;
    }
    m_tail[wheel] = tail;
    return n;
}

uint8_t ExtiHallCapture::hallState(size_t wheel) const
{
    if (wheel >= kWheels) {
        return 0;
    }
    const HallLines& l = m_config.wheels[wheel];
    GpioBank& bank = m_gpio;
    return uint8_t((read(bank, l.a) ? 1u : 0u) | (read(bank, l.b) ? 2u : 0u) | (read(bank, l.c) ? 4u : 0u));
}

} // namespace ssl::fw::stm32
