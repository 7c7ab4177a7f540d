#pragma once

#include "vision/FrameSource.h"

#include <QString>

#include <memory>

namespace ssl::vision {

// A frame source from a command-line style spec: a camera index ("0"), a
// device path ("/dev/video0"), a folder of images, or anything else
// cv::VideoCapture opens (video file, image pattern "img_%04d.png", URL).
// ("sim" is the synthetic camera; it needs a world, so the caller builds it.)
class FrameSourceFactory
{
public:
    static std::unique_ptr<FrameSource> create(const QString &spec, int cameraId = 0);
};

} // namespace ssl::vision
