#include "widgets/vision/VisionPanelDriver.h"

#include "widgets/vision/CameraTuningPanel.h"
#include "vision/VisionLog.h"

namespace ssl::widgets {

using namespace ssl::vision;

VisionPanelDriver::VisionPanelDriver(CameraTuningPanel *panel, std::unique_ptr<FrameSource> source,
                                     VisionPipeline pipeline, QObject *parent)
    : QObject(parent), m_panel(panel), m_cameraId(pipeline.cameraId()),
      m_runner(std::make_unique<VisionRunner>(pipeline.thresholds(), pipeline.config()))
{
    m_panel->setThresholds(pipeline.thresholds());
    m_panel->setCalibration(pipeline.calibration());
    m_runner->addCamera(std::move(pipeline), std::move(source), VisionRunner::Capture::Threaded);
    connect(m_panel, &CameraTuningPanel::thresholdsChanged, this,
            [this](const ColorThresholds &t) { m_runner->setThresholds(t, false); });
    connect(m_panel, &CameraTuningPanel::calibrationChanged, this,
            [this](int, const CameraCalibration &c) { m_runner->setCalibration(m_cameraId, c); });
    connect(m_panel, &CameraTuningPanel::onlineColorUpdateChanged, this, [this](bool on) {
        VisionConfig c = m_runner->config();
        c.onlineColorUpdate = on;
        m_runner->setConfig(c);
    });
    connect(m_panel, &CameraTuningPanel::autoExposureChanged, this, [this](bool on) {
        VisionConfig c = m_runner->config();
        c.autoExposure = on;
        m_runner->setConfig(c);
    });
    connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
}

VisionPanelDriver::~VisionPanelDriver()
{
    m_runner->stop();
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
    const VisionRunner::Step step = m_runner->step();
    for (const VisionRunner::Event &e : step.events)
        qCWarning(lcVision) << "panel driver: frame skipped:" << e.message;
    if (step.cameras.empty())
        return false;
    std::optional<VisionSnapshot> s = m_runner->snapshot(m_cameraId, 1.0);
    if (!s)
        return false;
    m_panel->showSnapshot(*s);
    ++m_shown;
    return true;
}

} // namespace ssl::widgets
