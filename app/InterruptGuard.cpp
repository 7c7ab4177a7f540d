#include "InterruptGuard.h"

namespace ssl::app {

namespace {
volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int)
{
    g_interrupted = 1;
}
} // namespace

InterruptGuard::InterruptGuard()
{
    g_interrupted = 0;
    struct sigaction sa{};
    sa.sa_handler = &onInterrupt;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &m_oldInt);
    ::sigaction(SIGTERM, &sa, &m_oldTerm);
}

InterruptGuard::~InterruptGuard()
{
    ::sigaction(SIGINT, &m_oldInt, nullptr);
    ::sigaction(SIGTERM, &m_oldTerm, nullptr);
}

bool InterruptGuard::interrupted()
{
    return g_interrupted != 0;
}

} // namespace ssl::app
