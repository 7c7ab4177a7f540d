#include "vision/VideoCaptureSource.h"

#include <QFileInfo>
#include <QRegularExpression>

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
    const double pos_ms = m_live ? 0.0 : m_capture.get(cv::CAP_PROP_POS_MSEC);
    out.captureTime_s = m_live || !(pos_ms > 0.0) ? 1e-9 * double(m_clock.nsecsElapsed()) : 1e-3 * pos_ms;
    return Grab::Frame;
}

} // namespace ssl::vision
