#include "MainWindow.h"

#include "core/Angle.h"
#include "ClockReport.h"

#include "EngineController.h"
#include "GuiOptions.h"
#include "WindowLayouts.h"
#include "AlertMonitor.h"
#include "AlertThresholdsDialog.h"
#include "ShortcutsDialog.h"
#include "widgets/referee/RefereePanel.h"
#include "widgets/sim/SimulatorPanel.h"
#include "widgets/status/AlertStrip.h"
#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/controller/WheelTestPanel.h"
#include "widgets/field/FieldView.h"
#include "widgets/formation/FormationPickerPanel.h"
#include "widgets/log/LogPlayerPanel.h"
#include "net/LogPlayer.h"
#include "widgets/vision/CameraTuningPanel.h"
#include "sim/ScenarioFile.h"
#include "lti/WheelMotorConfigFile.h"
#include "vision/CalibrationFile.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionConfigFile.h"
#include "widgets/status/RobotStatusPanel.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QWidgetAction>
#include <QInputDialog>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ssl::app {

namespace {
constexpr QSize kPreferredSize(1500, 950);
constexpr int kRecentFiles = 10;
constexpr int kBlink_ms = 250; // alert flashing half-period
constexpr int kComboChrome_px = 40; // a combo box's frame and arrow beside its text
// Title bar and frame a window manager adds around the client area.
constexpr int kFrameAllowance_px = 40;
// The field view never gets narrower / lower than this share of the screen,
// whatever docks are open.
constexpr double kFieldMinShare = 1.0 / 3.0;

// A panel in a dock scrolls when the dock is smaller than the panel's
// minimum size: the dock's own minimum stays small, so no panel makes the
// window taller or wider than the screen, and no control is squeezed.
// A toolbar's caption for the control after it.
QLabel *toolLabel(const QString &text)
{
    auto *label = new QLabel(text);
    label->setContentsMargins(2, 0, 1, 0);
    return label;
}

QScrollArea *scrolling(QWidget *panel)
{
    auto *area = new QScrollArea;
    area->setWidget(panel);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
}
} // namespace

void MainWindow::fitToScreen()
{
    const QScreen *screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    if (!screen)
        return;
    const QRect available = screen->availableGeometry();
    m_fieldView->setMinimumSize(std::max(320, static_cast<int>(kFieldMinShare * available.width())),
                                std::max(240, static_cast<int>(kFieldMinShare * available.height())));
    QSize size = isVisible() || testAttribute(Qt::WA_Resized) ? this->size() : kPreferredSize;
    size = size.boundedTo(QSize(available.width(), available.height() - kFrameAllowance_px));
    if (size != this->size())
        resize(size);
    QRect frame = frameGeometry();
    if (!available.contains(frame)) {
        frame.moveTopLeft(QPoint(std::clamp(frame.left(), available.left(), std::max(available.left(), available.right() - frame.width())),
                                 std::clamp(frame.top(), available.top(), std::max(available.top(), available.bottom() - frame.height()))));
        move(frame.topLeft());
    }
}

MainWindow::MainWindow(QWidget *parent, const GuiOptions *options)
    : QMainWindow(parent)
    , m_engine(new EngineController(this))
    , m_fieldView(new widgets::FieldView)
    , m_robotStatus(new widgets::RobotStatusPanel)
    , m_controllerDesign(new widgets::ControllerDesignPanel)
    , m_wheelTest(new widgets::WheelTestPanel(m_controllerDesign))
{
    setWindowTitle(tr("ssl-station"));
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
    // The alert strip over the field: what needs the operator now is where they look.
    auto *central = new QWidget;
    auto *centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    m_alertStrip = new widgets::AlertStrip;
    centralLayout->addWidget(m_alertStrip);
    centralLayout->addWidget(m_fieldView, 1);
    setCentralWidget(central);

    auto *status = new QDockWidget(tr("Robots"), this);
    status->setObjectName(QStringLiteral("robotStatusDock"));
    status->setWidget(m_robotStatus);
    addDockWidget(Qt::BottomDockWidgetArea, status);

    auto *design = new QDockWidget(tr("Controller design (wheel speed loop)"), this);
    design->setObjectName(QStringLiteral("controllerDesignDock"));
    design->setWidget(scrolling(m_controllerDesign));
    addDockWidget(Qt::RightDockWidgetArea, design);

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
    buildRefereeDock();
    buildSimulatorDock();
    m_layouts = new WindowLayouts(this, {status, m_cameraDock, design, m_formationDock, m_logDock, m_simulatorDock});
    buildToolbar();
    buildAlerts();
    buildMenus();
    buildStatusBar();

    fitToScreen();
    restoreSession(options);
    if (options)
        m_startupProblems << apply(*options);
    const bool contrast = options && options->highContrast ? *options->highContrast
                                                          : QSettings().value(QStringLiteral("view/highContrast"), false).toBool();
    setHighContrast(contrast);
    if (!m_startupProblems.isEmpty())
        statusBar()->showMessage(m_startupProblems.join(QStringLiteral("; ")), 15000);
    m_notices = m_startupProblems;
    refreshAlerts();
}

