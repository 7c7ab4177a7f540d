#pragma once
// Fixed-capacity single-threaded byte FIFO (no heap).
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

template <size_t Capacity>
class ByteFifo
{
public:
    size_t push(const uint8_t* data, size_t length)
    {
        size_t n = 0;
        while (n < length && m_count < Capacity) {
            m_data[(m_head + m_count) % Capacity] = data[n++];
            ++m_count;
        }
        m_dropped += length - n;
        return n;
    }
    size_t pop(uint8_t* out, size_t max)
    {
        size_t n = 0;
        while (n < max && m_count > 0) {
            out[n++] = m_data[m_head];
            m_head = (m_head + 1) % Capacity;
            --m_count;
        }
        return n;
    }
    size_t size() const { return m_count; }
    size_t dropped() const { return m_dropped; }
    void clear() { m_head = m_count = 0; }

private:
    uint8_t m_data[Capacity] = {};
    size_t m_head = 0;
    size_t m_count = 0;
    size_t m_dropped = 0;
};

} // namespace ssl::fw
