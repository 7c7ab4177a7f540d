#include "vision/ColorThresholds.h"

namespace ssl::vision {

int ColorThresholds::indexOf(const QString &name) const
{
    for (std::size_t i = 0; i < classes.size(); ++i)
        if (classes[i].name == name)
            return static_cast<int>(i);
    return -1;
}

const ColorClass *ColorThresholds::find(const QString &name) const
{
    const int i = indexOf(name);
    return i < 0 ? nullptr : &classes[static_cast<std::size_t>(i)];
}

ColorClass *ColorThresholds::find(const QString &name)
{
    const int i = indexOf(name);
    return i < 0 ? nullptr : &classes[static_cast<std::size_t>(i)];
}

} // namespace ssl::vision
