#include "core/Resources.h"

#include <QtGlobal>

#include <mutex>

static void initEngineResources()
{
    Q_INIT_RESOURCE(resources);
}

namespace ssl {

void ensureResources()
{
    static std::once_flag once;
    std::call_once(once, initEngineResources);
}

} // namespace ssl
