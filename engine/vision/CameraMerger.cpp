#include "vision/CameraMerger.h"

#include <algorithm>
#include <cmath>

namespace ssl::vision {

DetectionFrame CameraMerger::merge(const std::vector<DetectionFrame> &frames, double sameBall_m)
{
    DetectionFrame out;
    out.cameraId = kMergedCameraId;
    if (frames.empty())
        return out;
    struct RobotSum
    {
        RobotDetection first;
        double w = 0.0;
        Eigen::Vector2d pos = Eigen::Vector2d::Zero();
        double c = 0.0, s = 0.0, conf = 0.0;
    };
    std::vector<RobotSum> robots;
    struct BallSum
    {
        BallDetection first;
        double w = 0.0;
        Eigen::Vector2d pos = Eigen::Vector2d::Zero();
        double conf = 0.0;
    };
    std::vector<BallSum> balls;
    double t = 0.0, sent = 0.0;
    for (const DetectionFrame &f : frames) {
        out.frameNumber = std::max(out.frameNumber, f.frameNumber);
        t += f.captureTime_s;
        sent = std::max(sent, f.sentTime_s);
        for (const RobotDetection &r : f.robots) {
            auto it = std::find_if(robots.begin(), robots.end(), [&](const RobotSum &s) { return s.first.robot == r.robot; });
            if (it == robots.end()) {
                robots.push_back({r});
                it = robots.end() - 1;
            }
            const double w = std::max(r.confidence, 1e-6);
            it->w += w;
            it->pos += w * r.position_m;
            it->c += w * std::cos(r.orientation_rad);
            it->s += w * std::sin(r.orientation_rad);
            it->conf = std::max(it->conf, r.confidence);
        }
        for (const BallDetection &b : f.balls) {
            auto it = std::find_if(balls.begin(), balls.end(), [&](const BallSum &s) {
                return (s.pos / s.w - b.position_m).norm() < sameBall_m;
            });
            if (it == balls.end()) {
                balls.push_back({b});
                it = balls.end() - 1;
            }
            const double w = std::max(b.confidence, 1e-6);
            it->w += w;
            it->pos += w * b.position_m;
            it->conf = std::max(it->conf, b.confidence);
        }
    }
    out.captureTime_s = t / double(frames.size());
    out.sentTime_s = sent;
    for (const RobotSum &s : robots) {
        RobotDetection r = s.first;
        r.position_m = s.pos / s.w;
        r.orientation_rad = std::atan2(s.s, s.c);
        r.confidence = s.conf;
        out.robots.push_back(r);
    }
    for (const BallSum &s : balls) {
        BallDetection b = s.first;
        b.position_m = s.pos / s.w;
        b.confidence = s.conf;
        out.balls.push_back(b);
    }
    std::sort(out.balls.begin(), out.balls.end(),
              [](const BallDetection &a, const BallDetection &b) { return a.confidence > b.confidence; });
    return out;
}

} // namespace ssl::vision
