#include "vision/VideoCaptureSource.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace ssl::vision {

VideoCaptureSource::VideoCaptureSource(QString spec, int cameraId) : m_spec(std::move(spec)), m_cameraId(cameraId)
{
    static const QRegularExpression index(QStringLiteral("^\\d{1,3}$"));
    m_live = index.match(m_spec).hasMatch() || m_spec.startsWith(QLatin1String("/dev/")) ||
             m_spec.contains(QLatin1String("://"));
    m_clock.start();
}

bool VideoCaptureSource::open(QString &error)
{
    m_capture.release();
    // A plain file that is not there: say so without asking every OpenCV backend.
    if (!m_live && !m_spec.contains(QLatin1Char('%')) && !QFileInfo::exists(m_spec)) {
        error = QStringLiteral("%1: no such file").arg(m_spec);
        return false;
    }
    bool ok = false;
    try {
        static const QRegularExpression index(QStringLiteral("^\\d{1,3}$"));
        if (index.match(m_spec).hasMatch())
            ok = m_capture.open(m_spec.toInt());
        else if (m_spec.startsWith(QLatin1String("/dev/")))
            ok = m_capture.open(m_spec.toStdString(), cv::CAP_V4L2);
        else
            ok = m_capture.open(m_spec.toStdString());
    } catch (const cv::Exception &e) {
        error = QStringLiteral("%1: %2").arg(m_spec, QString::fromStdString(e.msg));
        return false;
    }
    m_knob = ExposureKnob::Unknown; // a reopened camera is asked again
    m_exposure = 1.0;
    m_balanceProbed = false;
    m_balanceBlue = m_balanceRed = 1.0;
    if (!ok || !m_capture.isOpened()) {
        const bool isPath = !m_live && !m_spec.contains(QLatin1Char('%'));
        error = isPath && !QFileInfo::exists(m_spec) ? QStringLiteral("%1: no such file").arg(m_spec)
                                                     : QStringLiteral("%1: cannot open the video source").arg(m_spec);
        return false;
    }
    return true;
}

FrameSource::Grab VideoCaptureSource::grab(Frame &out, QString &error)
{
    if (!m_capture.isOpened()) {
        error = QStringLiteral("%1: not open").arg(m_spec);
        return Grab::Error;
    }
    cv::Mat image;
    bool ok = false;
    try {
        ok = m_capture.read(image);
    } catch (const cv::Exception &e) {
        error = QStringLiteral("%1: %2").arg(m_spec, QString::fromStdString(e.msg));
        return Grab::Error;
    }
    if (!ok || image.empty()) {
        if (!m_live)
            return Grab::End;
        error = QStringLiteral("%1: the camera stopped delivering frames").arg(m_spec);
        return Grab::Error;
    }
    if (image.type() == CV_8UC1) {
        cv::Mat bgr;
        cv::merge(std::vector<cv::Mat>{image, image, image}, bgr);
        image = bgr;
    }
    if (image.type() != CV_8UC3) {
        error = QStringLiteral("%1: unsupported pixel type %2").arg(m_spec).arg(image.type());
        return Grab::Error;
    }
    out.image = image;
    out.format = ImageFormat::Bgr;
    out.cameraId = m_cameraId;
    out.frameNumber = m_next++;
    out.exposure = m_exposure;
    out.balanceBlue = m_balanceBlue;
    out.balanceRed = m_balanceRed;
    const double pos_ms = m_live ? 0.0 : m_capture.get(cv::CAP_PROP_POS_MSEC);
    out.captureTime_s = m_live || !(pos_ms > 0.0) ? 1e-9 * double(m_clock.nsecsElapsed()) : 1e-3 * pos_ms;
    return Grab::Frame;
}

