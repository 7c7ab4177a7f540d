#pragma once

#include <QString>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ssl::sim {

// The device end of an emulated serial port: a pseudo-terminal pair (POSIX
// openpty) whose slave (/dev/pts/N) a program opens as it would a USB serial
// adapter, while this object holds the master and moves the bytes. The line
// is raw (no echo, no line editing, 8 bits). The slave is not held open here:
// whether a program has it open shows in read() (EIO while nobody has), so
// bytes written while the port is closed are dropped rather than handed, stale,
// to the next program that opens it — as a real module's output is lost while
// its USB cable is out. Linux/POSIX only.
class PseudoTerminal
{
public:
    PseudoTerminal() = default;
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal &) = delete;
    PseudoTerminal &operator=(const PseudoTerminal &) = delete;

    // Opens a new pair (closing any previous one). False with a message on failure.
    bool open(QString *error = nullptr);
    void close();
    bool isOpen() const { return m_master >= 0; }
    QString slavePath() const { return m_slavePath; }

    // Everything the other side wrote since the last call (non-blocking).
    // Updates peerAttached().
    std::vector<std::uint8_t> read();
    // Writes as much as the line takes now; returns the bytes written. Nothing
    // while no program has the slave open (the bytes are dropped).
    std::size_t write(const std::uint8_t *data, std::size_t length);
    // Whether a program had the slave open at the last read().
    bool peerAttached() const { return m_peerAttached; }

private:
    int m_master = -1;
    QString m_slavePath;
    bool m_peerAttached = false;
};

} // namespace ssl::sim
