#include "vision/ColorClass.h"

#include <algorithm>

namespace ssl::vision {

void ColorClass::widen(std::uint8_t y, std::uint8_t cr, std::uint8_t cb)
{
    const std::array<std::uint8_t, 3> v{{y, cr, cb}};
    if (isEmpty()) {
        low = high = v;
        return;
    }
    for (int c = 0; c < 3; ++c) {
        low[c] = std::min(low[c], v[c]);
        high[c] = std::max(high[c], v[c]);
    }
}

void ColorClass::exclude(std::uint8_t y, std::uint8_t cr, std::uint8_t cb)
{
    if (!contains(y, cr, cb))
        return;
    const std::array<std::uint8_t, 3> v{{y, cr, cb}};
    // Distance from the colour to each face; move the nearest one past it.
    int best = -1, bestDist = 1 << 20;
    bool bestLow = true;
    for (int c = 0; c < 3; ++c) {
        const int dLow = v[c] - low[c], dHigh = high[c] - v[c];
        if (dLow < bestDist) {
            best = c, bestDist = dLow, bestLow = true;
        }
        if (dHigh < bestDist) {
            best = c, bestDist = dHigh, bestLow = false;
        }
    }
    // v is inside, so a low face can move to v + 1 (≤ 256) and a high face to v − 1 (≥ −1);
    // at the channel's ends the box becomes empty, which matches nothing.
    if (bestLow) {
        if (v[best] == 255) {
            low[best] = 255, high[best] = 0; // nothing left above
        } else {
            low[best] = static_cast<std::uint8_t>(v[best] + 1);
        }
    } else {
        if (v[best] == 0) {
            low[best] = 255, high[best] = 0;
        } else {
            high[best] = static_cast<std::uint8_t>(v[best] - 1);
        }
    }
}

} // namespace ssl::vision
