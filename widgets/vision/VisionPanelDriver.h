#pragma once

#include "vision/CaptureWorker.h"
#include "vision/VisionPipeline.h"

#include <QObject>
#include <QTimer>

#include <memory>

namespace ssl::widgets {

class CameraTuningPanel;

// Standalone use of the tuning panel (and its test): runs one pipeline on a
// frame source (captured on its own thread) on a timer and shows every new
// frame in the panel; the panel's new thresholds and calibration go straight
// into the pipeline. In the station the engine does this instead.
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
    const vision::VisionPipeline &pipeline() const { return *m_pipeline; }
    int framesShown() const { return m_shown; }
    vision::CaptureWorker::Status captureStatus() const { return m_capture->status(); }

private:
    CameraTuningPanel *m_panel;
    std::unique_ptr<vision::CaptureWorker> m_capture;
    std::unique_ptr<vision::VisionPipeline> m_pipeline;
    QTimer m_timer;
    int m_shown = 0;
};

} // namespace ssl::widgets