void MainWindow::buildAlerts()
{
    m_alerts = std::make_unique<AlertMonitor>();
    m_alerts->setThresholds(AlertThresholds::load(QSettings()));
    connect(m_alertStrip, &widgets::AlertStrip::dismissed, this, [this](const QString &key) {
        if (key.startsWith(QLatin1String("notice:"))) {
            m_notices.removeAt(key.mid(7).toInt());
        } else if (const auto k = AlertMonitor::parseKey(key)) {
            m_alerts->dismiss(k->first, k->second);
        }
        refreshAlerts();
    });
    // Flashing rows and markers, and the strip's texts, four times a second.
    auto *blink = new QTimer(this);
    blink->setInterval(kBlink_ms);
    connect(blink, &QTimer::timeout, this, [this] {
        m_flashPhase = !m_flashPhase;
        refreshAlerts();
    });
    blink->start();
}

void MainWindow::refreshAlerts()
{
    std::vector<widgets::AlertStrip::Item> items;
    for (const AlertMonitor::Alert &a : m_alerts->alerts())
        items.push_back({AlertMonitor::key(a.kind, a.robot), a.text,
                         a.severity == AlertMonitor::Severity::Critical ? widgets::AlertStrip::Severity::Critical
                                                                         : widgets::AlertStrip::Severity::Warning});
    // The start's notices are the oldest: last.
    for (int i = 0; i < m_notices.size(); ++i)
        items.push_back({QStringLiteral("notice:%1").arg(i), m_notices[i], widgets::AlertStrip::Severity::Notice});
    m_alertStrip->setItems(items);
    const std::vector<RobotId> flashing = m_alerts->flashingRobots();
    m_fieldView->setFlashing(flashing, m_flashPhase);
    m_robotStatus->setFlashing(flashing, m_flashPhase);
}

void MainWindow::setHighContrast(bool on)
{
    m_highContrast = on;
    if (m_highContrastAction && m_highContrastAction->isChecked() != on) {
        const QSignalBlocker block(m_highContrastAction);
        m_highContrastAction->setChecked(on);
    }
    // Bright hall: black on white, a saturated selection; the field view and
    // the alert strip take their own strong colours.
    QPalette palette = QApplication::style()->standardPalette();
    if (on) {
        for (auto role : {QPalette::Window, QPalette::Base, QPalette::Button, QPalette::AlternateBase, QPalette::ToolTipBase})
            palette.setColor(role, Qt::white);
        for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText, QPalette::ToolTipText})
            palette.setColor(role, Qt::black);
        palette.setColor(QPalette::Highlight, QColor(0, 0, 180));
        palette.setColor(QPalette::HighlightedText, Qt::white);
        palette.setColor(QPalette::Mid, Qt::black);
        palette.setColor(QPalette::Dark, Qt::black);
    }
    setPalette(palette);
    m_fieldView->setHighContrast(on);
    m_alertStrip->setHighContrast(on);
}

QList<QToolBar *> MainWindow::toolBars() const
{
    QList<QToolBar *> bars = findChildren<QToolBar *>(QString(), Qt::FindDirectChildrenOnly);
    if (m_layoutBar && !bars.contains(m_layoutBar))
        bars << m_layoutBar;
    return bars;
}

QList<QAction *> MainWindow::shortcutActions() const
{
    QList<QAction *> out = m_toolbarActions;
    auto collect = [&out](const QList<QAction *> &actions, auto &&self) -> void {
        for (QAction *a : actions) {
            if (a->menu())
                self(a->menu()->actions(), self);
            else if (!a->isSeparator() && !a->shortcut().isEmpty() && !out.contains(a))
                out << a;
        }
    };
    collect(menuBar()->actions(), collect);
    collect(actions(), collect);
    return out;
}

void MainWindow::showShortcuts()
{
    ShortcutsDialog dialog(shortcutActions(), this);
    dialog.exec();
}

void MainWindow::editAlertThresholds()
{
    if (const auto t = AlertThresholdsDialog::edit(m_alerts->thresholds(), this)) {
        m_alerts->setThresholds(*t);
        QSettings settings;
        t->save(settings);
    }
}

