#pragma once

#include "vision/FrameSource.h"

#include <opencv2/videoio.hpp>

#include <QElapsedTimer>

namespace ssl::vision {

// Any cv::VideoCapture input: a camera index ("0"), a V4L2 device path
// ("/dev/video0"), a video file, an image sequence pattern ("img_%04d.png")
// or a network stream URL ("rtsp://…"). Frames arrive as BGR.
class VideoCaptureSource : public FrameSource
{
public:
    explicit VideoCaptureSource(QString spec, int cameraId = 0);

    QString name() const override { return m_spec; }
    bool isLive() const override { return m_live; }
    bool open(QString &error) override;
    void close() override { m_capture.release(); }
    Grab grab(Frame &out, QString &error) override;

private:
    QString m_spec;
    int m_cameraId;
    bool m_live = false;
    cv::VideoCapture m_capture;
    std::uint64_t m_next = 0;
    QElapsedTimer m_clock;
};

} // namespace ssl::vision
