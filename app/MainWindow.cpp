#include "MainWindow.h"

#include "ClockReport.h"

#include "EngineController.h"
#include "GuiOptions.h"
#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/controller/WheelTestPanel.h"
#include "widgets/field/FieldView.h"
#include "widgets/formation/FormationPickerPanel.h"
#include "widgets/log/LogPlayerPanel.h"
#include "net/LogPlayer.h"
#include "widgets/vision/CameraTuningPanel.h"
#include "sim/ScenarioFile.h"
#include "widgets/status/RobotStatusPanel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QInputDialog>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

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
    , m_wheelTest(new widgets::WheelTestPanel(m_controllerDesign))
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

    // The wheel workflow on a robot (step test, gains, verify), next to the design.
    auto *wheel = new QDockWidget(tr("Wheel test (step, gains, verify)"), this);
    wheel->setObjectName(QStringLiteral("wheelTestDock"));
    wheel->setWidget(m_wheelTest);
    addDockWidget(Qt::RightDockWidgetArea, wheel);
    tabifyDockWidget(design, wheel);
    wheel->hide();
    connect(m_wheelTest, &widgets::WheelTestPanel::wheelRequest, m_engine, &EngineController::wheelTest);
    m_engine->setRobotConfigFolder(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                   QStringLiteral("/robots"));
    connect(m_engine, &EngineController::wheelTestUpdated, m_wheelTest, &widgets::WheelTestPanel::setReport);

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

    buildCameraDock();
    buildFormationDock();
    buildLogDock();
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
    m_demo = true;
    restart(*load.scenario);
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
    m_demo = false;
    restart(*load.scenario);
    QSettings().setValue(QStringLiteral("scenario/last"), path);
    setWindowTitle(tr("ssl-station — %1").arg(load.scenario->name));
    return true;
}

void MainWindow::setOurTeam(Team team)
{
    if (m_teamBox)
        setComboSilently(m_teamBox, static_cast<int>(team));
    m_engine->setOurTeam(team);
    if (m_formationPicker)
        m_formationPicker->setTeam(team);
    statusBar()->showMessage(tr("Playing %1: only %1 robots get commands").arg(teamName(team)), 5000);
}

void MainWindow::restart(const sim::Scenario &scenario)
{
    const auto source = m_shownSource == SourceKind::SimCameras ? EngineController::Source::SimCameras
                                                                 : EngineController::Source::SimDetections;
    try {
        m_engine->startSimulation(scenario, source);
    } catch (const std::exception &e) {
        statusBar()->showMessage(tr("Cameras not started: %1").arg(QString::fromUtf8(e.what())), 10000);
        m_engine->startSimulation(scenario, EngineController::Source::SimDetections);
    }
    // The simulator comes with its radio; "none" stays none, and a grSim or
    // XBee sink (a live-source choice) falls back to the simulator's radio.
    if (m_shownSink == SinkKind::None)
        m_engine->setSink(EngineController::Sink::None);
    showSinkSpec(m_engine->sinkSpec());
    // A scenario may say which team the station plays.
    if (m_teamBox)
        setComboSilently(m_teamBox, static_cast<int>(m_engine->ourTeam()));
    if (m_formationPicker)
        m_formationPicker->setTeam(m_engine->ourTeam());
    if (m_cameraBox) {
        m_cameraBox->clear();
        for (int id : m_engine->cameraIds())
            m_cameraBox->addItem(tr("Camera %1").arg(id), id);
    }
    if (m_cameraTuning)
        m_cameraTuning->setField(scenario.field);
}

void MainWindow::setComboSilently(QComboBox *box, int itemData)
{
    const QSignalBlocker block(box);
    box->setCurrentIndex(box->findData(itemData));
}

