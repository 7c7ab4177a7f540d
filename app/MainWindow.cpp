#include "MainWindow.h"

#include "controller/ControllerDesignPanel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

namespace ssl::app {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_controllerDesign(new widgets::ControllerDesignPanel)
{
    setWindowTitle(tr("ssl-station"));
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);

    auto *dock = new QDockWidget(tr("Controller design (wheel speed loop)"), this);
    dock->setObjectName(QStringLiteral("controllerDesignDock"));
    dock->setWidget(m_controllerDesign);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    buildMenus();
    statusBar()->showMessage(tr("Thesis wheel motor loaded. Drag the marker in the stability region to change the gains."));

    resize(1500, 950);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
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

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About ssl-station"), this, [this] {
        QMessageBox::about(this, tr("About ssl-station"),
                           tr("<b>ssl-station %1</b><p>Control station for a RoboCup Small Size League team.</p>"
                              "<p>Headless: <code>ssl-station --help</code></p>")
                               .arg(QStringLiteral(SSL_STATION_VERSION)));
    });
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

} // namespace ssl::app
