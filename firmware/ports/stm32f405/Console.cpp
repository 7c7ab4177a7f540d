#include "firmware/ports/stm32f405/Console.h"

namespace ssl::fw::stm32 {

void Console::init(uint32_t pclkHz, uint32_t baud)
{
    m_usart.CR1 = 0;
    m_usart.BRR = (pclkHz + baud / 2) / baud;
    m_usart.CR1 = usart::kCr1Ue | usart::kCr1Te;
}

void Console::put(char c)
{
    for (uint32_t i = 0; i < 100000 && (m_usart.SR & usart::kSrTxe) == 0; ++i) {
    }
    m_usart.DR = uint8_t(c);
}

void Console::print(const char* s)
{
    while (*s != '\0') {
        put(*s++);
    }
}

void Console::printUint(uint32_t v)
{
    char buf[11];
    int n = 0;
    do {
        buf[n++] = char('0' + v % 10u);
        v /= 10u;
    } while (v != 0);
    while (n > 0) {
        put(buf[--n]);
    }
}

} // namespace ssl::fw::stm32
