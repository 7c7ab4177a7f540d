#pragma once

#include "FormationRequest.h"

#include <string>
#include <vector>

namespace ssl::ai {

// Names the methods and runs them, timing each. Methods:
//   heuristic, brute_force, least_squares (line only), exact  — the thesis's objectives;
//   optimal_spaced, min_max — ours: equally spaced line / regular polygon / template,
//   pose + spacing + assignment optimised jointly (total resp. maximum displacement).
// Templates support only optimal_spaced and min_max.
class FormationSolver
{
public:
    static std::vector<std::string> methods(FormationShape shape);
    static bool hasMethod(FormationShape shape, const std::string &method);
    static std::string shapeName(FormationShape shape);
    static FormationResult solve(const FormationRequest &request, const std::string &method);
    static std::vector<FormationResult> solveAll(const FormationRequest &request);
};

} // namespace ssl::ai
