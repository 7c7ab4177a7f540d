#include "widgets/formation/FormationPickerPanel.h"

#include <QDir>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <numeric>

using namespace ssl;
using namespace ssl::widgets;
using namespace ssl::ai;

namespace {
// Thesis Table 5.2 in metres (the scenario file's field coordinates).
std::vector<FormationRobot> thesisRobots()
{
    return {{1, {-2.48, -2.385}}, {2, {-1.86, -0.825}}, {3, {-0.91, 0.565}}, {4, {0.57, -1.195}}, {5, {2.48, 2.385}}};
}

const FormationPreview *find(const std::vector<FormationPreview> &ps, const std::string &m)
{
    for (const auto &p : ps)
        if (p.result.method == m)
            return &p;
    return nullptr;
}
} // namespace

class TestFormationPickerPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init()
    {
        m_panel = std::make_unique<FormationPickerPanel>();
        m_panel->resize(1100, 640);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    }
    void cleanup() { m_panel.reset(); }

    void comparesEveryMethod()
    {
        QSignalSpy previews(m_panel.get(), &FormationPickerPanel::previewsChanged);
        m_panel->setRobots(thesisRobots());
        QVERIFY(previews.count() >= 1);
        QCOMPARE(m_panel->metricsTable()->rowCount(), 6); // line: six methods
        const auto &ps = m_panel->previews();
        const FormationPreview *h = find(ps, "heuristic");
        QVERIFY(h);
        // Table 5.3's 427.16 units are centimetres: 4.2716 m.
        QVERIFY(std::abs(h->result.totalDisplacement - 4.2716) < 1e-3);
        QCOMPARE(h->robotIds, (std::vector<int>{1, 2, 3, 4, 5}));
        const FormationPreview *o = find(ps, "optimal_spaced");
        QVERIFY(o && o->result.totalDisplacement <= h->result.totalDisplacement);
        QVERIFY(o->result.minSpacing >= 0.22 - 1e-9); // 2R + 0.04 by default
        QVERIFY(o->timeToFormation > 0); // a collision-free plan exists
        const auto last = previews.last().first().value<std::vector<FormationPreview>>();
        QCOMPARE(last.size(), ps.size());

        m_panel->setSelectedRobots({1, 3, 5});
        QCOMPARE(m_panel->previews().front().robotIds, (std::vector<int>{1, 3, 5}));
        m_panel->setShape(FormationPickerPanel::Shape::Circle);
        QCOMPARE(m_panel->metricsTable()->rowCount(), 5);
        m_panel->setMethodChecked("brute_force", false);
        QCOMPARE(m_panel->metricsTable()->rowCount(), 4);
        m_panel->setSelectedRobots({1, 3});
        QVERIFY(m_panel->metricsTable()->item(0, 1)->text().contains("at least 3"));
    }

    void templatesAndCustomPoints()
    {
        m_panel->setRobots(thesisRobots());
        QVERIFY(m_panel->loadTemplate("wedge-5"));
        QCOMPARE(m_panel->shape(), FormationPickerPanel::Shape::Template);
        QCOMPARE(m_panel->metricsTable()->rowCount(), 2);
        QVERIFY(!m_panel->loadTemplate("/nonexistent/t.json"));
        QVERIFY(m_panel->statusText().contains("cannot open"));
        m_panel->recompute();
        QCOMPARE(m_panel->previews().size(), size_t(2)); // the wedge is kept

        // Custom points: the robots' own positions, shuffled; as drawn needs no move.
        Points2 drawn;
        for (const int i : {3, 0, 4, 2, 1})
            drawn.push_back(thesisRobots()[static_cast<size_t>(i)].position_m);
        m_panel->setCustomPoints(drawn);
        m_panel->setShape(FormationPickerPanel::Shape::Custom);
        QCOMPARE(m_panel->metricsTable()->rowCount(), 3);
        const FormationPreview *a = find(m_panel->previews(), "as_drawn");
        QVERIFY(a && a->result.totalDisplacement < 1e-12);
        QVERIFY(find(m_panel->previews(), "optimal_spaced")->result.totalDisplacement < 1e-6);
    }

    void executeAndCancel()
    {
        m_panel->setRobots(thesisRobots());
        m_panel->setShape(FormationPickerPanel::Shape::Circle);
        QSignalSpy executed(m_panel.get(), &FormationPickerPanel::executeRequested);
        QSignalSpy cancelled(m_panel.get(), &FormationPickerPanel::cancelRequested);
        m_panel->setChosenMethod("optimal_spaced");
        m_panel->execute();
        QCOMPARE(executed.count(), 1);
        const auto intent = executed.first().first().value<FormationIntent>();
        QCOMPARE(intent.method, std::string("optimal_spaced"));
        // The request, not a plan: the engine plans it from the tracked state.
        QVERIFY(intent.kind == FormationKind::Circle);
        QCOMPARE(intent.robots.size(), size_t(5));
        for (size_t i = 0; i < 5; ++i)
            QVERIFY(intent.robots[i] == (RobotId{Team::Blue, thesisRobots()[i].id}));
        // The preview it was checked against is the engine's own function on the panel's positions.
        const FormationPreview *chosen = find(m_panel->previews(), "optimal_spaced");
        QVERIFY(chosen && chosen->plan.collisionFree);
        QCOMPARE(chosen->plan.trajectories.size(), size_t(5));
        for (size_t i = 0; i < 5; ++i) {
            QVERIFY((chosen->plan.trajectories[i].positionAt(0) - thesisRobots()[i].position_m).norm() < 1e-12);
            QVERIFY((chosen->plan.trajectories[i].positionAt(chosen->timeToFormation) - chosen->result.targets[i]).norm() < 1e-9);
        }
        // The thesis's brute force stacks robots closer than two radii: no safe plan, no intent.
        m_panel->setChosenMethod("exact");
        m_panel->execute();
        const FormationPreview *e = find(m_panel->previews(), "exact");
        if (e->result.minSpacing < 0.2) {
            QCOMPARE(executed.count(), 1);
            QVERIFY(m_panel->statusText().contains("Not executed"));
        }
        m_panel->cancel();
        QCOMPARE(cancelled.count(), 1);
    }

    void screenshot()
    {
        m_panel->setRobots(thesisRobots());
        m_panel->setShape(FormationPickerPanel::Shape::Circle);
        QTest::qWait(50);
        const QPixmap shot = m_panel->grab();
        QVERIFY(!shot.isNull());
        QCOMPARE(shot.size(), m_panel->size());
        // SSL_SCREENSHOT_DIR=docs/images refreshes the README's picture.
        const QString dir = qEnvironmentVariable("SSL_SCREENSHOT_DIR");
        QTemporaryDir tmp;
        const QString path = QDir(dir.isEmpty() ? tmp.path() : dir).filePath("formation-panel.png");
        QVERIFY(shot.save(path));
    }

private:
    std::unique_ptr<FormationPickerPanel> m_panel;
};

QTEST_MAIN(TestFormationPickerPanel)
#include "tst_formationpickerpanel.moc"
