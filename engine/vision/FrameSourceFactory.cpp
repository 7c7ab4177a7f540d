#include "vision/FrameSourceFactory.h"

#include "vision/ImageFolderSource.h"
#include "vision/VideoCaptureSource.h"

#include <QFileInfo>

namespace ssl::vision {

std::unique_ptr<FrameSource> FrameSourceFactory::create(const QString &spec, int cameraId)
{
    if (QFileInfo(spec).isDir())
        return std::make_unique<ImageFolderSource>(spec, cameraId);
    return std::make_unique<VideoCaptureSource>(spec, cameraId);
}

} // namespace ssl::vision
