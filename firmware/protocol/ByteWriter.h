#pragma once
// Bounds-checked little-endian serialiser. Writing past the end sets the
// overflow flag instead of touching memory; check ok() once at the end.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

class ByteWriter
{
public:
    constexpr ByteWriter(uint8_t* buffer, size_t capacity)
        : m_buffer(buffer), m_capacity(capacity) {}

    constexpr void u8(uint8_t v)
    {
        if (m_size >= m_capacity) {
            m_overflow = true;
            return;
        }
        m_buffer[m_size++] = v;
    }
    constexpr void u16(uint16_t v)
    {
        u8(static_cast<uint8_t>(v & 0xFFu));
        u8(static_cast<uint8_t>(v >> 8));
    }
    constexpr void u32(uint32_t v)
    {
        u16(static_cast<uint16_t>(v & 0xFFFFu));
        u16(static_cast<uint16_t>(v >> 16));
    }
    constexpr void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
    constexpr void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
    // Big-endian, for the XBee API frame fields (addresses, length).
    constexpr void u16be(uint16_t v)
    {
        u8(static_cast<uint8_t>(v >> 8));
        u8(static_cast<uint8_t>(v & 0xFFu));
    }
    constexpr void u64be(uint64_t v)
    {
        for (int shift = 56; shift >= 0; shift -= 8) {
            u8(static_cast<uint8_t>((v >> shift) & 0xFFu));
        }
    }
    constexpr void bytes(const uint8_t* data, size_t length)
    {
        for (size_t i = 0; i < length; ++i) {
            u8(data[i]);
        }
    }

    constexpr size_t size() const { return m_size; }
    constexpr bool ok() const { return !m_overflow; }
    constexpr uint8_t* data() const { return m_buffer; }

private:
    uint8_t* m_buffer;
    size_t m_capacity;
    size_t m_size = 0;
    bool m_overflow = false;
};

} // namespace ssl::fw
