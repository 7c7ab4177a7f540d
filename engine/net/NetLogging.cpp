#include "net/NetLogging.h"

Q_LOGGING_CATEGORY(lcUdp, "ssl.net.udp")
Q_LOGGING_CATEGORY(lcSslVision, "ssl.net.vision")
Q_LOGGING_CATEGORY(lcGrSim, "ssl.net.grsim")
Q_LOGGING_CATEGORY(lcSimProto, "ssl.net.simproto")
Q_LOGGING_CATEGORY(lcReferee, "ssl.net.referee")
Q_LOGGING_CATEGORY(lcRadio, "ssl.radio")
Q_LOGGING_CATEGORY(lcMatchLog, "ssl.log")
