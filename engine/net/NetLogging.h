#pragma once

#include <QLoggingCategory>

// One category per network subsystem (enable with QT_LOGGING_RULES, e.g.
// "ssl.net.vision.debug=true").
Q_DECLARE_LOGGING_CATEGORY(lcUdp)        // ssl.net.udp: sockets (bind, join)
Q_DECLARE_LOGGING_CATEGORY(lcSslVision)  // ssl.net.vision: SSL-Vision in and out
Q_DECLARE_LOGGING_CATEGORY(lcGrSim)      // ssl.net.grsim
Q_DECLARE_LOGGING_CATEGORY(lcSimProto)   // ssl.net.simproto: the league's simulation protocol
Q_DECLARE_LOGGING_CATEGORY(lcReferee)    // ssl.net.referee
Q_DECLARE_LOGGING_CATEGORY(lcRadio)      // ssl.radio: XBee serial link
Q_DECLARE_LOGGING_CATEGORY(lcMatchLog)   // ssl.log: match logs