void MainWindow::showSinkSpec(const QString &spec)
{
    const SinkKind kind = spec == QLatin1String("simulator")        ? SinkKind::Simulator
                          : spec == QLatin1String("none")           ? SinkKind::None
                          : spec.startsWith(QLatin1String("grsim")) ? SinkKind::GrSim
                                                                    : SinkKind::Radio;
    if (m_sinkBox)
        setComboSilently(m_sinkBox, static_cast<int>(kind));
    m_shownSink = kind;
}

bool MainWindow::startLiveSource(const QString &spec, const QString &calibration, QString *error)
{
    QString sink = m_engine->sinkSpec();
    if (sink == QLatin1String("simulator"))
        sink = QStringLiteral("none");
    loop::PortFactory::SourceOptions options;
    options.calibrationPath = calibration;
    QString why;
    if (!m_engine->startLive(spec, sink, options, {}, &why)) {
        statusBar()->showMessage(tr("Source not changed: %1").arg(why), 10000);
        if (error)
            *error = why;
        return false;
    }
    showSinkSpec(sink);
    // The Source combo names what runs now, however it was chosen.
    const SourceKind kind = spec.startsWith(QLatin1String("camera:"))      ? SourceKind::Camera
                            : spec.startsWith(QLatin1String("ssl-vision")) ? SourceKind::SslVision
                                                                           : SourceKind::Log;
    if (m_sourceBox)
        setComboSilently(m_sourceBox, static_cast<int>(kind));
    m_shownSource = kind;
    if (m_cameraBox)
        m_cameraBox->clear();
    return true;
}

bool MainWindow::selectSink(const QString &spec, QString *error)
{
    QString why;
    if (!m_engine->setSinkSpec(spec, &why)) {
        statusBar()->showMessage(tr("Sink not changed: %1").arg(why), 10000);
        if (error)
            *error = why;
        showSinkSpec(m_engine->sinkSpec());
        return false;
    }
    showSinkSpec(spec);
    statusBar()->showMessage(tr("Sink: %1").arg(spec), 5000);
    return true;
}

void MainWindow::selectSource(SourceKind kind)
{
    if (m_sourceBox && m_sourceBox->currentData().toInt() != static_cast<int>(kind)) {
        m_sourceBox->setCurrentIndex(m_sourceBox->findData(static_cast<int>(kind))); // its signal restarts
        return;
    }
    if (kind != SourceKind::SimDetections && kind != SourceKind::SimCameras) {
        // Live and replayed sources: ask for the spec, then start; Cancel or
        // a bad spec leaves the combo (and the loop) as they were.
        QSettings settings;
        QString spec, calibration;
        bool ok = false;
        if (kind == SourceKind::Camera) {
            const QString camera = QInputDialog::getText(
                this, tr("Camera"), tr("Camera: index, /dev/videoN, video file, image folder, pattern or URL"),
                QLineEdit::Normal, settings.value(QStringLiteral("source/camera"), QStringLiteral("0")).toString(), &ok);
            if (ok && !camera.isEmpty()) {
                calibration = QFileDialog::getOpenFileName(
                    this, tr("Camera calibration"), settings.value(QStringLiteral("source/calibration")).toString(),
                    tr("Calibration (*.json);;All files (*)"));
                ok = !calibration.isEmpty();
                spec = QStringLiteral("camera:") + camera;
                settings.setValue(QStringLiteral("source/camera"), camera);
                if (ok)
                    settings.setValue(QStringLiteral("source/calibration"), calibration);
            }
        } else if (kind == SourceKind::SslVision) {
            const QString address = QInputDialog::getText(
                this, tr("SSL-Vision"), tr("Listen on ADDR:PORT (multicast group or unicast; grSim: port 10020)"),
                QLineEdit::Normal,
                settings.value(QStringLiteral("source/sslVision"), QStringLiteral("224.5.23.2:10006")).toString(), &ok);
            spec = address.isEmpty() ? QStringLiteral("ssl-vision") : QStringLiteral("ssl-vision:") + address;
            if (ok)
                settings.setValue(QStringLiteral("source/sslVision"), address);
        } else {
            const QString file = QFileDialog::getOpenFileName(this, tr("Match log"),
                                                              settings.value(QStringLiteral("source/log")).toString(),
                                                              tr("Match logs (*.log *.log.gz);;All files (*)"));
            ok = !file.isEmpty();
            spec = QStringLiteral("log:") + file;
            if (ok)
                settings.setValue(QStringLiteral("source/log"), file);
        }
        if (!ok || !startLiveSource(spec, calibration)) {
            setComboSilently(m_sourceBox, static_cast<int>(m_shownSource));
            return;
        }
        m_shownSource = kind;
        return;
    }
    m_shownSource = kind;
    const sim::Scenario scenario = m_engine->scenario();
    if (m_demo)
        startDemo();
    else
        restart(scenario);
}