void MainWindow::restoreSession(const GuiOptions *o)
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    fitToScreen(); // a geometry remembered from a larger screen is brought back onto this one
    m_layouts->apply(WindowLayouts::taskOf(settings.value(QStringLiteral("layouts/current")).toString()));

    auto problem = [this](const QString &what, const QString &why) {
        m_startupProblems << tr("remembered %1 skipped: %2").arg(what, why);
    };
    QString why;
    const QString last = settings.value(QStringLiteral("scenario/last")).toString();
    bool started = false;
    if (!last.isEmpty() && !(o && !o->scenario.isEmpty())) {
        started = openScenario(last, &why);
        if (!started)
            problem(tr("scenario"), why);
    }
    if (!started)
        startDemo();
    if (!(o && o->team))
        if (const auto team = parseTeam(settings.value(QStringLiteral("session/team")).toString()))
            setOurTeam(*team);
    const QString source = settings.value(QStringLiteral("session/source")).toString();
    if (!(o && !o->source.isEmpty()) && !source.isEmpty() && source != QLatin1String("sim")) {
        if (source == QLatin1String("sim-frames"))
            selectSource(SourceKind::SimCameras);
        else if (!startLiveSource(source, settings.value(QStringLiteral("session/calibration")).toString(), &why))
            problem(tr("source %1").arg(source), why);
    }
    const QString sink = settings.value(QStringLiteral("session/sink")).toString();
    if (!(o && !o->sink.isEmpty()) && !sink.isEmpty() && sink != m_engine->sinkSpec() && !selectSink(sink, &why))
        problem(tr("sink %1").arg(sink), why);
    // The files in use.
    const std::pair<FileKind, QString> files[] = {{FileKind::MotorConfig, QStringLiteral("files/motorConfig")},
                                                  {FileKind::Thresholds, QStringLiteral("files/thresholds")},
                                                  {FileKind::VisionConfig, QStringLiteral("files/visionConfig")}};
    for (const auto &[kind, key] : files) {
        const QString path = settings.value(key).toString();
        if (!path.isEmpty() && !openFile(kind, path, &why)) {
            problem(tr("file"), why);
            settings.remove(key);
        }
    }
    settings.beginGroup(QStringLiteral("files/calibration"));
    const QStringList cameras = settings.childKeys();
    settings.endGroup();
    for (const QString &camera : cameras) {
        const QString key = QStringLiteral("files/calibration/") + camera;
        const QString path = settings.value(key).toString();
        if (!openFile(FileKind::Calibration, path, &why, camera.toInt())) {
            problem(tr("calibration of camera %1 (%2)").arg(camera, path), why);
            settings.remove(key);
        }
    }
}

void MainWindow::saveSession() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    m_layouts->save();
    settings.setValue(QStringLiteral("session/source"), m_engine->sourceSpec());
    settings.setValue(QStringLiteral("session/calibration"), m_liveCalibration);
    settings.setValue(QStringLiteral("session/sink"), m_engine->sinkSpec());
    settings.setValue(QStringLiteral("session/team"), teamName(m_engine->ourTeam()).toLower());
}

int MainWindow::shownCamera() const
{
    return m_cameraBox && m_cameraBox->count() ? m_cameraBox->currentData().toInt() : -1;
}

bool MainWindow::openFile(FileKind kind, const QString &path, QString *error, int cameraId)
{
    QString why;
    bool ok = false;
    switch (kind) {
    case FileKind::Scenario:
        ok = openScenario(path, &why);
        break;
    case FileKind::MotorConfig: {
        const lti::WheelMotorConfigLoad load = lti::WheelMotorConfigFile::load(path);
        why = load.error;
        ok = load.config && m_controllerDesign->loadConfig(path);
        break;
    }
    case FileKind::Thresholds: {
        const vision::ThresholdsLoad load = vision::ThresholdsFile::load(path);
        why = load.error;
        ok = load.thresholds && m_cameraTuning->loadThresholds(path); // its thresholdsChanged reaches the engine
        break;
    }
    case FileKind::VisionConfig: {
        const vision::VisionConfigLoad load = vision::VisionConfigFile::load(path);
        why = load.error;
        if ((ok = load.config.has_value())) {
            m_visionConfig = *load.config;
            m_engine->setVisionConfig(*load.config);
        }
        break;
    }
    case FileKind::Calibration: {
        const vision::CalibrationLoad load = vision::CalibrationFile::load(path);
        why = load.error;
        if ((ok = load.calibration.has_value())) {
            if (cameraId < 0)
                cameraId = shownCamera() >= 0 ? shownCamera() : load.calibration->cameraId();
            m_calibrations[cameraId] = *load.calibration;
            m_engine->setCalibration(cameraId, *load.calibration);
            if (cameraId == shownCamera() || shownCamera() < 0)
                m_cameraTuning->setCalibration(*load.calibration);
        }
        break;
    }
    case FileKind::Log:
        ok = startLiveSource(QStringLiteral("log:") + path, {}, &why);
        break;
    }
    if (!ok) {
        if (why.isEmpty())
            why = tr("%1: not usable").arg(path);
        if (error)
            *error = why;
        statusBar()->showMessage(why, 10000);
        return false;
    }
    rememberFile(kind, path, cameraId);
    return true;
}

