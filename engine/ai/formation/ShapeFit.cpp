#include "ShapeFit.h"

#include "HungarianAssignment.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <functional>
#include <set>

namespace ssl::ai {

namespace {

using Complex = ShapeFit::Complex;
using Pose = ShapeFit::Pose;

constexpr int kSearchIterations = 150; // IRLS / Lawson iterations per pose solve while searching
constexpr int kPolishIterations = 3000; // … and for the final pose
constexpr double kSearchTolerance = 1e-8; // relative change that ends a search pose solve
constexpr int kAlternations = 30;      // assignment ↔ pose rounds per start
constexpr double kRelativeEps = 1e-12;
constexpr size_t kPairStartsUpTo = 12;  // robot pairs as starts up to this many robots
constexpr size_t kTripleStartsUpTo = 8; // robot triples (circles) as starts up to this many
constexpr size_t kOrderedAbove = 30;     // more robots: ordered assignment while searching
constexpr size_t kFewPolishRoundsAbove = 200; // convergence, relative to the problem's size

Complex toC(const Eigen::Vector2d &p) { return {p.x(), p.y()}; }
Eigen::Vector2d toV(Complex z) { return {z.real(), z.imag()}; }

struct Problem
{
    std::vector<Complex> x; // robots
    const std::vector<Complex> *slots = nullptr;
    ShapeFit::Options options;
    double scale = 1.0; // size of the robot set, for tolerances
};

// v from the weighted normal equations, with the scale constraint.
Complex constrainedV(Complex b, double a, Complex previous, const ShapeFit::Options &o)
{
    const double nb = std::abs(b);
    const Complex unit = nb > 0.0 ? b / nb : (std::abs(previous) > 0.0 ? previous / std::abs(previous) : Complex(1, 0));
    if (o.fixedScale > 0.0)
        return o.fixedScale * unit;
    Complex v = a > 0.0 ? b / a : previous;
    if (std::abs(v) < o.minScale)
        v = o.minScale * unit; // on the sphere |v| = m the majoriser a|v|² − 2Re(b̄v) is minimised at m·b/|b|
    return v;
}

// One weighted least-squares pose step: minimises Σ wᵢ |xᵢ − c − v qᵢ|² subject to the scale rule.
Pose weightedStep(const Problem &P, const std::vector<int> &slotOf, const std::vector<double> &w, Complex previousV)
{
    const std::vector<Complex> &q = *P.slots;
    double sw = 0.0;
    Complex mx(0, 0), mq(0, 0);
    for (size_t i = 0; i < P.x.size(); ++i) {
        sw += w[i];
        mx += w[i] * P.x[i];
        mq += w[i] * q[static_cast<size_t>(slotOf[i])];
    }
    mx /= sw;
    mq /= sw;
    Complex b(0, 0);
    double a = 0.0;
    for (size_t i = 0; i < P.x.size(); ++i) {
        const Complex dq = q[static_cast<size_t>(slotOf[i])] - mq;
        b += w[i] * (P.x[i] - mx) * std::conj(dq);
        a += w[i] * std::norm(dq);
    }
    Pose pose;
    pose.v = constrainedV(b, a, previousV, P.options);
    pose.c = mx - pose.v * mq;
    return pose;
}

void residuals(const Problem &P, const std::vector<int> &slotOf, const Pose &pose, std::vector<double> &r)
{
    const std::vector<Complex> &q = *P.slots;
    for (size_t i = 0; i < P.x.size(); ++i)
        r[i] = std::abs(P.x[i] - pose.c - pose.v * q[static_cast<size_t>(slotOf[i])]);
}

double objective(const Problem &P, const std::vector<double> &r)
{
    if (P.options.objective == ShapeFit::Objective::MaxDisplacement)
        return *std::max_element(r.begin(), r.end());
    return std::accumulate(r.begin(), r.end(), 0.0);
}

Pose solvePose(const Problem &P, const std::vector<int> &slotOf, const Pose *initial, double tolerance, int iterations)
{
    const size_t n = P.x.size();
    std::vector<double> w(n, 1.0), r(n);
    Pose pose = initial ? *initial : weightedStep(P, slotOf, w, Complex(1, 0));
    residuals(P, slotOf, pose, r);
    double value = objective(P, r);
    Pose best = pose;
    double bestValue = value;
    const double floor = 1e-9 * P.scale; // Weiszfeld: a robot already on its slot
    if (P.options.objective == ShapeFit::Objective::TotalDisplacement) {
        for (int it = 0; it < iterations; ++it) {
            for (size_t i = 0; i < n; ++i)
                w[i] = 1.0 / std::max(r[i], floor);
            pose = weightedStep(P, slotOf, w, pose.v);
            residuals(P, slotOf, pose, r);
            const double next = objective(P, r);
            if (next < bestValue) {
                best = pose;
                bestValue = next;
            }
            if (std::abs(value - next) <= tolerance * (P.scale * static_cast<double>(n)))
                break;
            value = next;
        }
        return best;
    }
    // Lawson: weights uᵢ ← uᵢ·rᵢ / Σ uⱼrⱼ converge to the minimax (Chebyshev) solution.
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(n));
    for (int it = 0; it < iterations; ++it) {
        double s = 0.0;
        for (size_t i = 0; i < n; ++i)
            s += w[i] * r[i];
        if (!(s > 0.0))
            break;
        for (size_t i = 0; i < n; ++i)
            w[i] = std::max(w[i] * r[i] / s, 1e-300);
        pose = weightedStep(P, slotOf, w, pose.v);
        residuals(P, slotOf, pose, r);
        const double next = objective(P, r);
        if (next < bestValue) {
            best = pose;
            bestValue = next;
        }
    }
    return best;
}

Eigen::MatrixXd costMatrix(const Problem &P, const Pose &pose)
{
    const std::vector<Complex> &q = *P.slots;
    Eigen::MatrixXd C(static_cast<Eigen::Index>(P.x.size()), static_cast<Eigen::Index>(q.size()));
    for (size_t k = 0; k < q.size(); ++k) {
        const Complex t = pose.c + pose.v * q[k];
        for (size_t i = 0; i < P.x.size(); ++i)
            C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = std::abs(P.x[i] - t);
    }
    return C;
}

// Kuhn's augmenting paths on the graph of entries ≤ limit: is there a matching of every row?
bool perfectMatching(const Eigen::MatrixXd &C, double limit)
{
    const Eigen::Index n = C.rows(), m = C.cols();
    std::vector<Eigen::Index> rowOfCol(static_cast<size_t>(m), -1);
    std::vector<int> visited(static_cast<size_t>(m), -1);
    std::vector<std::pair<Eigen::Index, Eigen::Index>> stack; // iterative DFS: (row, next column)
    for (Eigen::Index root = 0; root < n; ++root) {
        // DFS for an augmenting path from `root`, remembering the path in `parentCol`.
        std::vector<Eigen::Index> path; // columns taken along the stack
        stack.assign(1, {root, 0});
        bool found = false;
        while (!stack.empty() && !found) {
            auto &[row, next] = stack.back();
            bool advanced = false;
            while (next < m) {
                const Eigen::Index col = next++;
                if (visited[static_cast<size_t>(col)] == root || C(row, col) > limit)
                    continue;
                visited[static_cast<size_t>(col)] = static_cast<int>(root);
                path.resize(stack.size());
                path.back() = col;
                if (rowOfCol[static_cast<size_t>(col)] < 0) {
                    found = true;
                } else {
                    stack.push_back({rowOfCol[static_cast<size_t>(col)], 0});
                }
                advanced = true;
                break;
            }
            if (!advanced)
                stack.pop_back();
        }
        if (!found)
            return false;
        for (size_t level = 0; level < stack.size(); ++level)
            rowOfCol[static_cast<size_t>(path[level])] = stack[level].first;
    }
    return true;
}

// Bottleneck assignment (minimum possible largest cost), then the minimum total among those.
std::vector<int> bottleneckAssignment(const Eigen::MatrixXd &C)
{
    std::vector<double> values(C.data(), C.data() + C.size());
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    size_t lo = 0, hi = values.size() - 1;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (perfectMatching(C, values[mid]))
            hi = mid;
        else
            lo = mid + 1;
    }
    const double limit = values[lo];
    const double forbidden = 1.0 + static_cast<double>(C.rows()) * (values.back() + 1.0);
    const Eigen::MatrixXd restricted = (C.array() <= limit).select(C, forbidden);
    return HungarianAssignment::solve(restricted);
}

