#pragma once

#include "net/GrSimSink.h"
#include "net/RefereeReceiver.h"
#include "net/SslVisionPublisher.h"
#include "net/SslVisionReceiver.h"
#include "net/XBeeSerialLink.h"

#include <optional>

namespace ssl::net {

// Which league links to open and how: one optional section per link (absent:
// not used). Read from a strict JSON file by NetConfigFile.
struct NetConfig
{
    std::optional<SslVisionReceiver::Options> vision;
    std::optional<RefereeReceiver::Options> referee;
    std::optional<GrSimSink::Options> grsim;
    std::optional<XBeeSerialLink::Options> radio;
    std::optional<SslVisionPublisher::Options> publish;
};

} // namespace ssl::net