void MainWindow::buildCameraDock()
{
    auto *box = new QWidget;
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    m_cameraBox = new QComboBox;
    m_cameraBox->setToolTip(tr("The camera shown (sources: Simulator cameras + vision, or Camera…)"));
    layout->addWidget(m_cameraBox);
    m_cameraTuning = new widgets::CameraTuningPanel;
    layout->addWidget(m_cameraTuning, 1);
    m_cameraDock = new QDockWidget(tr("Camera and colour thresholds"), this);
    m_cameraDock->setObjectName(QStringLiteral("cameraDock"));
    m_cameraDock->setWidget(box);
    addDockWidget(Qt::RightDockWidgetArea, m_cameraDock);
    m_cameraDock->hide();
    connect(m_cameraTuning, &widgets::CameraTuningPanel::thresholdsChanged, m_engine, &EngineController::setThresholds);
    // A calibration fitted in the panel is for the camera it shows.
    connect(m_cameraTuning, &widgets::CameraTuningPanel::calibrationChanged, this,
            [this](int, const vision::CameraCalibration &calibration) {
                m_engine->setCalibration(m_cameraBox->count() ? m_cameraBox->currentData().toInt() : calibration.cameraId(),
                                         calibration);
            });
    connect(m_engine, &EngineController::liveVisionSnapshot, m_cameraTuning, &widgets::CameraTuningPanel::showSnapshot);
    connect(m_engine, &EngineController::liveCameraIds, this, [this](const std::vector<int> &ids) {
        if (m_cameraBox->count() == static_cast<int>(ids.size()))
            return;
        m_cameraBox->clear();
        for (int id : ids)
            m_cameraBox->addItem(tr("Camera %1").arg(id), id);
    });
    // Frames are fetched only while the dock is open, 15 times a second,
    // down-scaled by half: the panel never slows the engine.
    auto *timer = new QTimer(this);
    timer->setInterval(66);
    connect(timer, &QTimer::timeout, this, &MainWindow::refreshCameraView);
    timer->start();
}

void MainWindow::refreshCameraView()
{
    if (!m_cameraDock->isVisible() || !m_cameraBox)
        return;
    if (m_engine->cameraIds().empty()) {
        // A live camera source: ask the engine thread for its latest frame.
        m_engine->requestLiveVisionSnapshot(m_cameraBox->count() ? m_cameraBox->currentData().toInt() : 0, 0.5);
        return;
    }
    if (m_cameraBox->count() == 0)
        return;
    if (const auto s = m_engine->visionSnapshot(m_cameraBox->currentData().toInt(), 0.5); s && !s->image.empty())
        m_cameraTuning->showSnapshot(*s);
}

