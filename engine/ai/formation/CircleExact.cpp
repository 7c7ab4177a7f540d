#include "CircleExact.h"

#include "FormationInput.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace ssl::ai {

namespace {

struct Cell
{
    double x0, y0, size; // square [x0, x0 + size] × [y0, y0 + size]
    double lowerBound;
};

struct ByBound
{
    bool operator()(const Cell &a, const Cell &b) const { return a.lowerBound > b.lowerBound; }
};

class Evaluator
{
public:
    Evaluator(const Points2 &robots, const CircleSearchBox &box) : m_robots(robots), m_box(box)
    {
        m_d.resize(robots.size());
        m_ends.resize(2 * robots.size());
        m_lo.resize(robots.size());
        m_hi.resize(robots.size());
    }

    // Best radius and cost for a fixed centre.
    double cost(const Eigen::Vector2d &c, double &radius)
    {
        for (size_t i = 0; i < m_robots.size(); ++i)
            m_d[i] = (m_robots[i] - c).norm();
        auto mid = m_d.begin() + static_cast<std::ptrdiff_t>(m_d.size() / 2);
        std::nth_element(m_d.begin(), mid, m_d.end());
        radius = std::clamp(*mid, m_box.rMin, m_box.rMax);
        double s = 0.0;
        for (const double d : m_d)
            s += std::abs(d - radius);
        return s;
    }

    double lowerBound(const Cell &cell)
    {
        const double x1 = cell.x0 + cell.size, y1 = cell.y0 + cell.size;
        for (size_t i = 0; i < m_robots.size(); ++i) {
            const Eigen::Vector2d &p = m_robots[i];
            const double nx = std::clamp(p.x(), cell.x0, x1), ny = std::clamp(p.y(), cell.y0, y1);
            const double fx = std::max(std::abs(p.x() - cell.x0), std::abs(p.x() - x1));
            const double fy = std::max(std::abs(p.y() - cell.y0), std::abs(p.y() - y1));
            m_lo[i] = std::hypot(p.x() - nx, p.y() - ny); // nearest point of the cell
            m_hi[i] = std::hypot(fx, fy);                 // farthest corner
            m_ends[2 * i] = m_lo[i];
            m_ends[2 * i + 1] = m_hi[i];
        }
        // g(R) = Σ max(0, loᵢ − R) + max(0, R − hiᵢ) has slope −n + #(endpoints ≤ R): its
        // minimum is at the n-th smallest endpoint, clipped to the radius interval.
        auto nth = m_ends.begin() + static_cast<std::ptrdiff_t>(m_robots.size() - 1);
        std::nth_element(m_ends.begin(), nth, m_ends.end());
        const double r = std::clamp(*nth, m_box.rMin, m_box.rMax);
        double g = 0.0;
        for (size_t i = 0; i < m_robots.size(); ++i)
            g += std::max(0.0, m_lo[i] - r) + std::max(0.0, r - m_hi[i]);
        return g;
    }

private:
    const Points2 &m_robots;
    CircleSearchBox m_box;
    std::vector<double> m_d, m_ends, m_lo, m_hi;
};

} // namespace

CircleExact::Fit CircleExact::fit(const Points2 &robots, const Options &o)
{
    const CircleSearchBox box = o.box ? *o.box : CircleSearchBox::around(robots);
    Evaluator eval(robots, box);
    Fit best;
    best.cost = std::numeric_limits<double>::infinity();
    const auto consider = [&](const Eigen::Vector2d &c) {
        double r = 0.0;
        const double v = eval.cost(c, r);
        if (v < best.cost) {
            best.cost = v;
            best.circle = FittedCircle{c, r};
        }
    };
    // Square cells covering the (possibly rectangular) centre box; the far edges are clipped
    // by evaluating centres clamped into the box.
    const double size0 = std::max({box.cxMax - box.cxMin, box.cyMax - box.cyMin, 1e-300});
    std::priority_queue<Cell, std::vector<Cell>, ByBound> open;
    const auto push = [&](double x0, double y0, double size) {
        if (x0 > box.cxMax || y0 > box.cyMax)
            return;
        Cell c{x0, y0, size, 0.0};
        // Clip to the box so the bound is over the box only.
        Cell clipped = c;
        const double w = std::min(x0 + size, box.cxMax) - x0, h = std::min(y0 + size, box.cyMax) - y0;
        clipped.size = std::max(w, h); // conservative: bound over the square (contains the clipped rectangle)
        c.lowerBound = eval.lowerBound(clipped);
        consider(Eigen::Vector2d(std::min(x0 + w / 2, box.cxMax), std::min(y0 + h / 2, box.cyMax)));
        open.push(c);
    };
    push(box.cxMin, box.cyMin, size0);
    double globalLower = 0.0;
    int cells = 1;
    while (!open.empty()) {
        const Cell c = open.top();
        const double tolerance = o.relativeTolerance * best.cost + 1e-12 * size0;
        globalLower = c.lowerBound;
        if (c.lowerBound >= best.cost - tolerance)
            break;
        if (cells >= o.maxCells)
            break;
        open.pop();
        const double h = c.size / 2;
        push(c.x0, c.y0, h);
        push(c.x0 + h, c.y0, h);
        push(c.x0, c.y0 + h, h);
        push(c.x0 + h, c.y0 + h, h);
        cells += 4;
    }
    if (open.empty())
        globalLower = best.cost;
    best.gap = std::max(0.0, best.cost - std::min(globalLower, best.cost));
    best.cells = cells;
    return best;
}

FormationResult CircleExact::solve(const Points2 &robots, const Options &options)
{
    const std::string method = "exact";
    if (std::string e = FormationInput::validate(robots, 3, "circle"); !e.empty())
        return FormationResult::failure(method, e);
    const CircleSearchBox box = options.box ? *options.box : CircleSearchBox::around(robots);
    if (!box.valid())
        return FormationResult::failure(method, "invalid circle search box");
    Options o = options;
    o.box = box;
    const Fit f = fit(robots, o);
    FormationResult r = FormationResult::fromTargets(method, robots, f.circle.projectAll(robots));
    std::ostringstream s;
    s << f.circle.describe() << ", objective " << f.cost << " (certified within " << f.gap << ")";
    r.description = s.str();
    return r;
}

} // namespace ssl::ai
