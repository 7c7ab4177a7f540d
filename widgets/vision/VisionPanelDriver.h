#pragma once

#include "vision/VisionRunner.h"

#include <QObject>
#include <QTimer>

#include <memory>

namespace ssl::widgets {

class CameraTuningPanel;

// Standalone use of the tuning panel (and its test): runs the vision runner
// with one camera (captured on its own thread) on a timer and shows every
// new frame in the panel; the panel's new thresholds and calibration go
// straight into the pipeline. In the station the engine does this instead.
class VisionPanelDriver : public QObject
{
    Q_OBJECT
public:
    VisionPanelDriver(CameraTuningPanel *panel, std::unique_ptr<vision::FrameSource> source,
                      vision::VisionPipeline pipeline, QObject *parent = nullptr);
    ~VisionPanelDriver() override;

    void start(int interval_ms = 15);
    void stop();
    // Processes the newest frame now, if there is one; true when it did.
    bool tick();
    const vision::VisionPipeline &pipeline() const { return *m_runner->pipeline(m_cameraId); }
    int framesShown() const { return m_shown; }
    vision::CaptureWorker::Status captureStatus() const { return *m_runner->status(m_cameraId); }

private:
    CameraTuningPanel *m_panel;
    int m_cameraId;
    std::unique_ptr<vision::VisionRunner> m_runner;
    QTimer m_timer;
    int m_shown = 0;
};

} // namespace ssl::widgets
