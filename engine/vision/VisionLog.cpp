#include "vision/VisionLog.h"

namespace ssl::vision {

Q_LOGGING_CATEGORY(lcVision, "ssl.vision")

} // namespace ssl::vision