void MainWindow::rememberFile(FileKind kind, const QString &path, int cameraId)
{
    QSettings settings;
    switch (kind) {
    case FileKind::Scenario: settings.setValue(QStringLiteral("scenario/last"), path); break;
    case FileKind::MotorConfig: settings.setValue(QStringLiteral("files/motorConfig"), path); break;
    case FileKind::Thresholds: settings.setValue(QStringLiteral("files/thresholds"), path); break;
    case FileKind::VisionConfig: settings.setValue(QStringLiteral("files/visionConfig"), path); break;
    case FileKind::Calibration:
        settings.setValue(QStringLiteral("files/calibration/%1").arg(cameraId), path);
        break;
    case FileKind::Log: break; // the source spec is remembered with the session
    }
    if (path.startsWith(QLatin1Char(':')))
        return; // built-in resources are not "recent files"
    QStringList recent = settings.value(QStringLiteral("files/recent")).toStringList();
    const QString entry = QStringLiteral("%1\t%2\t%3").arg(static_cast<int>(kind)).arg(cameraId).arg(path);
    recent.removeAll(entry);
    recent.prepend(entry);
    while (recent.size() > kRecentFiles)
        recent.removeLast();
    settings.setValue(QStringLiteral("files/recent"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    static const char *const kinds[] = {QT_TR_NOOP("scenario"), QT_TR_NOOP("motor config"), QT_TR_NOOP("thresholds"),
                                        QT_TR_NOOP("calibration"), QT_TR_NOOP("vision config"), QT_TR_NOOP("log")};
    for (const QString &entry : QSettings().value(QStringLiteral("files/recent")).toStringList()) {
        const QStringList parts = entry.split(QLatin1Char('\t'));
        if (parts.size() != 3)
            continue;
        const int kind = parts[0].toInt();
        if (kind < 0 || kind > static_cast<int>(FileKind::Log))
            continue;
        const int camera = parts[1].toInt();
        const QString path = parts[2];
        QString label = tr("%1: %2").arg(tr(kinds[kind]), QFileInfo(path).fileName());
        if (static_cast<FileKind>(kind) == FileKind::Calibration)
            label += tr(" (camera %1)").arg(camera);
        QAction *a = m_recentMenu->addAction(label, this, [this, kind, camera, path] {
            QString error;
            if (!openFile(static_cast<FileKind>(kind), path, &error, camera))
                QMessageBox::warning(this, tr("File not opened"), error);
        });
        a->setToolTip(path);
    }
    m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
}

void MainWindow::reapplyVisionFiles()
{
    if (!m_cameraTuning->thresholdsPath().isEmpty())
        m_engine->setThresholds(m_cameraTuning->thresholds());
    if (m_visionConfig)
        m_engine->setVisionConfig(*m_visionConfig);
    const std::vector<int> ids = m_engine->cameraIds();
    for (const auto &[camera, calibration] : m_calibrations)
        if (std::find(ids.begin(), ids.end(), camera) != ids.end())
            m_engine->setCalibration(camera, calibration);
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
    rememberFile(FileKind::Scenario, path);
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
    reapplyVisionFiles();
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
                          : spec.startsWith(QLatin1String("sim-protocol")) ? SinkKind::SimProtocol
                                                                    : SinkKind::Radio;
    if (m_sinkBox)
        setComboSilently(m_sinkBox, static_cast<int>(kind));
    m_shownSink = kind;
    if (m_simulatorPanel)
        showSimulatorTarget(); // a sink or source change: whose knobs the dock shows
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
    m_liveCalibration = calibration;
    reapplyVisionFiles();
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
    m_cameraDock->setWidget(scrolling(box));
    addDockWidget(Qt::RightDockWidgetArea, m_cameraDock);
    connect(m_cameraTuning, &widgets::CameraTuningPanel::thresholdsChanged, m_engine, &EngineController::setThresholds);
    connect(m_cameraTuning, &widgets::CameraTuningPanel::onlineColorUpdateChanged, m_engine, &EngineController::setOnlineColorUpdate);
    connect(m_cameraTuning, &widgets::CameraTuningPanel::autoExposureChanged, m_engine, &EngineController::setAutoExposure);
    // Loaded or saved by the panel's own buttons: remembered as the file in use.
    connect(m_cameraTuning, &widgets::CameraTuningPanel::thresholdsChanged, this, [this] {
        const QString path = m_cameraTuning->thresholdsPath();
        if (!path.isEmpty() && QSettings().value(QStringLiteral("files/thresholds")).toString() != path)
            rememberFile(FileKind::Thresholds, path);
    });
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
    // A dock opened on top of a layout (View menu, `--dock camera`) gets its
    // scroll area's size hint, which Qt caps at 36 font heights: with a small
    // font narrower than the panel, which would then scroll sideways.
    connect(m_cameraDock, &QDockWidget::visibilityChanged, this, [this](bool shown) {
        if (shown)
            QTimer::singleShot(0, this, &MainWindow::widenCameraDock);
    });
    // Frames are fetched only while the dock is open, 15 times a second,
    // down-scaled by half: the panel never slows the engine.
    auto *timer = new QTimer(this);
    timer->setInterval(66);
    connect(timer, &QTimer::timeout, this, &MainWindow::refreshCameraView);
    timer->start();
}

void MainWindow::widenCameraDock()
{
    auto *area = qobject_cast<QScrollArea *>(m_cameraDock->widget());
    if (!area || !area->widget() || !m_cameraDock->isVisible() || m_cameraDock->isFloating())
        return;
    const int missing = area->widget()->minimumSizeHint().width() - area->viewport()->width();
    // Only as far as the field keeps its minimum width.
    if (missing > 0 && m_fieldView->width() - missing >= m_fieldView->minimumWidth())
        resizeDocks({m_cameraDock}, {m_cameraDock->width() + missing}, Qt::Horizontal);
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

void MainWindow::setMotionMode(loop::MotionMode mode)
{
    m_engine->setMotionMode(mode);
    if (m_motionGroup)
        for (QAction *a : m_motionGroup->actions())
            if (a->data().toInt() == static_cast<int>(mode)) {
                const QSignalBlocker block(a);
                a->setChecked(true);
            }
    statusBar()->showMessage(tr("Motion: %1").arg(loop::motionModeName(mode)), 5000);
}

void MainWindow::setPlaybook(loop::Playbook playbook)
{
    m_engine->setPlaybook(playbook);
    showPlaybook(playbook);
    statusBar()->showMessage(tr("Playbook: %1").arg(loop::playbookName(playbook)), 5000);
}

void MainWindow::showPlaybook(loop::Playbook playbook)
{
    if (m_playbookGroup)
        for (QAction *a : m_playbookGroup->actions())
            if (a->data().toInt() == static_cast<int>(playbook)) {
                const QSignalBlocker block(a);
                a->setChecked(true);
            }
}

QStringList MainWindow::apply(const GuiOptions &o)
{
    QStringList problems;
    QString why;
    if (!o.scenario.isEmpty() && !openScenario(sim::ScenarioFile::resolve(o.scenario), &why))
        problems << tr("scenario \"%1\": %2").arg(o.scenario, why);
    if (o.team)
        setOurTeam(*o.team);
    if (o.motion)
        setMotionMode(*o.motion);
    if (o.playbook)
        setPlaybook(*o.playbook);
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
    if (!o.layout.isEmpty())
        m_layouts->apply(WindowLayouts::taskOf(o.layout));
    for (const QString &name : o.docks) {
        if (auto *dock = findChild<QDockWidget *>(GuiOptions::dockObjectName(name))) {
            dock->show();
            dock->raise();
        } else {
            problems << tr("dock: no dock \"%1\"").arg(name);
        }
    }
    if (o.match)
        startMatch(*o.match, o.divisionA);
    if (!problems.isEmpty())
        statusBar()->showMessage(problems.join(QStringLiteral("; ")), 15000);
    return problems;
}

void MainWindow::buildRefereeDock()
{
    m_refereePanel = new widgets::RefereePanel;
    m_refereeDock = new QDockWidget(tr("Referee"), this);
    m_refereeDock->setObjectName(QStringLiteral("refereeDock"));
    m_refereeDock->setWidget(scrolling(m_refereePanel));
    addDockWidget(Qt::RightDockWidgetArea, m_refereeDock);
    m_refereeDock->hide();
    connect(m_refereePanel, &widgets::RefereePanel::commandRequested, m_engine, &EngineController::refereeCommand);
    connect(m_refereePanel, &widgets::RefereePanel::goalRequested, m_engine, &EngineController::refereeGoal);
    connect(m_refereePanel, &widgets::RefereePanel::stageRequested, m_engine, &EngineController::refereeStage);
    connect(m_refereePanel, &widgets::RefereePanel::automaticChanged, this, [this](bool on) {
        m_engine->setSimReferee(on);
        showMatchState();
    });
    // A placement target is picked where the operator last placed the ball by hand.
    connect(m_fieldView, &widgets::FieldView::placeBallRequested, m_refereePanel,
            [this](double x, double y) { m_refereePanel->setDesignatedPosition({x, y}); });
}

void MainWindow::buildSimulatorDock()
{
    // The built-in simulator's realism knobs, live: the panel asks, the
    // engine controller checks and applies on the engine thread, and the
    // knobs in use come back to the panel.
    m_simulatorPanel = new widgets::SimulatorPanel;
    m_simulatorDock = new QDockWidget(tr("Simulator"), this);
    m_simulatorDock->setObjectName(QStringLiteral("simulatorDock"));
    m_simulatorDock->setWidget(scrolling(m_simulatorPanel));
    addDockWidget(Qt::RightDockWidgetArea, m_simulatorDock);
    m_simulatorDock->hide();
    connect(m_simulatorPanel, &widgets::SimulatorPanel::realismRequested, this, [this](const sim::SimRealism &r) {
        QString why;
        if (!m_engine->setSimRealism(r, &why))
            m_simulatorPanel->refuse(why);
    });
    connect(m_engine, &EngineController::simRealismChanged, m_simulatorPanel, &widgets::SimulatorPanel::accept);
    m_simulatorPanel->accept(m_engine->simRealism());
    connect(m_simulatorDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            showSimulatorTarget();
    });
}

void MainWindow::showSimulatorTarget()
{
    using Target = widgets::SimulatorPanel::Target;
    const QString sink = m_engine->sinkSpec();
    if (m_engine->running() && m_engine->builtInSimulator())
        m_simulatorPanel->setTarget(Target::BuiltIn);
    else if (sink.startsWith(QLatin1String("grsim")) || sink.startsWith(QLatin1String("sim-protocol")))
        m_simulatorPanel->setTarget(Target::External, sink);
    else
        m_simulatorPanel->setTarget(Target::None, m_engine->sourceSpec());
}

void MainWindow::showMatchState()
{
    const bool sim = m_engine->running() && (m_engine->sourceSpec() == QLatin1String("sim") ||
                                              m_engine->sourceSpec() == QLatin1String("sim-frames"));
    m_refereePanel->setSimulatorReferee(sim, m_engine->simRefereeOn());
    if (const auto opponent = m_engine->matchOpponent())
        m_refereePanel->setMatchText(tr("Match: the station (%1) against %2 (%3), simulator referee on.")
                                         .arg(teamName(m_engine->ourTeam()), loop::playbookName(*opponent),
                                              teamName(m_engine->ourTeam() == Team::Blue ? Team::Yellow : Team::Blue)));
    else
        m_refereePanel->setMatchText(sim ? tr("No match: the referee speaks to the station's engine only.")
                                         : tr("Not on the simulator: the game controller is the referee."));
}

void MainWindow::startMatch(loop::Playbook opponent, bool divisionA)
{
    m_demo = false;
    m_engine->startMatch(opponent, divisionA);
    showPlaybook(m_engine->playbook());
    setComboSilently(m_sourceBox, static_cast<int>(SourceKind::SimDetections));
    setComboSilently(m_sinkBox, static_cast<int>(SinkKind::Simulator));
    m_refereeDock->show();
    m_refereeDock->raise();
    m_fieldView->fitField();
    showMatchState();
}

void MainWindow::buildLogDock()
{
    m_logPlayer = new widgets::LogPlayerPanel;
    // The engine thread moves the player (the log: source advances it each
    // cycle); the panel plays, pauses, steps and seeks it and follows.
    m_logPlayer->setAutoAdvance(false);
    m_logDock = new QDockWidget(tr("Log player"), this);
    m_logDock->setObjectName(QStringLiteral("logPlayerDock"));
    m_logDock->setWidget(scrolling(m_logPlayer));
    addDockWidget(Qt::BottomDockWidgetArea, m_logDock);
    connect(m_engine, &EngineController::logPlayerChanged, this, [this] {
        const std::shared_ptr<net::LogPlayer> player = m_engine->logPlayer();
        m_logPlayer->setPlayer(player);
        // A log was opened: its transport is what the operator needs.
        if (player && m_layouts->current() != WindowLayouts::Task::LogReplay)
            m_layouts->apply(WindowLayouts::Task::LogReplay);
        else if (!player && m_layouts->current() == WindowLayouts::Task::LogReplay)
            m_layouts->apply(WindowLayouts::Task::Match);
        else if (!player)
            m_logDock->hide();
    });
}

void MainWindow::buildFormationDock()
{
    m_formationPicker = new widgets::FormationPickerPanel;
    m_formationDock = new QDockWidget(tr("Formation"), this);
    m_formationDock->setObjectName(QStringLiteral("formationDock"));
    m_formationDock->setWidget(scrolling(m_formationPicker));
    addDockWidget(Qt::RightDockWidgetArea, m_formationDock);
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

    bar->addWidget(toolLabel(tr("Source")));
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
    // Narrower than the longest item (the list shows it whole): both toolbars fit a 1366-pixel screen.
    auto narrow = [](QComboBox *box, const QString &widest) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(1);
        box->setFixedWidth(box->fontMetrics().horizontalAdvance(widest) + kComboChrome_px);
        box->view()->setMinimumWidth(box->view()->sizeHintForColumn(0) + kComboChrome_px);
    };
    narrow(m_sourceBox, tr("Simulator (detections)"));
    bar->addWidget(m_sourceBox);
    bar->addWidget(toolLabel(tr("Sink")));
    m_sinkBox = new QComboBox;
    m_sinkBox->addItem(tr("Simulator radio"), static_cast<int>(SinkKind::Simulator));
    m_sinkBox->addItem(tr("None"), static_cast<int>(SinkKind::None));
    m_sinkBox->addItem(tr("grSim…"), static_cast<int>(SinkKind::GrSim));
    m_sinkBox->addItem(tr("Radio (XBee)…"), static_cast<int>(SinkKind::Radio));
    m_sinkBox->addItem(tr("Simulation protocol…"), static_cast<int>(SinkKind::SimProtocol));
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
        } else if (kind == SinkKind::SimProtocol) {
            const QString address = QInputDialog::getText(
                this, tr("Simulation protocol"),
                tr("Simulator ADDR[@PORT] (grSim, ER-Force, ssl-station sim --serve; empty port: 10301 blue / "
                   "10302 yellow by our team)"),
                QLineEdit::Normal, settings.value(QStringLiteral("sink/sim-protocol"), QStringLiteral("127.0.0.1")).toString(),
                &ok);
            spec = address.isEmpty() ? QStringLiteral("sim-protocol") : QStringLiteral("sim-protocol:") + address;
            if (ok)
                settings.setValue(QStringLiteral("sink/sim-protocol"), address);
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
    narrow(m_sinkBox, tr("Simulator radio"));
    bar->addWidget(m_sinkBox);
    bar->addWidget(toolLabel(tr("Team")));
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
    m_refereeAction->setShortcut(QKeySequence(tr("Ctrl+G")));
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

    bar = addToolBar(tr("Simulator"));
    bar->setObjectName(QStringLiteral("simulatorToolbar"));
    m_pauseAction = bar->addAction(tr("Pause"));
    m_pauseAction->setCheckable(true);
    m_pauseAction->setShortcut(QKeySequence(tr("Ctrl+P")));
    connect(m_pauseAction, &QAction::toggled, m_engine, &EngineController::setSimPaused);
    auto *step = bar->addAction(tr("Step"), this, [this] {
        m_pauseAction->setChecked(true);
        m_engine->stepSim();
    });
    step->setShortcut(QKeySequence(tr("Ctrl+.")));
    m_speedBox = new QDoubleSpinBox;
    m_speedBox->setRange(0.05, 20.0);
    m_speedBox->setSingleStep(0.25);
    m_speedBox->setValue(1.0);
    m_speedBox->setSuffix(QStringLiteral(" ×"));
    m_speedBox->setToolTip(tr("Simulation speed, times real time"));
    connect(m_speedBox, qOverload<double>(&QDoubleSpinBox::valueChanged), m_engine, &EngineController::setSimSpeed);
    bar->addWidget(m_speedBox);
    auto *reset = bar->addAction(tr("Reset"), m_engine, &EngineController::resetSim);
    reset->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
    reset->setToolTip(tr("Put the simulator back to the scenario's start (Ctrl+Shift+R)"));
    m_pauseAction->setToolTip(tr("Pause the simulator (Ctrl+P)"));
    step->setToolTip(tr("One simulator step, paused (Ctrl+.)"));

    // The layouts sit in the menu bar's row, which is empty but for three
    // menus: no extra toolbar row on a 768-pixel screen.
    m_layoutBar = new QToolBar(tr("Layouts"), this);
    m_layoutBar->setObjectName(QStringLiteral("layoutToolbar"));
    for (int i = 0; i < WindowLayouts::kTaskCount; ++i)
        m_layoutBar->addAction(m_layouts->action(static_cast<WindowLayouts::Task>(i)));
    menuBar()->setCornerWidget(m_layoutBar, Qt::TopRightCorner);

    // The toolbars' actions (not their combo boxes), HALT first: the shortcut table's order.
    for (QToolBar *b : toolBars())
        for (QAction *a : b->actions())
            if (!a->isSeparator() && !qobject_cast<QWidgetAction *>(a))
                m_toolbarActions << a;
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
    auto dialog = [this](FileKind kind, const QString &title, const QString &filter, const QString &key) {
        const QString path = QFileDialog::getOpenFileName(this, title, QSettings().value(key).toString(), filter);
        QString error;
        if (!path.isEmpty() && !openFile(kind, path, &error))
            QMessageBox::warning(this, tr("File not opened"), error);
    };
    file->addAction(tr("&Open motor config…"), this, [this, dialog] {
        dialog(FileKind::MotorConfig, tr("Open motor config"), tr("Motor configs (*.json);;All files (*)"),
               QStringLiteral("files/motorConfig"));
    }, QKeySequence::Open);
    file->addAction(tr("&Save motor config…"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save motor config"),
                                                          QSettings().value(QStringLiteral("files/motorConfig")).toString(),
                                                          tr("Motor configs (*.json)"));
        if (!path.isEmpty() && m_controllerDesign->saveConfig(path))
            rememberFile(FileKind::MotorConfig, path);
    }, QKeySequence::Save);
    file->addAction(tr("Open &thresholds…"), this, [dialog] {
        dialog(FileKind::Thresholds, tr("Open colour thresholds"), tr("Thresholds (*.json);;All files (*)"),
               QStringLiteral("files/thresholds"));
    });
    file->addAction(tr("Open camera &calibration…"), this, [dialog] {
        dialog(FileKind::Calibration, tr("Open calibration of the camera shown"), tr("Calibration (*.json);;All files (*)"),
               QStringLiteral("source/calibration"));
    });
    file->addAction(tr("Open &vision config…"), this, [dialog] {
        dialog(FileKind::VisionConfig, tr("Open vision config"), tr("Vision config (*.json);;All files (*)"),
               QStringLiteral("files/visionConfig"));
    });
    m_recentMenu = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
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
    QMenu *layouts = view->addMenu(tr("&Layout"));
    for (int i = 0; i < WindowLayouts::kTaskCount; ++i)
        layouts->addAction(m_layouts->action(static_cast<WindowLayouts::Task>(i)));
    layouts->addSeparator();
    layouts->addAction(m_layouts->resetAction());
    addAction(m_layouts->resetAction());
    view->addSeparator();
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        view->addAction(dock->toggleViewAction());
    view->addAction(tr("Fit field"), m_fieldView, &widgets::FieldView::fitField, QKeySequence(tr("Ctrl+0")));
    if (m_drawAction)
        view->addAction(m_drawAction);
    auto *plans = view->addAction(tr("Show &plans"));
    plans->setCheckable(true);
    plans->setChecked(m_fieldView->showPlans());
    plans->setShortcut(QKeySequence(tr("Ctrl+Shift+P")));
    plans->setToolTip(tr("Each robot's planned trajectory and sub-destination, and the obstacles of the selected "
                         "robot's plan"));
    connect(plans, &QAction::toggled, m_fieldView, &widgets::FieldView::setShowPlans);

    QMenu *motionMenu = menuBar()->addMenu(tr("&Motion"));
    auto *motionGroup = new QActionGroup(this);
    for (const auto &[mode, text] : {std::pair{loop::MotionMode::Planned, tr("&Planned trajectories (around moving robots)")},
                                     std::pair{loop::MotionMode::Thesis, tr("&Thesis go-to-point + collision guard")}}) {
        QAction *a = motionMenu->addAction(text);
        a->setCheckable(true);
        a->setChecked(m_engine->motionMode() == mode);
        a->setData(static_cast<int>(mode));
        motionGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, mode = mode] { setMotionMode(mode); });
    }
    m_motionGroup = motionGroup;

    QMenu *playMenu = menuBar()->addMenu(tr("&Play"));
    auto *playGroup = new QActionGroup(this);
    for (const auto &[book, text] :
         {std::pair{loop::Playbook::Operator, tr("&Operator: robots do only what they are told")},
          std::pair{loop::Playbook::Station, tr("&Station match AI (plays for every referee command)")},
          std::pair{loop::Playbook::Baseline, tr("&Baseline opponent (chase the ball, kick at the goal)")}}) {
        QAction *a = playMenu->addAction(text);
        a->setCheckable(true);
        a->setChecked(m_engine->playbook() == book);
        a->setData(static_cast<int>(book));
        playGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, book = book] { setPlaybook(book); });
    }
    m_playbookGroup = playGroup;

    m_highContrastAction = view->addAction(tr("&High contrast"));
    m_highContrastAction->setCheckable(true);
    m_highContrastAction->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
    connect(m_highContrastAction, &QAction::toggled, this, [this](bool on) {
        setHighContrast(on);
        QSettings().setValue(QStringLiteral("view/highContrast"), on);
    });

    QMenu *matchMenu = menuBar()->addMenu(tr("M&atch"));
    matchMenu->addAction(tr("Play against &baseline (division B)"), this,
                         [this] { startMatch(loop::Playbook::Baseline, false); });
    matchMenu->addAction(tr("Play against baseline (division &A)"), this,
                         [this] { startMatch(loop::Playbook::Baseline, true); });
    matchMenu->addAction(tr("Play against the &station (division B)"), this,
                         [this] { startMatch(loop::Playbook::Station, false); });
    matchMenu->addSeparator();
    matchMenu->addAction(m_refereeDock->toggleViewAction());
    connect(m_refereeDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible) {
            showMatchState();
            if (m_engine->latest())
                m_refereePanel->setState(m_engine->latest()->referee);
        }
    });

    QMenu *settingsMenu = menuBar()->addMenu(tr("&Settings"));
    settingsMenu->addAction(tr("&Alert thresholds…"), this, &MainWindow::editAlertThresholds, QKeySequence(tr("Ctrl+,")));
    settingsMenu->addAction(tr("&Clear all alerts"), this, [this] {
        m_alerts->dismissAll();
        m_notices.clear();
        refreshAlerts();
    }, QKeySequence(tr("Ctrl+Shift+A")));

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts, QKeySequence(Qt::Key_F1));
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
    m_playLabel = new QLabel;
    m_rateLabel = new QLabel;
    m_loopLabel = new QLabel;
    m_latencyLabel = new QLabel;
    m_refereeLabel = new QLabel;
    m_inputLabel = new QLabel;
    m_clockLabel = new QLabel;
    // Numbers change every frame: their labels keep the width of the widest
    // value, so the status bar does not jump (nor clip before it relays out).
    const auto reserve = [](QLabel *l, const QString &widest) {
        l->setMinimumWidth(l->fontMetrics().horizontalAdvance(widest) + 2 * l->margin() + 4);
    };
    reserve(m_rateLabel, tr("%1 fps").arg(999));
    reserve(m_loopLabel, tr("loop %1 µs").arg(99999));
    reserve(m_latencyLabel, tr("latency p50 %1 ms, p99 %2 ms").arg(999.99, 0, 'f', 2).arg(999.99, 0, 'f', 2));
    for (QLabel *l : {m_inputLabel, m_clockLabel, m_refereeLabel, m_playLabel, m_modeLabel, m_rateLabel, m_loopLabel,
                      m_latencyLabel})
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
    if (m_refereeDock->isVisible())
        m_refereePanel->setState(s->referee);
    if (m_simulatorDock->isVisible())
        showSimulatorTarget();
    m_robotStatus->setSnapshot(s);
    m_alerts->update(*s);
    std::vector<RobotId> reporting;
    for (const auto &r : s->robots)
        if (r.telemetry)
            reporting.push_back(r.robot);
    m_wheelTest->setRobots(reporting);
    showFormationProgress(s->formation);
    m_modeLabel->setText(s->mode == loop::GameMode::Halted    ? tr("<b style='color:#d22'>HALTED</b>")
                         : s->mode == loop::GameMode::Stopped ? tr("<b style='color:#b80'>STOP</b>")
                                                              : tr("running"));
    // The match AI: which playbook, and the play it is in.
    if (s->playbook == loop::Playbook::Operator)
        m_playLabel->clear();
    else
        m_playLabel->setText(tr("%1 · play: <b>%2</b>").arg(loop::playbookName(s->playbook), ai::playName(s->play)));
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
    saveSession();
    event->accept();
}

} // namespace ssl::app
