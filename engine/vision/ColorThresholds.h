#pragma once

#include "vision/BrightnessModel.h"
#include "vision/ColorClass.h"

#include <QString>

#include <vector>

namespace ssl::vision {

// All colour classes of one camera (or of all cameras). The order is the
// priority: a colour inside two boxes belongs to the first. Value type, cheap
// to copy; the tuning panel sends it to the engine as a whole.
struct ColorThresholds
{
    // The compiled tables use one bit per class in 32-bit masks.
    static constexpr int kMaxClasses = 32;

    std::vector<ColorClass> classes;
    // The camera's brightness over its image (issue 17): pixels are divided
    // by it before the classes are looked up. The identity for hand-made files.
    BrightnessModel brightness;

    // Index of the class called `name`, or −1.
    int indexOf(const QString &name) const;
    const ColorClass *find(const QString &name) const;
    ColorClass *find(const QString &name);

    bool operator==(const ColorThresholds &o) const { return classes == o.classes && brightness == o.brightness; }
    bool operator!=(const ColorThresholds &o) const { return !(*this == o); }
};

// The class names identification looks for (resources/vision/thresholds.json).
namespace classnames {
inline QString ball() { return QStringLiteral("orange"); }
inline QString blue() { return QStringLiteral("blue"); }
inline QString yellow() { return QStringLiteral("yellow"); }
inline QString pink() { return QStringLiteral("pink"); }
inline QString green() { return QStringLiteral("green"); }
inline QString purple() { return QStringLiteral("purple"); }
} // namespace classnames

} // namespace ssl::vision