std::vector<int> assignFor(const Problem &P, const Pose &pose)
{
    const Eigen::MatrixXd C = costMatrix(P, pose);
    if (P.options.objective == ShapeFit::Objective::MaxDisplacement)
        return bottleneckAssignment(C);
    return HungarianAssignment::solve(C);
}

// O(n log n) / O(n²) assignments for lines and regular polygons, used to converge from many
// starts cheaply on large sets before the exact (Hungarian / bottleneck) rounds: along a line
// robots keep their order of projection; around a polygon their angular order, best rotation.
std::vector<int> orderedAssign(const Problem &P, const Pose &pose, ShapeFit::Starts kind)
{
    const size_t n = P.x.size();
    std::vector<double> key(n);
    std::vector<int> slotOf(n);
    for (size_t i = 0; i < n; ++i) {
        const Complex local = (P.x[i] - pose.c) / pose.v;
        key[i] = kind == ShapeFit::Starts::Line ? local.real() : std::fmod(std::arg(local) + 2 * M_PI, 2 * M_PI);
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[static_cast<size_t>(a)] < key[static_cast<size_t>(b)]; });
    if (kind == ShapeFit::Starts::Line) {
        for (size_t r = 0; r < n; ++r)
            slotOf[static_cast<size_t>(order[r])] = static_cast<int>(r);
        return slotOf;
    }
    const std::vector<Complex> &q = *P.slots;
    size_t bestShift = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t shift = 0; shift < n; ++shift) {
        double s = 0.0, m = 0.0;
        for (size_t r = 0; r < n; ++r) {
            const double d = std::abs(P.x[static_cast<size_t>(order[r])] - pose.c - pose.v * q[(r + shift) % n]);
            s += d;
            m = std::max(m, d);
        }
        const double v = P.options.objective == ShapeFit::Objective::MaxDisplacement ? m : s;
        if (v < best) {
            best = v;
            bestShift = shift;
        }
    }
    for (size_t r = 0; r < n; ++r)
        slotOf[static_cast<size_t>(order[r])] = static_cast<int>((r + bestShift) % n);
    return slotOf;
}

