#include "sim/camera/SyntheticFrameSource.h"

#include "sim/camera/SimCameraBridge.h"

#include <algorithm>
#include <thread>

namespace ssl::sim {

SyntheticFrameSource::SyntheticFrameSource(SyntheticCamera camera, WorldProvider world, std::uint64_t frameLimit,
                                           double frameRate_hz)
    : m_camera(std::move(camera)), m_world(std::move(world)), m_limit(frameLimit),
      m_period_s(frameRate_hz > 0.0 ? 1.0 / frameRate_hz : 0.0)
{
}

vision::FrameSource::Grab SyntheticFrameSource::grab(vision::Frame &out, QString &error)
{
    if (m_limit > 0 && m_next >= m_limit)
        return Grab::End;
    if (m_period_s > 0.0) {
        const auto now = std::chrono::steady_clock::now();
        if (m_due > now)
            std::this_thread::sleep_until(m_due);
        m_due = std::max(now, m_due) + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(m_period_s));
    }
    try {
        const std::uint64_t n = m_next++;
        CameraFrame f = m_camera.render(m_world(n), n);
        out.image = f.image;
        out.format = SimCameraBridge::formatOf(f.format);
        out.cameraId = f.cameraId;
        out.frameNumber = f.frameNumber;
        out.captureTime_s = f.captureTime_s;
        out.exposure = f.exposure;
        out.balanceBlue = f.balanceBlue;
        out.balanceRed = f.balanceRed;
        m_lastTruth = std::move(f.truth);
    } catch (const std::exception &e) {
        error = QStringLiteral("%1: %2").arg(name(), QString::fromUtf8(e.what()));
        return Grab::Error;
    }
    return Grab::Frame;
}

} // namespace ssl::sim
