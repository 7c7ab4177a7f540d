#pragma once
// A transmit-only text console on a second USART (boot report, clock
// fallback, measured costs). Blocking with a bound per character; only
// the main loop prints.
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

class Console
{
public:
    explicit Console(UsartRegs& usart) : m_usart(usart) {}
    void init(uint32_t pclkHz, uint32_t baud);
    void put(char c);
    void print(const char* s);
    void printUint(uint32_t v);
    // "key=value " pairs
    void field(const char* key, uint32_t value)
    {
        print(key);
        put('=');
        printUint(value);
        put(' ');
    }

private:
    UsartRegs& m_usart;
};

} // namespace ssl::fw::stm32