QStringList MainWindow::apply(const GuiOptions &o)
{
    QStringList problems;
    QString why;
    if (!o.scenario.isEmpty() && !openScenario(sim::ScenarioFile::resolve(o.scenario), &why))
        problems << tr("scenario \"%1\": %2").arg(o.scenario, why);
    if (o.team)
        setOurTeam(*o.team);
    if (o.source == QLatin1String("sim-frames"))
        selectSource(SourceKind::SimCameras);
    else if (o.source == QLatin1String("sim") && m_shownSource != SourceKind::SimDetections)
        selectSource(SourceKind::SimDetections);
    else if (!o.source.isEmpty() && !loop::PortFactory::isSimulatorSource(o.source) &&
             !startLiveSource(o.source, o.calibration, &why))
        problems << tr("source: %1").arg(why);
    if (!o.sink.isEmpty() && o.sink != m_engine->sinkSpec() && !selectSink(o.sink, &why))
        problems << tr("sink: %1").arg(why);
    if (o.referee) {
        if (m_engine->setReferee(true, o.refereeEndpoint, &why)) {
            const QSignalBlocker block(m_refereeAction);
            m_refereeAction->setChecked(true);
        } else {
            problems << tr("referee: %1").arg(why);
        }
    }
    if (!problems.isEmpty())
        statusBar()->showMessage(problems.join(QStringLiteral("; ")), 15000);
    return problems;
}

void MainWindow::buildLogDock()
{
    m_logPlayer = new widgets::LogPlayerPanel;
    // The engine thread moves the player (the log: source advances it each
    // cycle); the panel plays, pauses, steps and seeks it and follows.
    m_logPlayer->setAutoAdvance(false);
    m_logDock = new QDockWidget(tr("Log player"), this);
    m_logDock->setObjectName(QStringLiteral("logPlayerDock"));
    m_logDock->setWidget(m_logPlayer);
    addDockWidget(Qt::BottomDockWidgetArea, m_logDock);
    m_logDock->hide();
    connect(m_engine, &EngineController::logPlayerChanged, this, [this] {
        const std::shared_ptr<net::LogPlayer> player = m_engine->logPlayer();
        m_logPlayer->setPlayer(player);
        if (player)
            m_logDock->show(); // a log was opened: its transport is what the operator needs
        else
            m_logDock->hide();
    });
}