double evaluate(const Problem &P, const std::vector<int> &slotOf, const Pose &pose)
{
    std::vector<double> r(P.x.size());
    residuals(P, slotOf, pose, r);
    return objective(P, r);
}

std::vector<int> rankOrder(const std::vector<double> &key)
{
    std::vector<int> order(key.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[static_cast<size_t>(a)] < key[static_cast<size_t>(b)]; });
    std::vector<int> rank(key.size());
    for (size_t k = 0; k < order.size(); ++k)
        rank[static_cast<size_t>(order[k])] = static_cast<int>(k);
    return rank;
}

} // namespace

std::vector<Complex> ShapeFit::lineSlots(size_t n)
{
    std::vector<Complex> q(n);
    for (size_t k = 0; k < n; ++k)
        q[k] = Complex(static_cast<double>(k) - 0.5 * static_cast<double>(n - 1), 0.0);
    return q;
}

std::vector<Complex> ShapeFit::polygonSlots(size_t n)
{
    std::vector<Complex> q(n);
    for (size_t k = 0; k < n; ++k)
        q[k] = std::polar(1.0, 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n));
    return q;
}

ShapeFit::Fit ShapeFit::fitPose(const Points2 &robots, const std::vector<Complex> &slots,
                                const std::vector<int> &slotOfRobot, const Options &options)
{
    Problem P;
    for (const auto &p : robots)
        P.x.push_back(toC(p));
    P.slots = &slots;
    P.options = options;
    double spread = 0.0;
    for (const auto &z : P.x)
        spread = std::max(spread, std::abs(z - P.x.front()));
    P.scale = std::max(spread, 1e-300);
    Fit f;
    f.slotOfRobot = slotOfRobot;
    f.pose = solvePose(P, slotOfRobot, nullptr, kRelativeEps, options.poseIterations > 0 ? options.poseIterations : kPolishIterations);
    for (size_t i = 0; i < robots.size(); ++i) {
        const Eigen::Vector2d t = toV(f.pose.c + f.pose.v * slots[static_cast<size_t>(slotOfRobot[i])]);
        f.targets.push_back(t);
        const double d = (t - robots[i]).norm();
        f.total += d;
        f.max = std::max(f.max, d);
    }
    f.ok = true;
    return f;
}

