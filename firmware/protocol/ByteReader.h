#pragma once
// Bounds-checked little-endian parser. Reading past the end yields 0 and sets
// the underflow flag; it never reads outside [data, data + length).
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

class ByteReader
{
public:
    constexpr ByteReader(const uint8_t* data, size_t length)
        : m_data(data), m_length(length) {}

    constexpr uint8_t u8()
    {
        if (m_pos >= m_length) {
            m_underflow = true;
            return 0;
        }
        return m_data[m_pos++];
    }
    constexpr uint16_t u16()
    {
        const uint16_t lo = u8();
        const uint16_t hi = u8();
        return static_cast<uint16_t>(lo | (hi << 8));
    }
    constexpr uint32_t u32()
    {
        const uint32_t lo = u16();
        const uint32_t hi = u16();
        return lo | (hi << 16);
    }
    constexpr int16_t i16() { return static_cast<int16_t>(u16()); }
    constexpr int32_t i32() { return static_cast<int32_t>(u32()); }
    constexpr uint16_t u16be()
    {
        const uint16_t hi = u8();
        const uint16_t lo = u8();
        return static_cast<uint16_t>((hi << 8) | lo);
    }
    constexpr uint64_t u64be()
    {
        uint64_t v = 0;
        for (int i = 0; i < 8; ++i) {
            v = (v << 8) | u8();
        }
        return v;
    }

    constexpr size_t position() const { return m_pos; }
    constexpr size_t remaining() const { return m_underflow ? 0 : m_length - m_pos; }
    constexpr const uint8_t* cursor() const { return m_data + m_pos; }
    constexpr bool ok() const { return !m_underflow; }

private:
    const uint8_t* m_data;
    size_t m_length;
    size_t m_pos = 0;
    bool m_underflow = false;
};

} // namespace ssl::fw
