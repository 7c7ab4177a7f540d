#pragma once

#include "FormationResult.h"

#include <string>

namespace ssl::ai {

// Input checks shared by every method: enough robots for the shape, finite
// coordinates, no two robots at the same place.
class FormationInput
{
public:
    // Empty when the positions are usable; otherwise a message naming the problem
    // (robot numbers are 1-based, as the user typed them).
    static std::string validate(const Points2 &positions, size_t minimumRobots, const std::string &shape);
};

} // namespace ssl::ai