ShapeFit::Fit ShapeFit::fit(const Points2 &robots, const std::vector<Complex> &slots, const Options &options)
{
    Fit best;
    const size_t n = robots.size();
    if (n == 0 || slots.size() < n)
        return best;
    Problem P;
    for (const auto &p : robots)
        P.x.push_back(toC(p));
    P.slots = &slots;
    P.options = options;
    Complex centroid(0, 0);
    for (const auto &z : P.x)
        centroid += z;
    centroid /= static_cast<double>(n);
    double rms = 0.0, spread = 0.0;
    for (const auto &z : P.x) {
        rms += std::norm(z - centroid);
        spread = std::max(spread, std::abs(z - centroid));
    }
    rms = std::sqrt(rms / static_cast<double>(n));
    P.scale = std::max(spread, 1e-300);
    Complex slotMean(0, 0);
    for (const auto &q : slots)
        slotMean += q;
    slotMean /= static_cast<double>(slots.size());
    double slotRms = 0.0;
    for (const auto &q : slots)
        slotRms += std::norm(q - slotMean);
    slotRms = std::sqrt(slotRms / static_cast<double>(slots.size()));
    double scale0 = options.fixedScale > 0.0 ? options.fixedScale : (slotRms > 0.0 ? rms / slotRms : 1.0);
    scale0 = std::max(scale0, options.minScale);

    int angles = options.angleStarts;
    if (angles <= 0)
        angles = n <= kPairStartsUpTo ? 8 : (n <= 50 ? 8 : 4); // small sets also get the pair starts

    // Initial assignments (robot → slot) to start the alternation from.
    std::vector<std::vector<int>> initial;
    std::vector<Pose> initialPoses; // used when the start is a pose instead of an assignment
    if (options.starts == Starts::Line && slots.size() == n) {
        // Robots ranked along a direction take the slots in order (optimal for squared
        // distances along that direction); the principal axis plus evenly spread angles.
        double sxx = 0, syy = 0, sxy = 0;
        for (const auto &z : P.x) {
            const Complex d = z - centroid;
            sxx += d.real() * d.real();
            syy += d.imag() * d.imag();
            sxy += d.real() * d.imag();
        }
        const double principal = 0.5 * std::atan2(2 * sxy, sxx - syy);
        std::vector<double> key(n);
        for (int a = 0; a <= angles; ++a) {
            const double th = a == 0 ? principal : principal + M_PI * a / (angles + 1);
            const Complex u = std::polar(1.0, th);
            for (size_t i = 0; i < n; ++i)
                key[i] = ((P.x[i] - centroid) * std::conj(u)).real();
            initial.push_back(rankOrder(key));
        }
        if (n <= kPairStartsUpTo) // every pair of robots as the two ends (the thesis heuristic's idea)
            for (size_t i = 0; i < n; ++i)
                for (size_t j = i + 1; j < n; ++j) {
                    const Complex v = (P.x[j] - P.x[i]) / static_cast<double>(n - 1);
                    initialPoses.push_back(Pose{0.5 * (P.x[i] + P.x[j]), v});
                }
    } else if (options.starts == Starts::Circle && slots.size() == n) {
        // Robots ranked by angle about a centre take consecutive slots, either way round;
        // centres: the centroid and the algebraic (Kåsa) circle fit.
        std::vector<Complex> centres{centroid};
        {
            Eigen::MatrixXd A(static_cast<Eigen::Index>(n), 3);
            Eigen::VectorXd b(static_cast<Eigen::Index>(n));
            for (size_t i = 0; i < n; ++i) {
                const Complex d = P.x[i] - centroid;
                A.row(static_cast<Eigen::Index>(i)) << d.real(), d.imag(), 1.0;
                b(static_cast<Eigen::Index>(i)) = -std::norm(d);
            }
            const Eigen::Vector3d k = A.colPivHouseholderQr().solve(b);
            const Complex kasa = centroid + Complex(-k(0) / 2, -k(1) / 2);
            if (std::isfinite(kasa.real()) && std::isfinite(kasa.imag()) && std::abs(kasa - centroid) < 10 * P.scale)
                centres.push_back(kasa);
        }
        std::vector<double> key(n);
        for (const Complex &centre : centres) {
            for (size_t i = 0; i < n; ++i)
                key[i] = std::arg(P.x[i] - centre);
            const std::vector<int> rank = rankOrder(key);
            initial.push_back(rank);
            std::vector<int> reversed(n);
            for (size_t i = 0; i < n; ++i)
                reversed[i] = static_cast<int>((n - static_cast<size_t>(rank[i])) % n);
            initial.push_back(reversed);
        }
        for (int a = 0; a < angles / 2; ++a) // poses too, for small sets where the order misleads
            initialPoses.push_back(Pose{centroid, std::polar(scale0, 2 * M_PI * a / std::max(1, angles / 2))});
        if (n <= kPairStartsUpTo) // every pair as a diameter (the thesis heuristic's circle), slot 0 on either
            for (size_t i = 0; i < n; ++i)
                for (size_t j = i + 1; j < n; ++j) {
                    const Complex c = 0.5 * (P.x[i] + P.x[j]);
                    initialPoses.push_back(Pose{c, P.x[i] - c});
                    initialPoses.push_back(Pose{c, P.x[j] - c});
                }
        if (n <= kTripleStartsUpTo) // every circle through three robots, slot 0 on each of them
            for (size_t i = 0; i < n; ++i)
                for (size_t j = i + 1; j < n; ++j)
                    for (size_t k = j + 1; k < n; ++k) {
                        const Complex a = P.x[i], b = P.x[j], c = P.x[k];
                        const Complex ab = b - a, ac = c - a;
                        const double d = 2 * (ab.real() * ac.imag() - ab.imag() * ac.real());
                        if (std::abs(d) < 1e-12 * P.scale * P.scale)
                            continue;
                        const Complex o = a + Complex(ac.imag() * std::norm(ab) - ab.imag() * std::norm(ac),
                                                      ab.real() * std::norm(ac) - ac.real() * std::norm(ab)) / d;
                        for (const Complex &on : {a, b, c})
                            initialPoses.push_back(Pose{o, on - o});
                    }
    } else {
        for (int a = 0; a < angles; ++a) {
            const Complex v = std::polar(scale0, 2 * M_PI * a / angles);
            initialPoses.push_back(Pose{centroid - v * slotMean, v});
        }
    }
    if (options.objective == Objective::MaxDisplacement) {
        // Start also from the best total-displacement fit: usually close.
        Options sum = options;
        sum.objective = Objective::TotalDisplacement;
        const Fit s = fit(robots, slots, sum);
        if (s.ok)
            initial.push_back(s.slotOfRobot);
    }

    double bestValue = std::numeric_limits<double>::infinity();
    std::vector<int> bestSlots;
    Pose bestPose;
    std::set<std::vector<int>> seen; // assignments already explored: many starts lead to the same one
    // Large lines/polygons: converge every start with the ordered assignment first, then
    // refine only the best with the exact assignment (the expensive O(n³) step).
    const bool ordered = n > kOrderedAbove && slots.size() == n && options.starts != Starts::General;
    const auto exact = [&](const Pose &pose) { return assignFor(P, pose); };
    // (assignFor can only fail on non-finite costs, which validated input cannot produce;
    // an empty answer is treated as "no better assignment" below.)
    const auto cheap = [&](const Pose &pose) { return orderedAssign(P, pose, options.starts); };
    const std::function<std::vector<int>(const Pose &)> step = ordered ? std::function<std::vector<int>(const Pose &)>(cheap)
                                                                      : std::function<std::vector<int>(const Pose &)>(exact);
    const auto explore = [&](std::vector<int> slotOf) {
        if (!seen.insert(slotOf).second)
            return;
        Pose pose = solvePose(P, slotOf, nullptr, kSearchTolerance, kSearchIterations);
        double value = evaluate(P, slotOf, pose);
        for (int round = 0; round < kAlternations; ++round) {
            std::vector<int> next = step(pose);
            if (next.size() != n)
                break;
            const double assigned = evaluate(P, next, pose);
            if (!(assigned < value - kRelativeEps * P.scale * static_cast<double>(n)))
                break;
            const bool known = !seen.insert(next).second;
            slotOf = std::move(next);
            pose = solvePose(P, slotOf, &pose, kSearchTolerance, kSearchIterations);
            value = std::min(assigned, evaluate(P, slotOf, pose));
            if (known)
                break; // its continuation was explored from where it was first met
        }
        if (value < bestValue) {
            bestValue = value;
            bestSlots = slotOf;
            bestPose = pose;
        }
    };
    for (const std::vector<int> &start : initial)
        explore(start);
    for (const Pose &pose : initialPoses)
        if (std::vector<int> a = step(pose); a.size() == n)
            explore(std::move(a));
    // Polish the winner's pose, and let the exact assignment react (few rounds on large sets:
    // each is an O(n³) Hungarian).
    const int polishRounds = n > kFewPolishRoundsAbove ? 3 : kAlternations;
    for (int round = 0; round < polishRounds && !bestSlots.empty(); ++round) {
        bestPose = solvePose(P, bestSlots, &bestPose, kRelativeEps, kPolishIterations);
        const double value = evaluate(P, bestSlots, bestPose);
        std::vector<int> next = assignFor(P, bestPose);
        if (next.size() != n || !(evaluate(P, next, bestPose) < value - kRelativeEps * P.scale * static_cast<double>(n)))
            break;
        bestSlots = std::move(next);
    }
    if (bestSlots.size() != n)
        return best; // not ok
    best.slotOfRobot = bestSlots;
    best.pose = bestPose;
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d t = toV(bestPose.c + bestPose.v * slots[static_cast<size_t>(bestSlots[i])]);
        best.targets.push_back(t);
        const double d = (t - robots[i]).norm();
        best.total += d;
        best.max = std::max(best.max, d);
    }
    best.ok = true;
    return best;
}

} // namespace ssl::ai
