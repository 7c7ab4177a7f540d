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
    // A live camera: the first call switches the camera's own auto exposure
    // off and reads its exposure (CAP_PROP_EXPOSURE) as factor 1; each call
    // then sets that × factor. Where the backend has no exposure control, the
    // same with the sensor gain (CAP_PROP_GAIN, taken as linear); neither,
    // or a file or stream: false with the reason.
    bool setExposure(double factor, QString &error) override;
    // The same with the white balance: the camera's auto white balance off
    // (CAP_PROP_AUTO_WB), CAP_PROP_WHITE_BALANCE_BLUE_U / _RED_V as read then
    // × the factors; false with the reason where the backend has neither.
    bool setWhiteBalance(double blue, double red, QString &error) override;

private:
    // Which property carries the exposure, found on the first setExposure.
    enum class ExposureKnob { Unknown, Exposure, Gain, None };
    QString m_spec;
    int m_cameraId;
    bool m_live = false;
    cv::VideoCapture m_capture;
    std::uint64_t m_next = 0;
    ExposureKnob m_knob = ExposureKnob::Unknown;
    double m_baseValue = 0.0; // the knob's value at factor 1
    double m_exposure = 1.0;  // the factor set last (Frame::exposure)
    QString m_knobError;
    bool m_balanceProbed = false;
    double m_baseBlue = 0.0, m_baseRed = 0.0; // 0: not settable
    double m_balanceBlue = 1.0, m_balanceRed = 1.0;
    QElapsedTimer m_clock;
};

} // namespace ssl::vision
