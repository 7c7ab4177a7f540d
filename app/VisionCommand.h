#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station vision`: runs the vision pipeline headless on a frame source
// (the synthetic camera, a camera, a video file, an image folder/pattern) and
// prints one JSON object per frame (detections + per-stage timings) and a
// summary — with accuracy against the ground truth for the synthetic camera.
class VisionCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("vision"); }
    QString summary() const override { return QStringLiteral("Run the vision pipeline headless on a camera, file or the simulator"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
