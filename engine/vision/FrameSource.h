#pragma once

#include "vision/Frame.h"

#include <QString>

namespace ssl::vision {

// Where images come from: a camera, a video file, an image folder, the
// synthetic camera. open() and grab() may block (that is what CaptureWorker's
// thread is for); they never throw — problems come back as Grab::Error with
// a message naming the source.
class FrameSource
{
public:
    enum class Grab {
        Frame, // `out` holds a new frame
        End,   // a finite source (file, folder) has no more frames
        Error, // the source failed or disappeared; reopen to retry
        NoFrame, // a polled source (the simulator's cameras) has no new frame yet; ask again later
    };

    virtual ~FrameSource() = default;
    virtual QString name() const = 0;
    // A live source (camera, stream) can come back after an error; a file cannot.
    virtual bool isLive() const = 0;
    virtual bool open(QString &error) = 0;
    virtual void close() = 0;
    virtual Grab grab(Frame &out, QString &error) = 0;
};

} // namespace ssl::vision
