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
    // The auto-exposure loop (ExposureControl): the exposure as a factor of
    // the one the source opened with, for the frames from now on (a frame
    // says in Frame::exposure which it was taken with). False, with the
    // reason in `error`, for a source that cannot (a file, a backend without
    // the control); the default.
    virtual bool setExposure(double factor, QString &error)
    {
        (void)factor;
        error = QStringLiteral("%1: cannot set its exposure (not a camera with exposure control)").arg(name());
        return false;
    }
    // The same for the white balance: blue and red gains against green, as
    // factors of the ones the source opened with (Frame::balanceBlue/Red).
    virtual bool setWhiteBalance(double blue, double red, QString &error)
    {
        (void)blue, (void)red;
        error = QStringLiteral("%1: cannot set its white balance").arg(name());
        return false;
    }
};

} // namespace ssl::vision
