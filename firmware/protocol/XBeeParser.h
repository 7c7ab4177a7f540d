#pragma once
// Byte-at-a-time XBee API frame parser (API mode 1).
//
// - Bytes before a 0x7E are skipped and counted (discardedBytes).
// - A length of 0 or above kXBeeMaxFrameData is rejected at the second
//   length byte, so no length from the wire ever sizes a copy.
// - On any error (bad length, bad checksum, or abortFrame() after an
//   inter-byte timeout) the parser drops only the failed delimiter and
//   rescans the bytes it had buffered: a real frame that a stray 0x7E in
//   garbage had swallowed is still found.
// - The buffer holds at most one maximal frame; every index is checked
//   against it, so the parser never reads or writes past it.
//
// Frames are delivered to a handler with a pointer to the frame data (type
// byte first, checksum excluded), valid only during the call. The handler
// must not feed the same parser from inside the callback.
#include "firmware/protocol/XBeeFrame.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

enum class XBeeParseError : uint8_t {
    LengthOutOfRange, // length field 0 or > kXBeeMaxFrameData
    BadChecksum,
    Truncated,        // abortFrame(): the link went idle mid-frame
};

class XBeeFrameHandler
{
public:
    virtual void onFrame(const uint8_t* frameData, size_t length) = 0;
    virtual void onError(XBeeParseError /*error*/) {}

protected:
    ~XBeeFrameHandler() = default;
};

class XBeeParser
{
public:
    static constexpr size_t kCapacity = kXBeeMaxFrameData + kXBeeFrameOverhead;

    void feed(uint8_t byte, XBeeFrameHandler& handler)
    {
        // Invariant (see process()): with a frame open, m_size < kCapacity.
        if (m_size >= kCapacity) {
            fail(XBeeParseError::LengthOutOfRange, handler); // unreachable; keeps memory safe
        }
        m_buffer[m_size++] = byte;
        process(handler);
    }

    void feed(const uint8_t* data, size_t length, XBeeFrameHandler& handler)
    {
        for (size_t i = 0; i < length; ++i) {
            feed(data[i], handler);
        }
    }

    // Gives up on the frame in progress (call it when the UART was idle for
    // longer than a frame takes) and rescans what was buffered.
    void abortFrame(XBeeFrameHandler& handler)
    {
        if (m_size > 0) {
            fail(XBeeParseError::Truncated, handler);
            process(handler);
        }
    }

    // Aborts until nothing is buffered (bounded: each abort drops >= 1 byte).
    void flush(XBeeFrameHandler& handler)
    {
        while (m_size > 0) {
            abortFrame(handler);
        }
    }

    bool idle() const { return m_size == 0; }
    size_t buffered() const { return m_size; }

    uint32_t framesOk() const { return m_framesOk; }
    uint32_t lengthErrors() const { return m_lengthErrors; }
    uint32_t checksumErrors() const { return m_checksumErrors; }
    uint32_t truncatedFrames() const { return m_truncated; }
    uint32_t discardedBytes() const { return m_discarded; }
    uint32_t frameErrors() const { return m_lengthErrors + m_checksumErrors + m_truncated; }

private:
    static constexpr size_t kHeader = 3; // delimiter + length

    size_t declaredLength() const
    {
        return (static_cast<size_t>(m_buffer[1]) << 8) | m_buffer[2];
    }

    void process(XBeeFrameHandler& handler)
    {
        while (m_scanned < m_size) {
            if (m_scanned == 0) {
                if (m_buffer[0] != kXBeeStartDelimiter) {
                    ++m_discarded;
                    drop(1);
                    continue;
                }
                m_scanned = 1;
                continue;
            }
            ++m_scanned;
            if (m_scanned < kHeader) {
                continue;
            }
            const size_t length = declaredLength();
            if (length == 0 || length > kXBeeMaxFrameData) {
                fail(XBeeParseError::LengthOutOfRange, handler);
                continue;
            }
            if (m_scanned < kHeader + length + 1) {
                continue;
            }
            uint8_t sum = 0;
            for (size_t i = kHeader; i < kHeader + length + 1; ++i) {
                sum = static_cast<uint8_t>(sum + m_buffer[i]);
            }
            if (sum != 0xFFu) {
                fail(XBeeParseError::BadChecksum, handler);
                continue;
            }
            ++m_framesOk;
            handler.onFrame(m_buffer + kHeader, length);
            drop(kHeader + length + 1);
        }
    }

    void fail(XBeeParseError error, XBeeFrameHandler& handler)
    {
        switch (error) {
        case XBeeParseError::LengthOutOfRange: ++m_lengthErrors; break;
        case XBeeParseError::BadChecksum: ++m_checksumErrors; break;
        case XBeeParseError::Truncated: ++m_truncated; break;
        }
        handler.onError(error);
        drop(1); // the delimiter that started the failed frame; rescan the rest
    }

    // Removes n buffered bytes from the front and restarts scanning there.
    void drop(size_t n)
    {
        if (n > m_size) {
            n = m_size;
        }
        for (size_t i = n; i < m_size; ++i) {
            m_buffer[i - n] = m_buffer[i];
        }
        m_size -= n;
        m_scanned = 0;
    }

    uint8_t m_buffer[kCapacity] = {};
    size_t m_size = 0;    // bytes held
    size_t m_scanned = 0; // bytes of the open frame examined so far
    uint32_t m_framesOk = 0;
    uint32_t m_lengthErrors = 0;
    uint32_t m_checksumErrors = 0;
    uint32_t m_truncated = 0;
    uint32_t m_discarded = 0;
};

} // namespace ssl::fw
