#pragma once
// The UART to the XBee module (API mode, 8N1). Both calls never block.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::hal {

class SerialPort
{
public:
    // Copies up to max received bytes to out; returns how many.
    virtual size_t read(uint8_t* out, size_t max) = 0;
    // Queues bytes for sending; returns how many were accepted (rest dropped).
    virtual size_t write(const uint8_t* data, size_t length) = 0;

protected:
    ~SerialPort() = default;
};

} // namespace ssl::fw::hal
