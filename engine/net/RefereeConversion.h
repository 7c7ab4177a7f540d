#pragma once

#include "net/RefereeState.h"

#include "ssl_gc_referee_message.pb.h"

#include <QByteArray>

namespace ssl::net {

// Referee (wire: µs, mm) ↔ RefereeState (s, m).
class RefereeConversion
{
public:
    static RefereeState fromProto(const Referee &in);
    static void toProto(const RefereeState &in, Referee &out);
    // Parses one datagram / log payload; false if it is not a complete Referee.
    static bool parse(const QByteArray &bytes, RefereeState &out);
    static QByteArray serialize(const RefereeState &in);
};

} // namespace ssl::net
