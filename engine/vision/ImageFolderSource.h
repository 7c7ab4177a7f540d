#pragma once

#include "vision/FrameSource.h"

#include <QStringList>

namespace ssl::vision {

// Still images in a folder (png, jpg, jpeg, bmp, tif, tiff), in name order,
// one frame each at a nominal frame rate. A file that cannot be read is
// reported and skipped.
class ImageFolderSource : public FrameSource
{
public:
    explicit ImageFolderSource(QString folder, int cameraId = 0, double frameRate_hz = 60.0);

    QString name() const override { return m_folder; }
    bool isLive() const override { return false; }
    bool open(QString &error) override;
    void close() override {}
    Grab grab(Frame &out, QString &error) override;

    const QStringList &files() const { return m_files; }

private:
    QString m_folder;
    int m_cameraId;
    double m_period_s;
    QStringList m_files;
    int m_next = 0;
};

} // namespace ssl::vision
