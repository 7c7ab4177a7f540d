#include "FormationInput.h"

#include <cmath>

namespace ssl::ai {

std::string FormationInput::validate(const Points2 &positions, size_t minimumRobots, const std::string &shape)
{
    constexpr double kLargest = 1e9; // squares and sums of such coordinates stay finite
    if (positions.size() < minimumRobots)
        return "a " + shape + " needs at least " + std::to_string(minimumRobots) + " robots, got " +
               std::to_string(positions.size());
    for (size_t i = 0; i < positions.size(); ++i)
        if (!std::isfinite(positions[i].x()) || !std::isfinite(positions[i].y()))
            return "robot " + std::to_string(i + 1) + " has a non-finite position";
        else if (positions[i].cwiseAbs().maxCoeff() > kLargest)
            return "robot " + std::to_string(i + 1) + " is implausibly far away (|x| or |y| > 1e9)";
    constexpr double kSamePlace = 1e-12; // relative to the coordinates' magnitude
    for (size_t i = 0; i < positions.size(); ++i)
        for (size_t j = i + 1; j < positions.size(); ++j) {
            const double scale = std::max({1.0, positions[i].cwiseAbs().maxCoeff(), positions[j].cwiseAbs().maxCoeff()});
            if ((positions[i] - positions[j]).norm() <= kSamePlace * scale)
                return "robots " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                       " have the same position";
        }
    return {};
}

} // namespace ssl::ai
