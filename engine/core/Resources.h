#pragma once

namespace ssl {

// Registers the resources compiled into the engine library (resources/resources.qrc:
// the default configuration files). A static library's resources are only
// linked in when something calls this; it is cheap and idempotent.
void ensureResources();

} // namespace ssl