void MainWindow::buildFormationDock()
{
    m_formationPicker = new widgets::FormationPickerPanel;
    m_formationDock = new QDockWidget(tr("Formation"), this);
    m_formationDock->setObjectName(QStringLiteral("formationDock"));
    m_formationDock->setWidget(m_formationPicker);
    addDockWidget(Qt::LeftDockWidgetArea, m_formationDock);
    m_formationDock->hide();
    // The robots' positions go to the picker when it is opened and every two
    // seconds while open (each update re-solves every method: tens of ms).
    auto feed = [this] {
        if (!m_formationDock->isVisible() || !m_engine->latest())
            return;
        std::vector<ai::FormationRobot> robots;
        for (const auto &r : m_engine->latest()->robots)
            if (r.robot.team == m_engine->latest()->ourTeam && r.tracked)
                robots.push_back({r.robot.id, r.tracked->position_m});
        m_formationPicker->setRobots(robots);
    };
    connect(m_formationDock, &QDockWidget::visibilityChanged, this, [feed](bool visible) {
        if (visible)
            feed();
    });
    auto *timer = new QTimer(this);
    timer->setInterval(2000);
    connect(timer, &QTimer::timeout, this, feed);
    timer->start();
    connect(m_formationPicker, &widgets::FormationPickerPanel::previewsChanged, this,
            [this](const std::vector<ai::FormationPreview> &previews) {
                static const QColor colors[] = {QColor(255, 80, 80), QColor(80, 200, 255), QColor(255, 200, 60),
                                                QColor(200, 120, 255), QColor(120, 255, 120), QColor(255, 140, 200)};
                std::vector<widgets::FieldView::Overlay> overlays;
                for (size_t k = 0; k < previews.size(); ++k) {
                    widgets::FieldView::Overlay o;
                    o.color = colors[k % 6];
                    const auto &p = previews[k];
                    for (size_t i = 0; i < p.result.targets.size() && i < p.starts.size(); ++i) {
                        o.lines.emplace_back(p.starts[i], p.result.targets[i]);
                        o.points.push_back(p.result.targets[i]);
                    }
                    overlays.push_back(std::move(o));
                }
                m_fieldView->setOverlays(std::move(overlays));
            });
    connect(m_formationPicker, &widgets::FormationPickerPanel::executeRequested, this, [this](const ai::FormationIntent &f) {
        // The engine solves and plans the request from the robots' tracked
        // state when it arrives; progress comes back in the snapshots.
        m_engine->setIntent(f);
        m_fieldView->setOverlays({});
        m_formationShown = ai::FormationExecution::State::None;
        m_formationInPlace = -1;
    });
    // A custom shape is drawn on the field view: the picker's "Draw on field" toggles draw mode.
    connect(m_fieldView, &widgets::FieldView::drawnPointsChanged, m_formationPicker,
            [this](const std::vector<Eigen::Vector2d> &points) { m_formationPicker->setCustomPoints(points); });
    auto *draw = new QAction(tr("Draw formation shape on the field"), this);
    draw->setCheckable(true);
    draw->setShortcut(QKeySequence(tr("Ctrl+D")));
    connect(draw, &QAction::toggled, this, [this](bool on) {
        m_fieldView->setDrawMode(on);
        if (on) {
            m_formationDock->show();
            m_formationPicker->setShape(widgets::FormationPickerPanel::Shape::Custom);
            statusBar()->showMessage(tr("Click the shape's points on the field (Backspace: undo, Escape: clear); "
                                        "Ctrl+D again to finish"),
                                     10000);
        }
    });
    addAction(draw);
    m_drawAction = draw;
    connect(m_formationPicker, &widgets::FormationPickerPanel::cancelRequested, this, [this] {
        m_engine->setIntent(loop::CancelFormationIntent{});
        m_fieldView->setOverlays({});
    });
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
    // Items carry their SourceKind / SinkKind: nothing reads a choice from an index.
    m_sourceBox->addItem(tr("Simulator (detections)"), static_cast<int>(SourceKind::SimDetections));
    m_sourceBox->addItem(tr("Simulator (cameras + vision)"), static_cast<int>(SourceKind::SimCameras));
    m_sourceBox->addItem(tr("Camera…"), static_cast<int>(SourceKind::Camera));
    m_sourceBox->addItem(tr("SSL-Vision…"), static_cast<int>(SourceKind::SslVision));
    m_sourceBox->addItem(tr("Log file…"), static_cast<int>(SourceKind::Log));
    m_sourceBox->setToolTip(tr("Detections straight from the simulator, or its rendered camera frames through "
                               "the vision pipeline (open View → Camera to tune the thresholds)"));
    connect(m_sourceBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { selectSource(static_cast<SourceKind>(m_sourceBox->currentData().toInt())); });
    bar->addWidget(m_sourceBox);
    bar->addWidget(new QLabel(tr(" Sink ")));
    m_sinkBox = new QComboBox;
    m_sinkBox->addItem(tr("Simulator radio"), static_cast<int>(SinkKind::Simulator));
    m_sinkBox->addItem(tr("None"), static_cast<int>(SinkKind::None));
    m_sinkBox->addItem(tr("grSim…"), static_cast<int>(SinkKind::GrSim));
    m_sinkBox->addItem(tr("Radio (XBee)…"), static_cast<int>(SinkKind::Radio));
    connect(m_sinkBox, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        const auto kind = static_cast<SinkKind>(m_sinkBox->currentData().toInt());
        QSettings settings;
        bool ok = true;
        QString spec = kind == SinkKind::Simulator ? QStringLiteral("simulator") : QStringLiteral("none");
        if (kind == SinkKind::GrSim) {
            const QString address = QInputDialog::getText(
                this, tr("grSim"), tr("grSim command port ADDR:PORT"), QLineEdit::Normal,
                settings.value(QStringLiteral("sink/grsim"), QStringLiteral("127.0.0.1:20011")).toString(), &ok);
            spec = QStringLiteral("grsim:") + address;
            if (ok)
                settings.setValue(QStringLiteral("sink/grsim"), address);
        } else if (kind == SinkKind::Radio) {
            const QString port = QInputDialog::getText(
                this, tr("Radio (XBee)"), tr("Serial port PORT[@BAUD]"), QLineEdit::Normal,
                settings.value(QStringLiteral("sink/radio"), QStringLiteral("/dev/ttyUSB0@115200")).toString(), &ok);
            spec = QStringLiteral("radio:") + port;
            if (ok)
                settings.setValue(QStringLiteral("sink/radio"), port);
        }
        if (!ok) {
            setComboSilently(m_sinkBox, static_cast<int>(m_shownSink));
            return;
        }
        selectSink(spec);
    });
    bar->addWidget(m_sinkBox);
    bar->addWidget(new QLabel(tr(" Team ")));
    m_teamBox = new QComboBox;
    m_teamBox->addItem(tr("Blue"), static_cast<int>(Team::Blue));
    m_teamBox->addItem(tr("Yellow"), static_cast<int>(Team::Yellow));
    m_teamBox->setToolTip(tr("The team the station plays: only its robots are commanded; the other team is "
                             "tracked and avoided"));
    connect(m_teamBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { setOurTeam(static_cast<Team>(m_teamBox->currentData().toInt())); });
    bar->addWidget(m_teamBox);
    m_refereeAction = bar->addAction(tr("Referee"));
    m_refereeAction->setCheckable(true);
    m_refereeAction->setToolTip(tr("Follow the game controller (HALT, STOP, restarts) on the referee multicast "
                                   "group (default 224.5.23.1:10003; settings key referee/endpoint)"));
    connect(m_refereeAction, &QAction::toggled, this, [this](bool on) {
        QString why;
        const QString endpoint = QSettings().value(QStringLiteral("referee/endpoint")).toString();
        if (!m_engine->setReferee(on, endpoint, &why)) {
            statusBar()->showMessage(tr("Referee: %1").arg(why), 10000);
            const QSignalBlocker block(m_refereeAction);
            m_refereeAction->setChecked(m_engine->refereeAttached());
        }
    });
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
    if (m_drawAction)
        view->addAction(m_drawAction);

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
    m_refereeLabel = new QLabel;
    m_inputLabel = new QLabel;
    m_clockLabel = new QLabel;
    for (QLabel *l : {m_inputLabel, m_clockLabel, m_refereeLabel, m_modeLabel, m_rateLabel, m_loopLabel, m_latencyLabel})
        statusBar()->addPermanentWidget(l);
}