bool VideoCaptureSource::setExposure(double factor, QString &error)
{
    if (!m_live) {
        error = QStringLiteral("%1: a file or image sequence has no exposure to set").arg(m_spec);
        return false;
    }
    if (!m_capture.isOpened()) {
        error = QStringLiteral("%1: not open").arg(m_spec);
        return false;
    }
    if (!(factor > 0.0) || !std::isfinite(factor)) {
        error = QStringLiteral("%1: exposure factor %2 is not positive").arg(m_spec).arg(factor);
        return false;
    }
    const QString backend = QString::fromStdString(m_capture.getBackendName());
    try {
        if (m_knob == ExposureKnob::Unknown) {
            // The camera's own auto exposure would fight the station's: manual mode (V4L2 takes 1 =
            // V4L2_EXPOSURE_MANUAL; other backends' DirectShow-style 0.25). Not every backend has it.
            if (!m_capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 1.0))
                m_capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 0.25);
            m_knob = ExposureKnob::None;
            const double exposure = m_capture.get(cv::CAP_PROP_EXPOSURE);
            const double gain = m_capture.get(cv::CAP_PROP_GAIN);
            // The value read back is the probe: a backend without the control answers 0 or −1.
            if (exposure > 0.0 && m_capture.set(cv::CAP_PROP_EXPOSURE, exposure))
                m_knob = ExposureKnob::Exposure, m_baseValue = exposure;
            else if (gain > 0.0 && m_capture.set(cv::CAP_PROP_GAIN, gain))
                m_knob = ExposureKnob::Gain, m_baseValue = gain;
            else
                m_knobError = QStringLiteral("%1: the %2 backend lets neither the exposure (CAP_PROP_EXPOSURE) nor the "
                                             "gain (CAP_PROP_GAIN) of this camera be set; auto exposure has no effect "
                                             "(set the camera's exposure by hand, e.g. v4l2-ctl)")
                                  .arg(m_spec, backend.isEmpty() ? QStringLiteral("video") : backend);
        }
        if (m_knob == ExposureKnob::None) {
            error = m_knobError;
            return false;
        }
        const int prop = m_knob == ExposureKnob::Exposure ? cv::CAP_PROP_EXPOSURE : cv::CAP_PROP_GAIN;
        if (!m_capture.set(prop, m_baseValue * factor)) {
            error = QStringLiteral("%1: the %2 backend refused %3 = %4").arg(m_spec, backend,
                                   m_knob == ExposureKnob::Exposure ? QStringLiteral("CAP_PROP_EXPOSURE") : QStringLiteral("CAP_PROP_GAIN"))
                        .arg(m_baseValue * factor);
            return false;
        }
    } catch (const cv::Exception &e) {
        error = QStringLiteral("%1: %2").arg(m_spec, QString::fromStdString(e.msg));
        return false;
    }
    m_exposure = factor;
    return true;
}

bool VideoCaptureSource::setWhiteBalance(double blue, double red, QString &error)
{
    if (!m_live || !m_capture.isOpened()) {
        error = QStringLiteral("%1: %2").arg(m_spec, m_live ? QStringLiteral("not open")
                                                            : QStringLiteral("a file or image sequence has no white balance to set"));
        return false;
    }
    const QString backend = QString::fromStdString(m_capture.getBackendName());
    try {
        if (!m_balanceProbed) {
            m_balanceProbed = true;
            m_capture.set(cv::CAP_PROP_AUTO_WB, 0.0); // the camera's own would fight the station's
            const double b = m_capture.get(cv::CAP_PROP_WHITE_BALANCE_BLUE_U), r = m_capture.get(cv::CAP_PROP_WHITE_BALANCE_RED_V);
            if (b > 0.0 && r > 0.0 && m_capture.set(cv::CAP_PROP_WHITE_BALANCE_BLUE_U, b)
                && m_capture.set(cv::CAP_PROP_WHITE_BALANCE_RED_V, r))
                m_baseBlue = b, m_baseRed = r;
        }
        if (!(m_baseBlue > 0.0)) {
            error = QStringLiteral("%1: the %2 backend does not let this camera's white balance be set "
                                   "(CAP_PROP_WHITE_BALANCE_BLUE_U / _RED_V); auto exposure sets the exposure alone")
                        .arg(m_spec, backend.isEmpty() ? QStringLiteral("video") : backend);
            return false;
        }
        if (!m_capture.set(cv::CAP_PROP_WHITE_BALANCE_BLUE_U, m_baseBlue * blue)
            || !m_capture.set(cv::CAP_PROP_WHITE_BALANCE_RED_V, m_baseRed * red)) {
            error = QStringLiteral("%1: the %2 backend refused the white balance %3 / %4")
                        .arg(m_spec, backend).arg(m_baseBlue * blue).arg(m_baseRed * red);
            return false;
        }
    } catch (const cv::Exception &e) {
        error = QStringLiteral("%1: %2").arg(m_spec, QString::fromStdString(e.msg));
        return false;
    }
    m_balanceBlue = blue, m_balanceRed = red;
    return true;
}

} // namespace ssl::vision
