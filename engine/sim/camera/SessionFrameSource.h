#pragma once

#include "sim/camera/CameraFrame.h"
#include "vision/FrameSource.h"

#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace ssl::sim {

class SimulationSession;

// The simulation session's rendered camera frames as vision frame sources,
// one per camera of its rig (the simulator implements vision's interface):
// grab() hands out the camera's next frame the session rendered, in order,
// and NoFrame when there is none yet. The cameras share the session — the
// first camera that runs dry takes every camera's new frames from it — so
// grab on one thread (the engine's). The session must render camera frames.
class SessionFrameSource : public vision::FrameSource
{
public:
    // Throws std::invalid_argument when the session renders no camera frames.
    static std::vector<std::unique_ptr<SessionFrameSource>> forEveryCamera(std::shared_ptr<SimulationSession> session);

    int cameraId() const { return m_cameraId; }
    QString name() const override { return QStringLiteral("simulated camera %1").arg(m_cameraId); }
    bool isLive() const override { return true; }
    bool open(QString &) override { return true; }
    void close() override {}
    Grab grab(vision::Frame &out, QString &error) override;
    // The session's camera renders with this exposure from its next frame (SyntheticCamera::setExposure).
    bool setExposure(double factor, QString &error) override;
    bool setWhiteBalance(double blue, double red, QString &error) override;
    // What the last grabbed frame really shows (ground truth stays on the simulator's side).
    const std::vector<ObjectTruth> &lastTruth() const { return m_lastTruth; }

private:
    struct Feed
    {
        std::shared_ptr<SimulationSession> session;
        std::mutex mutex;
        std::map<int, std::deque<CameraFrame>> queues;
    };
    SessionFrameSource(std::shared_ptr<Feed> feed, int cameraId) : m_feed(std::move(feed)), m_cameraId(cameraId) {}

    std::shared_ptr<Feed> m_feed;
    int m_cameraId;
    std::vector<ObjectTruth> m_lastTruth;
};

} // namespace ssl::sim