void MainWindow::showFormationProgress(const ai::FormationExecution::Status &f)
{
    using State = ai::FormationExecution::State;
    if (f.state == m_formationShown && f.arrived == m_formationInPlace)
        return;
    const bool news = f.state != m_formationShown;
    m_formationShown = f.state;
    m_formationInPlace = f.arrived;
    const int n = static_cast<int>(f.robots.size());
    const QString what = tr("Formation %1 (%2)").arg(ai::formationKindName(f.kind), QString::fromStdString(f.method));
    switch (f.state) {
    case State::Executing:
        statusBar()->showMessage(tr("%1: %2 of %3 robots in place, about %4 s")
                                     .arg(what)
                                     .arg(f.arrived)
                                     .arg(n)
                                     .arg(f.timeToFormation_s, 0, 'f', 1));
        break;
    case State::Done:
        if (news)
            statusBar()->showMessage(tr("%1 formed: %2 robots in place").arg(what).arg(n), 10000);
        break;
    case State::Failed:
        if (news)
            statusBar()->showMessage(tr("%1 not executed: %2").arg(what, QString::fromStdString(f.error)), 10000);
        break;
    case State::Cancelled:
        if (news)
            statusBar()->showMessage(tr("%1 cancelled").arg(what), 5000);
        break;
    case State::None:
        break;
    }
}

