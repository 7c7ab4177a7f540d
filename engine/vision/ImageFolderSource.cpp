#include "vision/ImageFolderSource.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>

namespace ssl::vision {

ImageFolderSource::ImageFolderSource(QString folder, int cameraId, double frameRate_hz)
    : m_folder(std::move(folder)), m_cameraId(cameraId), m_period_s(1.0 / frameRate_hz)
{
}

bool ImageFolderSource::open(QString &error)
{
    QDir dir(m_folder);
    if (!dir.exists()) {
        error = QStringLiteral("%1: no such folder").arg(m_folder);
        return false;
    }
    m_files.clear();
    for (const QString &f : dir.entryList({"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.tif", "*.tiff", "*.PNG", "*.JPG"},
                                          QDir::Files, QDir::Name))
        m_files << dir.filePath(f);
    if (m_files.isEmpty()) {
        error = QStringLiteral("%1: no images (png, jpg, bmp, tif) in the folder").arg(m_folder);
        return false;
    }
    m_next = 0;
    return true;
}

FrameSource::Grab ImageFolderSource::grab(Frame &out, QString &error)
{
    while (m_next < m_files.size()) {
        const QString file = m_files[m_next];
        const int index = m_next++;
        const cv::Mat image = cv::imread(file.toStdString(), cv::IMREAD_COLOR);
        if (image.empty()) {
            error = QStringLiteral("%1: cannot read the image").arg(file);
            return Grab::Error;
        }
        out.image = image;
        out.format = ImageFormat::Bgr;
        out.cameraId = m_cameraId;
        out.frameNumber = static_cast<std::uint64_t>(index);
        out.captureTime_s = index * m_period_s;
        return Grab::Frame;
    }
    return Grab::End;
}

} // namespace ssl::vision
