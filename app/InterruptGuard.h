#pragma once

#include <csignal>

namespace ssl::app {

// Ctrl+C / SIGTERM end a long-running command cleanly (sockets closed, ptys
// and links removed, summary printed) instead of killing the process; the
// previous handlers come back when the guard goes. Poll interrupted().
class InterruptGuard
{
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

    static bool interrupted();

private:
    struct sigaction m_oldInt{}, m_oldTerm{};
};

} // namespace ssl::app
