#include "FormationSolver.h"

#include "FormationInput.h"
#include "LineExact.h"
#include "LineLeastSquares.h"
#include "ShapeFit.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace ssl::ai {

namespace {

FormationResult spaced(const FormationRequest &r, const std::string &method, ShapeFit::Objective objective)
{
    const size_t n = r.positions.size();
    const size_t minimum = r.shape == FormationShape::Circle ? 3 : 2;
    if (std::string e = FormationInput::validate(r.positions, minimum, FormationSolver::shapeName(r.shape)); !e.empty())
        return FormationResult::failure(method, e);
    if (!(r.minSpacing >= 0.0) || !std::isfinite(r.minSpacing))
        return FormationResult::failure(method, "the minimum spacing must be a finite number >= 0");
    ShapeFit::Options o;
    o.objective = objective;
    std::vector<ShapeFit::Complex> slots;
    std::ostringstream what;
    if (r.shape == FormationShape::Line) {
        slots = ShapeFit::lineSlots(n);
        o.starts = ShapeFit::Starts::Line;
        o.minScale = r.minSpacing;
    } else if (r.shape == FormationShape::Circle) {
        slots = ShapeFit::polygonSlots(n);
        o.starts = ShapeFit::Starts::Circle;
        o.minScale = r.minSpacing / (2.0 * std::sin(M_PI / static_cast<double>(n))); // chord = 2R sin(π/n)
    } else {
        if (r.templatePoints.size() < n)
            return FormationResult::failure(method, "the template has " + std::to_string(r.templatePoints.size()) +
                                                        " points for " + std::to_string(n) + " robots");
        if (std::string e = FormationInput::validate(r.templatePoints, 2, "template"); !e.empty())
            return FormationResult::failure(method, "template: " + e);
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto &p : r.templatePoints)
            mean += p;
        mean /= static_cast<double>(r.templatePoints.size());
        for (const auto &p : r.templatePoints)
            slots.emplace_back(p.x() - mean.x(), p.y() - mean.y());
        o.starts = ShapeFit::Starts::General;
        if (r.templateScaling)
            o.minScale = r.minSpacing / FormationResult::minimumSpacing(r.templatePoints);
        else
            o.fixedScale = 1.0;
    }
    const ShapeFit::Fit fit = ShapeFit::fit(r.positions, slots, o);
    if (!fit.ok)
        return FormationResult::failure(method, "no fit");
    FormationResult result = FormationResult::fromTargets(method, r.positions, fit.targets);
    const double scale = std::abs(fit.pose.v);
    const double angleDeg = std::arg(fit.pose.v) * 180.0 / M_PI;
    what << (r.shape == FormationShape::Line ? "equally spaced line" : r.shape == FormationShape::Circle ? "regular polygon" : "template")
         << " centre (" << fit.pose.c.real() << ", " << fit.pose.c.imag() << ") "
         << (r.shape == FormationShape::Line ? "spacing " : r.shape == FormationShape::Circle ? "radius " : "scale ") << scale
         << " angle " << angleDeg << " deg";
    result.description = what.str();
    return result;
}

} // namespace

std::vector<std::string> FormationSolver::methods(FormationShape shape)
{
    switch (shape) {
    case FormationShape::Line:
        return {"heuristic", "brute_force", "least_squares", "exact", "optimal_spaced", "min_max"};
    case FormationShape::Circle:
        return {"heuristic", "brute_force", "exact", "optimal_spaced", "min_max"};
    case FormationShape::Template:
        return {"optimal_spaced", "min_max"};
    }
    return {};
}

bool FormationSolver::hasMethod(FormationShape shape, const std::string &method)
{
    for (const auto &m : methods(shape))
        if (m == method)
            return true;
    return false;
}

std::string FormationSolver::shapeName(FormationShape shape)
{
    switch (shape) {
    case FormationShape::Line:
        return "line";
    case FormationShape::Circle:
        return "circle";
    case FormationShape::Template:
        return "template";
    }
    return {};
}

FormationResult FormationSolver::solve(const FormationRequest &r, const std::string &method)
{
    const auto start = std::chrono::steady_clock::now();
    FormationResult result;
    if (!hasMethod(r.shape, method)) {
        result = FormationResult::failure(method, "no method \"" + method + "\" for a " + shapeName(r.shape));
    } else if (method == "optimal_spaced") {
        result = spaced(r, method, ShapeFit::Objective::TotalDisplacement);
    } else if (method == "min_max") {
        result = spaced(r, method, ShapeFit::Objective::MaxDisplacement);
    } else if (r.shape == FormationShape::Line) {
        if (method == "heuristic")
            result = LineHeuristic::solve(r.positions, r.lineHeuristic);
        else if (method == "brute_force")
            result = LineBruteForce::solve(r.positions, r.lineBruteForce);
        else if (method == "least_squares")
            result = LineLeastSquares::solve(r.positions);
        else
            result = LineExact::solve(r.positions);
    } else {
        if (method == "heuristic")
            result = CircleHeuristic::solve(r.positions, r.circleHeuristic);
        else if (method == "brute_force")
            result = CircleBruteForce::solve(r.positions, r.circleBruteForce);
        else
            result = CircleExact::solve(r.positions, r.circleExact);
    }
    result.time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    return result;
}

std::vector<FormationResult> FormationSolver::solveAll(const FormationRequest &request)
{
    std::vector<FormationResult> all;
    for (const auto &m : methods(request.shape))
        all.push_back(solve(request, m));
    return all;
}

} // namespace ssl::ai