void MainWindow::onSnapshot(const loop::WorldSnapshotPtr &s)
{
    m_fieldView->setSnapshot(s);
    m_robotStatus->setSnapshot(s);
    std::vector<RobotId> reporting;
    for (const auto &r : s->robots)
        if (r.telemetry)
            reporting.push_back(r.robot);
    m_wheelTest->setRobots(reporting);
    showFormationProgress(s->formation);
    m_modeLabel->setText(s->mode == loop::GameMode::Halted    ? tr("<b style='color:#d22'>HALTED</b>")
                         : s->mode == loop::GameMode::Stopped ? tr("<b style='color:#b80'>STOP</b>")
                                                              : tr("running"));
    if (s->referee) {
        const net::RefereeState &r = *s->referee;
        QString text = tr("%1 · %2 · %3 %4 : %5 %6")
                           .arg(net::RefereeState::stageName(r.stage), net::RefereeState::commandName(r.command),
                                r.yellow.name.isEmpty() ? tr("yellow") : r.yellow.name)
                           .arg(r.yellow.score)
                           .arg(r.blue.score)
                           .arg(r.blue.name.isEmpty() ? tr("blue") : r.blue.name);
        if (r.stageTimeLeft_s) {
            // Negative in overtime: shown as such.
            const double left = *r.stageTimeLeft_s;
            const int whole = static_cast<int>(std::abs(left));
            text += tr(" · %1%2:%3 left")
                        .arg(left < 0.0 ? QStringLiteral("−") : QString())
                        .arg(whole / 60)
                        .arg(whole % 60, 2, 10, QLatin1Char('0'));
        }
        m_refereeLabel->setText(text);
    } else {
        m_refereeLabel->clear();
    }
    // Network inputs: what arrived and what was refused, by reason.
    QStringList inputs, details;
    auto describe = [&](const QString &name, const std::optional<net::InputStats> &in) {
        if (!in)
            return;
        QString line = tr("%1 %2 ok").arg(name).arg(in->accepted);
        if (in->rejected())
            line += tr(", <b style='color:#d22'>%1 rejected</b>").arg(in->rejected());
        inputs << line;
        details << tr("%1: %2 datagrams, %3 accepted, %4 malformed, %5 oversized, %6 stale, %7 unusable, %8 dropped")
                       .arg(name)
                       .arg(in->datagrams)
                       .arg(in->accepted)
                       .arg(in->malformed)
                       .arg(in->oversized)
                       .arg(in->stale)
                       .arg(in->wrong)
                       .arg(in->dropped);
    };
    describe(tr("SSL-Vision"), s->visionInput);
    describe(tr("referee"), s->refereeInput);
    m_inputLabel->setText(inputs.join(QStringLiteral(" · ")));
    m_inputLabel->setToolTip(details.join(QLatin1Char('\n')));
    // Senders' clocks: the camera furthest off ours, red on an absurd offset or a jump.
    bool clockWarning = false;
    const QString clock = ClockReport::compact(s->visionClocks, &clockWarning);
    m_clockLabel->setText(clockWarning ? tr("<b style='color:#d22'>%1</b>").arg(clock.toHtmlEscaped()) : clock.toHtmlEscaped());
    QStringList clocks;
    for (const auto &[camera, c] : s->visionClocks)
        clocks << tr("camera %1: %2").arg(camera).arg(ClockReport::text(c));
    m_clockLabel->setToolTip(clocks.isEmpty() ? QString()
                                              : tr("SSL-Vision stamps converted to the station's clock "
                                                   "(sender − ours):\n%1").arg(clocks.join(QLatin1Char('\n'))));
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
