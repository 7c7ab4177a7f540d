#pragma once

#include "core/DetectionFrame.h"
#include "core/FieldGeometry.h"

#include "ssl_vision_wrapper.pb.h"

#include <QString>

namespace ssl::net {

// SSL-Vision wire messages ↔ the engine's types. The wire is in millimetres;
// the engine in metres: every length is converted here and nowhere else.
class SslVisionConversion
{
public:
    static constexpr double kMmPerM = 1000.0;
    static constexpr int kMaxRobotId = 15; // the standard pattern set

    // False (with the reason) for values no vision system produces: NaN or
    // infinite coordinates, robot ids above 15.
    static bool fromProto(const SSL_DetectionFrame &in, DetectionFrame &out, QString *why = nullptr);
    static void toProto(const DetectionFrame &in, SSL_DetectionFrame &out);

    // Fields the packet lacks (older senders omit penalty area, centre circle,
    // line width, goal height) keep the values of `base`. False for
    // non-positive field sizes.
    static bool fromProto(const SSL_GeometryData &in, const FieldGeometry &base, FieldGeometry &out,
                          QString *why = nullptr);
    static void toProto(const FieldGeometry &in, SSL_GeometryData &out);
};

} // namespace ssl::net
