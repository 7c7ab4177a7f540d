// A real camera source (here: a folder of images, as FrameSourceFactory
// takes it) feeds the camera/threshold dock through the engine thread.
#include "MainWindow.h"
#include "EngineController.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "sim/camera/PixelFormatConverter.h"
#include "vision/CalibrationFile.h"
#include "widgets/vision/CameraTuningPanel.h"
#include "sim/camera/SimCameraBridge.h"

#include <opencv2/imgcodecs.hpp>

#include <QDockWidget>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;

class TestLiveCameraDock : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("ssl-station-test"));
    }

    void imagesFromAFolderReachTheTuningPanel()
    {
        // Frames of the simulator's camera 0, written as a camera would deliver them.
        QTemporaryDir dir;
        const auto load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-testbed"));
        QVERIFY(load.scenario);
        sim::SimulationSession::Options o;
        o.output = sim::SimulationSession::Output::CameraFrames;
        o.rig.width_px = 780;
        o.rig.height_px = 580;
        sim::SimulationSession session(*load.scenario, o);
        session.advance(0.1);
        int written = 0;
        for (const auto &f : session.takeCameraFrames())
            if (f.cameraId == 0)
                QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("frame%1.png").arg(written++, 3, 10, QLatin1Char('0'))).toStdString(),
                                    sim::PixelFormatConverter::toBgr(f.image, f.format)));
        QVERIFY(written >= 3);
        const QString calib = dir.filePath(QStringLiteral("cam0.json"));
        QFile cf(calib);
        QVERIFY(cf.open(QIODevice::WriteOnly));
        cf.write(vision::CalibrationFile::serialize(sim::SimCameraBridge::calibrationOf(0, session.rig()->cameras()[0].model)));
        cf.close();
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("frames")));
        for (int i = 0; i < written; ++i)
            QVERIFY(QFile::rename(dir.filePath(QStringLiteral("frame%1.png").arg(i, 3, 10, QLatin1Char('0'))),
                                  dir.filePath(QStringLiteral("frames/frame%1.png").arg(i, 3, 10, QLatin1Char('0')))));

        app::MainWindow w;
        w.show();
        QString error;
        QVERIFY2(w.startLiveSource(QStringLiteral("camera:") + dir.filePath(QStringLiteral("frames")), calib, &error),
                 qPrintable(error));
        QSignalSpy frames(w.engine(), &app::EngineController::liveVisionSnapshot);
        w.findChild<QDockWidget *>(QStringLiteral("cameraDock"))->show();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() > 0, 10000);
        const auto s = frames.last()[0].value<vision::VisionSnapshot>();
        QCOMPARE(s.cameraId, 0);
        QVERIFY(!s.image.empty());
        QCOMPARE(s.image.cols, 390); // down-scaled by half for the panel
    }
};

QTEST_MAIN(TestLiveCameraDock)
#include "tst_livecameradock.moc"
