// Role assignment by cost with hysteresis: the optimum against brute force,
// no flicker between two robots about equally far under vision noise, and
// a switch once one is clearly better.
#include "ai/roles/RoleAssigner.h"

#include <QtTest>

#include <algorithm>
#include <numeric>
#include <random>

using namespace ssl;
using namespace ssl::ai;

class TestRoleAssigner : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // Without history the assignment is the minimum-cost one (all permutations tried).
    void optimalAgainstBruteForce()
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.0, 5.0);
        for (int trial = 0; trial < 50; ++trial) {
            const int robots = 5, slotsN = 4;
            std::vector<RobotId> ids;
            for (int i = 0; i < robots; ++i)
                ids.push_back({Team::Blue, i});
            std::vector<RoleAssigner::Slot> slots(slotsN, {Role::Supporter, 1.0, std::nullopt});
            slots[0] = {Role::Attacker, 2.0, std::nullopt};
            Eigen::MatrixXd cost(robots, slotsN);
            for (int i = 0; i < robots; ++i)
                for (int j = 0; j < slotsN; ++j)
                    cost(i, j) = u(rng);
            RoleAssigner a;
            const auto got = a.assign(ids, slots, cost);
            double gotCost = 0.0;
            for (int i = 0; i < robots; ++i)
                if (got[size_t(i)] >= 0)
                    gotCost += slots[size_t(got[size_t(i)])].weight * cost(i, got[size_t(i)]);
            // Brute force over which robot takes each slot.
            std::vector<int> perm(robots);
            std::iota(perm.begin(), perm.end(), 0);
            double best = 1e9;
            do {
                double c = 0.0;
                for (int j = 0; j < slotsN; ++j)
                    c += slots[size_t(j)].weight * cost(perm[size_t(j)], j);
                best = std::min(best, c);
            } while (std::next_permutation(perm.begin(), perm.end()));
            QVERIFY2(std::abs(gotCost - best) < 1e-9, qPrintable(QStringLiteral("trial %1: %2 vs %3").arg(trial).arg(gotCost).arg(best)));
        }
    }

    // Two robots 1.00 s and 1.05 s from the ball, ±0.1 s of noise each frame:
    // whoever got the attacker first keeps it for all 600 frames.
    void noFlickerUnderNoise()
    {
        std::mt19937 rng(11);
        std::normal_distribution<double> noise(0.0, 0.1);
        const std::vector<RobotId> ids{{Team::Blue, 1}, {Team::Blue, 2}};
        const std::vector<RoleAssigner::Slot> slots{{Role::Attacker, 2.0, std::nullopt}, {Role::Supporter, 1.0, std::nullopt}};
        RoleAssigner a;
        int switches = 0;
        int lastAttacker = -1;
        for (int frame = 0; frame < 600; ++frame) {
            Eigen::MatrixXd cost(2, 2);
            cost << 1.0 + noise(rng), 2.0, 1.05 + noise(rng), 2.0;
            const auto got = a.assign(ids, slots, cost);
            const int attacker = got[0] == 0 ? 0 : 1;
            if (lastAttacker >= 0 && attacker != lastAttacker)
                ++switches;
            lastAttacker = attacker;
        }
        QCOMPARE(switches, 0);
        // Without hysteresis the same noise swaps them often (the check can fail).
        rng.seed(11);
        int plainSwitches = 0;
        lastAttacker = -1;
        for (int frame = 0; frame < 600; ++frame) {
            const double c0 = 1.0 + noise(rng), c1 = 1.05 + noise(rng);
            const int attacker = c0 <= c1 ? 0 : 1;
            if (lastAttacker >= 0 && attacker != lastAttacker)
                ++plainSwitches;
            lastAttacker = attacker;
        }
        QVERIFY(plainSwitches > 50);
    }

    // One robot becomes clearly nearer: it takes over. Both robots keep
    // their own slot's margin, so a swap needs 2 × kSwitchMargin_s (0.8 s) in all.
    void switchesWhenClearlyBetter()
    {
        const std::vector<RobotId> ids{{Team::Blue, 1}, {Team::Blue, 2}};
        const std::vector<RoleAssigner::Slot> slots{{Role::Attacker, 1.0, std::nullopt}, {Role::Supporter, 1.0, std::nullopt}};
        RoleAssigner a;
        Eigen::MatrixXd cost(2, 2);
        cost << 1.0, 1.0, 1.2, 1.0;
        QCOMPARE(a.assign(ids, slots, cost)[0], 0);
        QCOMPARE(a.roleOf(ids[0]), Role::Attacker);
        // Robot 2 is now 0.5 s better: within the margin, nothing changes …
        cost << 1.7, 1.0, 1.2, 1.0;
        QCOMPARE(a.assign(ids, slots, cost)[0], 0);
        // … 1.0 s better: it takes the attacker.
        cost << 2.2, 1.0, 1.2, 1.0;
        QCOMPARE(a.assign(ids, slots, cost)[1], 0);
        QCOMPARE(a.roleOf(ids[1]), Role::Attacker);
    }

    // Fewer robots than slots: the first (most important) slots are filled.
    void fewerRobotsFillThePrioritySlots()
    {
        const std::vector<RobotId> ids{{Team::Blue, 3}};
        const std::vector<RoleAssigner::Slot> slots{{Role::Attacker, 1.0, std::nullopt}, {Role::Defender, 1.0, std::nullopt}, {Role::Supporter, 1.0, std::nullopt}};
        Eigen::MatrixXd cost(1, 3);
        cost << 5.0, 0.1, 0.1;
        RoleAssigner a;
        QCOMPARE(a.assign(ids, slots, cost)[0], 0);
    }

    // Two supporters share a role: the hysteresis holds for a place, not
    // just the role. A at P1 (1.0 s) and B at P2 (1.0 s) as assigned; then
    // noise makes the swap 0.3 s cheaper overall (2.0 s against 2.3 s) —
    // within twice the margin (0.8 s), so each keeps its place. By role
    // alone both would get the bonus on both slots and swap.
    void supportersKeepTheirPlaces()
    {
        const std::vector<RobotId> ids{{Team::Blue, 1}, {Team::Blue, 2}};
        const Eigen::Vector2d p1(1.0, 1.0), p2(1.0, -1.0);
        const std::vector<RoleAssigner::Slot> slots{{Role::Supporter, 1.0, p1}, {Role::Supporter, 1.0, p2}};
        RoleAssigner a;
        Eigen::MatrixXd cost(2, 2);
        cost << 1.0, 1.1, 1.1, 1.0;
        QCOMPARE(a.assign(ids, slots, cost), (std::vector<int>{0, 1}));
        cost << 1.15, 1.0, 1.0, 1.15;
        QCOMPARE(a.assign(ids, slots, cost), (std::vector<int>{0, 1}));
        // The same slots listed the other way round: the places decide, not the order.
        const std::vector<RoleAssigner::Slot> swapped{slots[1], slots[0]};
        Eigen::MatrixXd costSwapped(2, 2);
        costSwapped << 1.0, 1.15, 1.15, 1.0;
        QCOMPARE(a.assign(ids, swapped, costSwapped), (std::vector<int>{1, 0}));
        // A place that moved by more than kSamePlace_m is a new one: no bonus, the cheaper way wins.
        const std::vector<RoleAssigner::Slot> moved{{Role::Supporter, 1.0, p1 + Eigen::Vector2d(0.5, 0.0)},
                                                    {Role::Supporter, 1.0, p2 + Eigen::Vector2d(0.5, 0.0)}};
        cost << 1.15, 1.0, 1.0, 1.15;
        QCOMPARE(a.assign(ids, moved, cost), (std::vector<int>{1, 0}));
    }
};

QTEST_APPLESS_MAIN(TestRoleAssigner)
#include "tst_roleassigner.moc"
