#pragma once

#include <QString>

#include <algorithm>
#include <array>
#include <vector>

namespace ssl::vision {

// What the slow online colour update (OnlineColorUpdate, issue 17) has done
// since the thresholds were last set from outside: how far each class's box
// moved, the overall gain it applies to the brightness model, the steps it
// refused because a box would have taken carpet, and what it costs.
struct OnlineUpdateStatus
{
    struct ClassMove
    {
        QString name;
        std::array<int, 3> offset{{0, 0, 0}}; // Y, Cr, Cb levels from the box it was given
        int widened = 0;                      // the most any face was moved out beyond that (levels)
        int samples = 0;                      // confirmed pixels in the last window
        double carpetShare = 0.0;             // of the carpet samples inside its box now (0–1)
    };

    bool enabled = false;
    int updates = 0;       // steps made (every VisionConfig::onlineUpdateEvery_frames frames)
    int boxMoves = 0;      // steps that moved at least one box (each one look-up table rebuild)
    int gainMoves = 0;     // steps that changed the overall gain
    int refused = 0;       // class steps not taken at all: the box would have held too much carpet
    int shrunk = 0;        // class steps cut to half for the same reason
    int starved = 0;       // class steps skipped: too few confirmed pixels
    double gain = 1.0;     // overall brightness factor on top of the calibrated model
    double maxCarpetShare = 0.0; // the largest class's carpetShare now
    std::vector<ClassMove> classes;
    // Cost on the vision thread, ms: this frame's, and the mean per frame
    // since the update was enabled (sampling + steps + blocking rebuilds).
    double frame_ms = 0.0;
    double meanPerFrame_ms = 0.0;
    double rebuild_ms = 0.0; // total time of look-up table rebuilds (any thread)
    int frames = 0;

    // The largest |offset| of any class on any channel, levels.
    int maxOffset() const
    {
        int m = 0;
        for (const ClassMove &c : classes)
            for (int o : c.offset)
                m = std::max(m, o < 0 ? -o : o);
        return m;
    }
};

} // namespace ssl::vision
