#pragma once
// The radio UART of a host robot: the test / simulator plays the robot's
// XBee module, pushing what the module would output (0x90, 0x8B frames) and
// taking what the firmware writes (0x10 frames).
#include "firmware/hal/SerialPort.h"
#include "firmware/ports/host/ByteFifo.h"

namespace ssl::fw {

class HostSerial final : public hal::SerialPort
{
public:
    static constexpr size_t kCapacity = 8192;

    size_t read(uint8_t* out, size_t max) override { return m_toRobot.pop(out, max); }
    size_t write(const uint8_t* data, size_t length) override { return m_fromRobot.push(data, length); }

    // module side
    size_t deliverToRobot(const uint8_t* data, size_t length) { return m_toRobot.push(data, length); }
    size_t takeFromRobot(uint8_t* out, size_t max) { return m_fromRobot.pop(out, max); }
    size_t pendingFromRobot() const { return m_fromRobot.size(); }
    size_t droppedFromRobot() const { return m_fromRobot.dropped(); }

private:
    ByteFifo<kCapacity> m_toRobot;
    ByteFifo<kCapacity> m_fromRobot;
};

} // namespace ssl::fw
