#pragma once
// CRC-16/CCITT-FALSE (called CRC-16/IBM-3740 in the RevEng catalogue):
// width 16, poly 0x1021, init 0xFFFF, no reflection, xorout 0x0000,
// check value ("123456789") 0x29B1. Protects every radio message end to end,
// on top of the XBee's per-hop checksums.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

constexpr uint16_t kCrc16Init = 0xFFFFu;
constexpr uint16_t kCrc16Poly = 0x1021u;

// Bitwise form: 8 iterations per byte, no table (saves 512 B of flash, and
// a radio message is < 100 bytes, so speed does not matter).
constexpr uint16_t crc16CcittFalse(const uint8_t* data, size_t length,
                                        uint16_t crc = kCrc16Init)
{
    for (size_t i = 0; i < length; ++i) {
        crc = static_cast<uint16_t>(crc ^ static_cast<uint16_t>(data[i] << 8));
        for (int bit = 0; bit < 8; ++bit) {
            const bool msb = (crc & 0x8000u) != 0;
            crc = static_cast<uint16_t>(crc << 1);
            if (msb) {
                crc = static_cast<uint16_t>(crc ^ kCrc16Poly);
            }
        }
    }
    return crc;
}

} // namespace ssl::fw
