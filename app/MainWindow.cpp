#include "MainWindow.h"

#include "EngineController.h"
#include "controller/ControllerDesignPanel.h"
#include "field/FieldView.h"
#include "sim/ScenarioFile.h"
#include "status/RobotStatusPanel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>

namespace ssl::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_engine(new EngineController(this))
    , m_fieldView(new widgets::FieldView)
    , m_robotStatus(new widgets::RobotStatusPanel)
    , m_controllerDesign(new widgets::ControllerDesignPanel)
{
    setWindowTitle(tr("ssl-station"));
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
    setCentralWidget(m_fieldView);

    auto *status = new QDockWidget(tr("Robots"), this);
    status->setObjectName(QStringLiteral("robotStatusDock"));
    status->setWidget(m_robotStatus);
    addDockWidget(Qt::BottomDockWidgetArea, status);

    auto *design = new QDockWidget(tr("Controller design (wheel speed loop)"), this);
    design->setObjectName(QStringLiteral("controllerDesignDock"));
    design->setWidget(m_controllerDesign);
    addDockWidget(Qt::RightDockWidgetArea, design);
    design->hide(); // View menu; the field is what a match needs first

    connect(m_engine, &EngineController::snapshotUpdated, this, &MainWindow::onSnapshot);
    connect(m_engine, &EngineController::message, this, [this](const QString &m) { statusBar()->showMessage(m, 5000); });
    connect(m_fieldView, &widgets::FieldView::goToRequested, this,
            [this](RobotId r, double x, double y, std::optional<double> heading) {
                m_engine->setIntent(loop::GoToIntent{r, {{x, y}, heading}});
            });
    connect(m_fieldView, &widgets::FieldView::placeRobotRequested, m_engine, &EngineController::placeRobot);
    connect(m_fieldView, &widgets::FieldView::placeBallRequested, m_engine, &EngineController::placeBall);
    connect(m_fieldView, &widgets::FieldView::manualDriveRequested, this,
            [this](RobotId r, double vx, double vy, double w) { m_engine->setIntent(loop::ManualDriveIntent{r, vx, vy, w}); });
    connect(m_fieldView, &widgets::FieldView::robotSelected, this, [this](RobotId r) {
        statusBar()->showMessage(tr("%1 %2 selected: click the field to send it there (drag to set its heading), "
                                    "W A S D / Q E to drive it by hand")
                                     .arg(teamName(r.team))
                                     .arg(r.id),
                                 8000);
    });
    connect(m_robotStatus, &widgets::RobotStatusPanel::robotActivated, m_fieldView,
            [this](RobotId r) { m_fieldView->selectRobot(r); });

    buildToolbar();
    buildMenus();
    buildStatusBar();

    resize(1500, 950);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());

    const QString last = settings.value(QStringLiteral("scenario/last")).toString();
    if (last.isEmpty() || !openScenario(last))
        startDemo();
}

MainWindow::~MainWindow()
{
    m_engine->shutdown();
}

void MainWindow::startDemo()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario) {
        statusBar()->showMessage(load.error);
        return;
    }
    m_engine->startSimulation(*load.scenario);
    // The thesis's two robots patrol their halves; the operator takes over
    // by clicking one.
    m_engine->setIntent(loop::PatrolIntent{{Team::Blue, 0},
                                           {{{-1.8, -1.2}, 0.0}, {{-0.4, -1.2}, 0.5 * kPi}, {{-0.4, -0.3}, kPi}, {{-1.8, -0.3}, std::nullopt}}});
    m_engine->setIntent(loop::PatrolIntent{{Team::Blue, 1},
                                           {{{0.4, 0.4}, std::nullopt}, {{1.8, 0.4}, 0.5 * kPi}, {{1.8, 1.3}, kPi}, {{0.4, 1.3}, std::nullopt}}});
    statusBar()->showMessage(tr("Simulator: the thesis's test bed, two robots patrolling. Click a robot, then the "
                                "field, to send it somewhere; Space is HALT."),
                             10000);
}

bool MainWindow::openScenario(const QString &path, QString *error)
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(path);
    if (!load.scenario) {
        if (error)
            *error = load.error;
        statusBar()->showMessage(load.error, 10000);
        return false;
    }
    m_engine->startSimulation(*load.scenario);
    QSettings().setValue(QStringLiteral("scenario/last"), path);
    setWindowTitle(tr("ssl-station — %1").arg(load.scenario->name));
    return true;
}

