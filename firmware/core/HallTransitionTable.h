#pragma once
// Hall sensor commutation sequence for three sensors 120 degrees apart.
// State bits: bit0 = A, bit1 = B, bit2 = C. Forward rotation (positive duty,
// positive speed) runs 1 -> 3 -> 2 -> 6 -> 4 -> 5 -> 1: one line changes per
// step, six steps per electrical period. 0 and 7 never occur on a healthy motor.
#include <stdint.h>

namespace ssl::fw {

constexpr uint8_t kHallSequence[6] = {1, 3, 2, 6, 4, 5};
constexpr uint8_t kHallStepsPerPeriod = 6;
constexpr int8_t kHallInvalid = -1;

// Position of a state in kHallSequence, or kHallInvalid for 0, 7 and >7.
constexpr int8_t hallSector(uint8_t state)
{
    constexpr int8_t table[8] = {kHallInvalid, 0, 2, 1, 4, 5, 3, kHallInvalid};
    return state < 8 ? table[state] : kHallInvalid;
}

// +1 forward, -1 backward, 0 invalid (unknown state, no change, or a skipped step).
constexpr int hallStep(uint8_t from, uint8_t to)
{
    const int a = hallSector(from);
    const int b = hallSector(to);
    if (a < 0 || b < 0) {
        return 0;
    }
    const int d = (b - a + 6) % 6;
    if (d == 1) {
        return 1;
    }
    if (d == 5) {
        return -1;
    }
    return 0;
}

} // namespace ssl::fw
