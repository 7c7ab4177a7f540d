#pragma once

#include <QString>

#include <array>
#include <cstdint>

namespace ssl::vision {

// One colour of interest: a box in YCrCb (thesis 4.2.1: a lower and an upper
// threshold per channel Y, Cr, Cb, each 0–255, inclusive) and the blob area
// range that counts as a detection (thesis 4.2.2), in pixels.
struct ColorClass
{
    enum Channel { Y = 0, Cr = 1, Cb = 2 };

    QString name;
    std::array<std::uint8_t, 3> low{{0, 0, 0}};        // Y, Cr, Cb
    std::array<std::uint8_t, 3> high{{255, 255, 255}}; // Y, Cr, Cb
    int minArea_px = 4;
    int maxArea_px = 4000;
    std::array<std::uint8_t, 3> displayRgb{{255, 255, 255}}; // how overlays draw it

    bool contains(std::uint8_t y, std::uint8_t cr, std::uint8_t cb) const
    {
        return y >= low[Y] && y <= high[Y] && cr >= low[Cr] && cr <= high[Cr] && cb >= low[Cb] && cb <= high[Cb];
    }
    // An empty box (some low > high) matches nothing.
    bool isEmpty() const { return low[Y] > high[Y] || low[Cr] > high[Cr] || low[Cb] > high[Cb]; }

    // Grows the box just enough to contain the colour. An empty box becomes
    // that single colour.
    void widen(std::uint8_t y, std::uint8_t cr, std::uint8_t cb);
    // Shrinks the box so it no longer contains the colour, by moving the one
    // face closest to it just past it (the smallest loss of volume for a
    // colour near an edge). No change when the colour is outside already.
    void exclude(std::uint8_t y, std::uint8_t cr, std::uint8_t cb);

    bool operator==(const ColorClass &o) const
    {
        return name == o.name && low == o.low && high == o.high && minArea_px == o.minArea_px &&
               maxArea_px == o.maxArea_px && displayRgb == o.displayRgb;
    }
    bool operator!=(const ColorClass &o) const { return !(*this == o); }
};

} // namespace ssl::vision
