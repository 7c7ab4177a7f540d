// A live match in the window: the Match menu's entry starts the match
// scenario with an opponent engine and the simulator referee; the referee
// dock shows what the referee says and its buttons reach the engines.
#include "EngineController.h"
#include "GuiOptions.h"
#include "MainWindow.h"
#include "widgets/referee/RefereePanel.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QPushButton>
#include <QStandardPaths>
#include <QtTest>

using namespace ssl;
using Command = net::RefereeState::Command;

class TestMainWindowMatch : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("ssl-station-match-test"));
    }

    void liveMatchWithTheRefereeDock()
    {
        app::MainWindow w;
        w.show();
        w.startMatch(loop::Playbook::Baseline, false);
        QVERIFY(w.refereeDock()->isVisible());
        QCOMPARE(w.engine()->matchOpponent(), std::optional<loop::Playbook>(loop::Playbook::Baseline));
        // The referee calls STOP, then blue's kickoff: the engine's snapshots carry it, the dock shows it.
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->referee, 10000);
        QCOMPARE(w.engine()->latest()->truth->robots.size(), size_t(12)); // 6 + 6 in one simulator
        QTRY_VERIFY_WITH_TIMEOUT(w.refereePanel()->commandText().startsWith("PREPARE_KICKOFF_BLUE"), 15000);
        QVERIFY(w.refereePanel()->automaticBox()->isChecked());
        QCOMPARE(w.refereePanel()->scoreText(), QStringLiteral("0 : 0"));
        // The window's own engine plays our team with the match AI (not the
        // operator's idle playbook): a play for the kickoff, a role per robot.
        QCOMPARE(w.engine()->playbook(), loop::Playbook::Station);
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->latest()->playbook, loop::Playbook::Station, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->play != ai::PlayKind::None, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(
            [&] {
                const auto s = w.engine()->latest();
                int withRole = 0;
                for (const auto &r : s->robots)
                    withRole += r.task == loop::TaskKind::Play && r.role != ai::Role::None ? 1 : 0;
                return withRole == 6;
            }(),
            10000);
        // HALT from the dock reaches the engine.
        w.refereePanel()->button(Command::Halt)->click();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->referee->command == Command::Halt, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->latest()->mode, GameMode::Halted, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.refereePanel()->commandText().startsWith("HALT"), 5000);
        // A goal by hand counts and calls the other team's kickoff.
        w.refereePanel()->goalButton()->click(); // for blue (the default)
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->latest()->referee->blue.score, 1, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->referee->nextCommand == Command::PrepareKickoffYellow, 5000);
    }

    void guiOptionsForAMatch()
    {
        QString why;
        auto o = app::GuiOptions::parse({"ssl-station", "gui", "--match", "baseline", "--division", "a"}, &why);
        QVERIFY2(o, qPrintable(why));
        QCOMPARE(*o->match, loop::Playbook::Baseline);
        QVERIFY(o->divisionA);
        QVERIFY(!app::GuiOptions::parse({"ssl-station", "gui", "--match", "tigers"}, &why));
        QVERIFY(why.contains("--match must be baseline or station"));
        QVERIFY(!app::GuiOptions::parse({"ssl-station", "gui", "--division", "a"}, &why));
        QVERIFY(why.contains("--division is for --match"));
    }
};

QTEST_MAIN(TestMainWindowMatch)
#include "tst_mainwindowmatch.moc"
