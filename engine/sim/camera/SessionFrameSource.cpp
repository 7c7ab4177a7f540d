#include "sim/camera/SessionFrameSource.h"

#include "sim/SimulationSession.h"
#include "sim/camera/SimCameraBridge.h"

#include <stdexcept>

namespace ssl::sim {

std::vector<std::unique_ptr<SessionFrameSource>>
SessionFrameSource::forEveryCamera(std::shared_ptr<SimulationSession> session)
{
    const CameraRig *rig = session ? session->rig() : nullptr;
    if (!rig)
        throw std::invalid_argument("the simulation produces no camera frames (Output::Detections)");
    auto feed = std::make_shared<Feed>();
    feed->session = std::move(session);
    std::vector<std::unique_ptr<SessionFrameSource>> out;
    for (const auto &c : rig->cameras()) {
        feed->queues[c.id];
        out.emplace_back(new SessionFrameSource(feed, c.id));
    }
    return out;
}

vision::FrameSource::Grab SessionFrameSource::grab(vision::Frame &out, QString &)
{
    std::lock_guard<std::mutex> lock(m_feed->mutex);
    std::deque<CameraFrame> &mine = m_feed->queues[m_cameraId];
    if (mine.empty()) {
        for (CameraFrame &f : m_feed->session->takeCameraFrames()) {
            auto q = m_feed->queues.find(f.cameraId);
            if (q != m_feed->queues.end())
                q->second.push_back(std::move(f));
        }
    }
    if (mine.empty())
        return Grab::NoFrame;
    CameraFrame f = std::move(mine.front());
    mine.pop_front();
    out.image = f.image;
    out.format = SimCameraBridge::formatOf(f.format);
    out.cameraId = f.cameraId;
    out.frameNumber = f.frameNumber;
    out.captureTime_s = f.captureTime_s;
    out.exposure = f.exposure;
    out.balanceBlue = f.balanceBlue;
    out.balanceRed = f.balanceRed;
    m_lastTruth = std::move(f.truth);
    return Grab::Frame;
}

bool SessionFrameSource::setWhiteBalance(double blue, double red, QString &error)
{
    std::lock_guard<std::mutex> lock(m_feed->mutex);
    if (m_feed->session->setCameraWhiteBalance(m_cameraId, blue, red))
        return true;
    error = QStringLiteral("%1: the simulation renders no such camera").arg(name());
    return false;
}

bool SessionFrameSource::setExposure(double factor, QString &error)
{
    std::lock_guard<std::mutex> lock(m_feed->mutex);
    if (m_feed->session->setCameraExposure(m_cameraId, factor))
        return true;
    error = QStringLiteral("%1: the simulation renders no such camera").arg(name());
    return false;
}

} // namespace ssl::sim