void MainWindow::buildToolbar()
{
    QToolBar *bar = addToolBar(tr("Match"));
    bar->setObjectName(QStringLiteral("matchToolbar"));

    auto *halt = new QAction(tr("HALT"), this);
    halt->setShortcut(Qt::Key_Space);
    halt->setShortcutContext(Qt::ApplicationShortcut);
    halt->setToolTip(tr("Stop every robot now (Space)"));
    connect(halt, &QAction::triggered, m_engine, &EngineController::halt);
    bar->addAction(halt);
    if (auto *b = qobject_cast<QToolButton *>(bar->widgetForAction(halt)))
        b->setStyleSheet(QStringLiteral("QToolButton { background: #d22; color: white; font-weight: bold; "
                                        "font-size: 16px; padding: 6px 18px; border-radius: 4px; }"));
    auto *stop = bar->addAction(tr("STOP"), m_engine, &EngineController::stopGame);
    stop->setShortcut(QKeySequence(tr("Ctrl+Space")));
    stop->setToolTip(tr("Keep tasks, but under 1.5 m/s (Ctrl+Space)"));
    auto *go = bar->addAction(tr("Resume"), m_engine, &EngineController::resume);
    go->setShortcut(QKeySequence(tr("Ctrl+R")));
    go->setToolTip(tr("Back to normal play (Ctrl+R)"));
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" Source ")));
    m_sourceBox = new QComboBox;
    m_sourceBox->addItem(tr("Simulator (detections)"));
    bar->addWidget(m_sourceBox);
    bar->addWidget(new QLabel(tr(" Sink ")));
    m_sinkBox = new QComboBox;
    m_sinkBox->addItems({tr("Simulator radio"), tr("None")});
    connect(m_sinkBox, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        m_engine->setSink(i == 0 ? EngineController::Sink::Simulator : EngineController::Sink::None);
    });
    bar->addWidget(m_sinkBox);
    bar->addSeparator();

    m_pauseAction = bar->addAction(tr("Pause"));
    m_pauseAction->setCheckable(true);
    m_pauseAction->setShortcut(QKeySequence(tr("Ctrl+P")));
    connect(m_pauseAction, &QAction::toggled, m_engine, &EngineController::setSimPaused);
    auto *step = bar->addAction(tr("Step"), this, [this] {
        m_pauseAction->setChecked(true);
        m_engine->stepSim();
    });
    step->setShortcut(QKeySequence(tr("Ctrl+.")));
    bar->addWidget(new QLabel(tr(" Speed ")));
    m_speedBox = new QDoubleSpinBox;
    m_speedBox->setRange(0.05, 20.0);
    m_speedBox->setSingleStep(0.25);
    m_speedBox->setValue(1.0);
    m_speedBox->setSuffix(QStringLiteral(" ×"));
    connect(m_speedBox, qOverload<double>(&QDoubleSpinBox::valueChanged), m_engine, &EngineController::setSimSpeed);
    bar->addWidget(m_speedBox);
    bar->addAction(tr("Reset"), m_engine, &EngineController::resetSim);
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("Open s&cenario…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), QString(), tr("Scenarios (*.json)"));
        QString error;
        if (!path.isEmpty() && !openScenario(path, &error))
            QMessageBox::warning(this, tr("Scenario not loaded"), error);
    });
    file->addAction(tr("Thesis test bed (demo)"), this, [this] {
        QSettings().remove(QStringLiteral("scenario/last"));
        startDemo();
    });
    file->addSeparator();
    file->addAction(tr("&Open motor config…"), m_controllerDesign, &widgets::ControllerDesignPanel::openConfigDialog,
                    QKeySequence::Open);
    file->addAction(tr("&Save motor config…"), m_controllerDesign, &widgets::ControllerDesignPanel::saveConfigDialog,
                    QKeySequence::Save);
    file->addAction(tr("&Import step response CSV…"), m_controllerDesign,
                    &widgets::ControllerDesignPanel::importStepCsvDialog, QKeySequence(tr("Ctrl+I")));
    file->addSeparator();
    file->addAction(tr("Export step &plot…"), m_controllerDesign, &widgets::ControllerDesignPanel::exportPlotDialog,
                    QKeySequence(tr("Ctrl+E")));
    file->addAction(tr("Export step &data (CSV)…"), m_controllerDesign,
                    &widgets::ControllerDesignPanel::exportDataDialog);
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        view->addAction(dock->toggleViewAction());
    view->addAction(tr("Fit field"), m_fieldView, &widgets::FieldView::fitField, QKeySequence(tr("Ctrl+0")));

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About ssl-station"), this, [this] {
        QMessageBox::about(this, tr("About ssl-station"),
                           tr("<b>ssl-station %1</b><p>Control station for a RoboCup Small Size League team.</p>"
                              "<p>Headless: <code>ssl-station --help</code></p>")
                               .arg(QStringLiteral(SSL_STATION_VERSION)));
    });
}

void MainWindow::buildStatusBar()
{
    m_modeLabel = new QLabel;
    m_rateLabel = new QLabel;
    m_loopLabel = new QLabel;
    m_latencyLabel = new QLabel;
    for (QLabel *l : {m_modeLabel, m_rateLabel, m_loopLabel, m_latencyLabel})
        statusBar()->addPermanentWidget(l);
}

void MainWindow::onSnapshot(const loop::WorldSnapshotPtr &s)
{
    m_fieldView->setSnapshot(s);
    m_robotStatus->setSnapshot(s);
    m_modeLabel->setText(s->mode == loop::GameMode::Halted    ? tr("<b style='color:#d22'>HALTED</b>")
                         : s->mode == loop::GameMode::Stopped ? tr("<b style='color:#b80'>STOP</b>")
                                                              : tr("running"));
    m_rateLabel->setText(tr("%1 fps").arg(s->frameRate_hz, 0, 'f', 0));
    m_loopLabel->setText(tr("loop %1 µs").arg(s->timings.total_us, 0, 'f', 0));
    m_latencyLabel->setText(tr("latency p50 %1 ms, p99 %2 ms")
                                .arg(s->latency.p50_s * 1e3, 0, 'f', 2)
                                .arg(s->latency.p99_s * 1e3, 0, 'f', 2));
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

} // namespace ssl::app
