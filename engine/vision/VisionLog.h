#pragma once

#include <QLoggingCategory>

namespace ssl::vision {

// The vision subsystem's logging category ("ssl.vision").
Q_DECLARE_LOGGING_CATEGORY(lcVision)

} // namespace ssl::vision
