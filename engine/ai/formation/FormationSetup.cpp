#include "FormationSetup.h"

#include "FormationSolver.h"
#include "HungarianAssignment.h"

#include <algorithm>
#include <chrono>

namespace ssl::ai {

namespace {
// Targets are spaced by minSpacing; the planner keeps robots apart by this
// much less while moving, so they can arrive side by side.
constexpr double kArrivalGap_m = 0.02;
} // namespace

QString formationKindName(FormationKind kind)
{
    switch (kind) {
    case FormationKind::Line: return QStringLiteral("line");
    case FormationKind::Circle: return QStringLiteral("circle");
    case FormationKind::Template: return QStringLiteral("template");
    case FormationKind::Custom: return QStringLiteral("custom");
    }
    return QStringLiteral("line");
}

FormationShape FormationSetup::solverShape(FormationKind kind)
{
    switch (kind) {
    case FormationKind::Line: return FormationShape::Line;
    case FormationKind::Circle: return FormationShape::Circle;
    case FormationKind::Template:
    case FormationKind::Custom: return FormationShape::Template;
    }
    return FormationShape::Line;
}

std::vector<std::string> FormationSetup::methods(FormationKind kind)
{
    std::vector<std::string> names;
    if (kind == FormationKind::Custom)
        names.emplace_back(kAsDrawn);
    for (const auto &m : FormationSolver::methods(solverShape(kind)))
        names.push_back(m);
    return names;
}

std::string FormationSetup::problem(const FormationIntent &intent)
{
    if (intent.robots.empty())
        return "no robots selected";
    if (intent.kind == FormationKind::Template && intent.templatePoints.empty())
        return "no template loaded";
    if (intent.kind == FormationKind::Custom && intent.customPoints.empty())
        return "no points drawn on the field";
    const auto ms = methods(intent.kind);
    if (std::find(ms.begin(), ms.end(), intent.method) == ms.end())
        return "method " + intent.method + " does not apply to a " + formationKindName(intent.kind).toStdString();
    return {};
}

FormationRequest FormationSetup::request(const FormationIntent &intent, const Points2 &starts)
{
    FormationRequest r;
    r.shape = solverShape(intent.kind);
    r.minSpacing = intent.minSpacing_m;
    r.positions = starts;
    if (intent.kind == FormationKind::Template) {
        r.templatePoints = intent.templatePoints;
        r.templateScaling = intent.templateScaling;
    } else if (intent.kind == FormationKind::Custom) {
        r.templatePoints = intent.customPoints;
        r.templateScaling = true;
    }
    return r;
}

FormationTrajectoryPlanner::Limits FormationSetup::plannerLimits(const FormationIntent &intent)
{
    FormationTrajectoryPlanner::Limits l = intent.limits;
    l.margin = std::max(0.0, std::min(FormationTrajectoryPlanner::Limits{}.margin,
                                      intent.minSpacing_m - 2 * l.robotRadius - kArrivalGap_m));
    return l;
}

FormationPreview FormationSetup::preview(const FormationIntent &intent, const std::vector<int> &robotIds,
                                         const Points2 &starts)
{
    FormationPreview p;
    p.robotIds = robotIds;
    p.starts = starts;
    const std::string why = problem(intent);
    if (!why.empty()) {
        p.result = FormationResult::failure(intent.method, why);
        return p;
    }
    if (intent.method == kAsDrawn) {
        const auto start = std::chrono::steady_clock::now();
        const Points2 &pts = intent.customPoints;
        if (pts.size() < starts.size()) {
            p.result = FormationResult::failure(intent.method, "fewer drawn points than robots");
        } else {
            Eigen::MatrixXd cost(static_cast<Eigen::Index>(starts.size()), static_cast<Eigen::Index>(pts.size()));
            for (size_t i = 0; i < starts.size(); ++i)
                for (size_t k = 0; k < pts.size(); ++k)
                    cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = (starts[i] - pts[k]).norm();
            Points2 targets;
            for (const int k : HungarianAssignment::solve(cost))
                targets.push_back(pts[static_cast<size_t>(k)]);
            p.result = FormationResult::fromTargets(intent.method, starts, targets);
            p.result.description = "the drawn points, optimal assignment";
        }
        p.result.time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    } else {
        p.result = FormationSolver::solve(request(intent, starts), intent.method);
    }
    if (p.result.ok()) {
        p.plan = FormationTrajectoryPlanner(plannerLimits(intent)).plan(starts, p.result.targets);
        if (p.plan.collisionFree)
            p.timeToFormation = p.plan.timeToFormation;
        else
            p.planError = p.plan.error;
    }
    return p;
}

} // namespace ssl::ai
