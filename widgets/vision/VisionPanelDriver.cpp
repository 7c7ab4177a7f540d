#include "widgets/vision/VisionPanelDriver.h"

#include "widgets/vision/CameraTuningPanel.h"
#include "vision/VisionLog.h"

#include <opencv2/imgproc.hpp>

namespace ssl::widgets {

using namespace ssl::vision;

VisionPanelDriver::VisionPanelDriver(CameraTuningPanel *panel, std::unique_ptr<FrameSource> source,
                                     VisionPipeline pipeline, QObject *parent)
    : QObject(parent), m_panel(panel), m_capture(std::make_unique<CaptureWorker>(std::move(source))),
      m_pipeline(std::make_unique<VisionPipeline>(std::move(pipeline)))
{
    m_panel->setThresholds(m_pipeline->thresholds());
    m_panel->setCalibration(m_pipeline->calibration());
    connect(m_panel, &CameraTuningPanel::thresholdsChanged, this,
            [this](const ColorThresholds &t) { m_pipeline->setThresholds(t); });
    connect(m_panel, &CameraTuningPanel::calibrationChanged, this,
            [this](int, const CameraCalibration &c) { m_pipeline->setCalibration(c); });
    connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
    m_capture->start();
}

VisionPanelDriver::~VisionPanelDriver()
{
    m_capture->stop();
}

void VisionPanelDriver::start(int interval_ms)
{
    m_timer.start(interval_ms);
}

void VisionPanelDriver::stop()
{
    m_timer.stop();
}

bool VisionPanelDriver::tick()
{
    std::optional<Frame> f = m_capture->takeLatest();
    if (!f)
        return false;
    VisionSnapshot s;
    s.cameraId = m_pipeline->cameraId();
    try {
        s.result = m_pipeline->process(f->image, f->format, static_cast<std::uint32_t>(f->frameNumber), f->captureTime_s);
    } catch (const std::exception &e) {
        qCWarning(lcVision) << "panel driver: frame skipped:" << e.what();
        return false;
    }
    switch (f->format) {
    case ImageFormat::Bgr: s.image = f->image; break;
    case ImageFormat::Yuyv: cv::cvtColor(f->image, s.image, cv::COLOR_YUV2BGR_YUYV); break;
    case ImageFormat::BayerBg: cv::cvtColor(f->image, s.image, cv::COLOR_BayerBG2BGR); break;
    }
    s.status = m_capture->status();
    m_panel->showSnapshot(s);
    ++m_shown;
    return true;
}

} // namespace ssl::widgets
