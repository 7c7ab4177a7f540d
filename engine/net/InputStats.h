#pragma once

#include <cstdint>

namespace ssl::net {

// What a network input did with the datagrams it saw. Shown in the status
// panel; every rejected datagram lands in exactly one of the reject counters.
struct InputStats
{
    std::uint64_t datagrams = 0; // everything read from the socket
    std::uint64_t accepted = 0;
    std::uint64_t malformed = 0; // not a valid protobuf message of the expected type
    std::uint64_t oversized = 0; // larger than the configured maximum (dropped unread)
    std::uint64_t stale = 0;     // older than what was already accepted (replayed / out of order)
    std::uint64_t wrong = 0;     // well-formed but unusable: empty, ids or values out of range, filtered camera
    std::uint64_t dropped = 0;   // accepted but discarded because nobody took them in time

    std::uint64_t rejected() const { return malformed + oversized + stale + wrong; }
};

} // namespace ssl::net
