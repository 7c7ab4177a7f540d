#include "sim/PseudoTerminal.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace ssl::sim {

PseudoTerminal::~PseudoTerminal()
{
    close();
}

bool PseudoTerminal::open(QString *error)
{
    close();
    int slave = -1;
    char name[256] = {};
    if (::openpty(&m_master, &slave, name, nullptr, nullptr) != 0) {
        m_master = -1;
        if (error)
            *error = QStringLiteral("cannot open a pseudo-terminal: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    // Raw line: the XBee's API frames are binary (0x7E, 0x11, 0x13 … must pass untouched).
    termios t{};
    if (::tcgetattr(slave, &t) == 0) {
        ::cfmakeraw(&t);
        ::tcsetattr(slave, TCSANOW, &t);
    }
    ::close(slave); // the station opens it by name
    ::fcntl(m_master, F_SETFL, ::fcntl(m_master, F_GETFL) | O_NONBLOCK);
    // A child process must not inherit the line: "unplugging" closes it here.
    ::fcntl(m_master, F_SETFD, ::fcntl(m_master, F_GETFD) | FD_CLOEXEC);
    m_slavePath = QString::fromLocal8Bit(name);
    m_peerAttached = false;
    return true;
}

void PseudoTerminal::close()
{
    if (m_master >= 0)
        ::close(m_master);
    m_master = -1;
    m_peerAttached = false;
}

std::vector<std::uint8_t> PseudoTerminal::read()
{
    std::vector<std::uint8_t> out;
    if (m_master < 0)
        return out;
    std::uint8_t buf[4096];
    for (;;) {
        const ssize_t n = ::read(m_master, buf, sizeof buf);
        if (n > 0) {
            m_peerAttached = true;
            out.insert(out.end(), buf, buf + n);
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        // EAGAIN: the slave is open, nothing to read. EIO: nobody has it open.
        m_peerAttached = n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
        break;
    }
    return out;
}

std::size_t PseudoTerminal::write(const std::uint8_t *data, std::size_t length)
{
    if (m_master < 0 || !m_peerAttached)
        return 0;
    std::size_t done = 0;
    while (done < length) {
        const ssize_t n = ::write(m_master, data + done, length - done);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        break; // the line is full (EAGAIN) or gone: the rest is lost, like on a real UART overrun
    }
    return done;
}

} // namespace ssl::sim
