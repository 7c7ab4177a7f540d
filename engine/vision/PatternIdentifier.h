#pragma once

#include "core/DetectionFrame.h"
#include "vision/FieldBlob.h"
#include "vision/VisionConfig.h"

#include <vector>

namespace ssl::vision {

// Turns team-colour centre blobs and marker blobs (on the robot-top plane)
// into robot poses and ids.
class PatternIdentifier
{
public:
    // Thesis 4.2.3: a centre patch and the purple front patch nearest to it
    // within [thesisFrontMin_m, thesisFrontMax_m] give position (the centre)
    // and orientation (towards the front patch). Every robot gets `id`.
    static std::vector<RobotDetection> thesis(Team team, int id, const std::vector<FieldBlob> &centres,
                                              const std::vector<FieldBlob> &fronts, const VisionConfig &config);
    // SSL standard patterns: the four pink/green dots 65 mm around a centre;
    // the widest angular gap between neighbouring dots is the front (the
    // front pair is 114.8° apart, the sides 90°, the rear pair 65.1°), which
    // names each dot's corner; the corners' colours give the id (0–15); a
    // weighted rigid fit of the model pattern to all five dots gives
    // position and orientation. Centres with fewer than four dots, or an
    // unknown colour combination, give no robot.
    static std::vector<RobotDetection> ssl(Team team, const std::vector<FieldBlob> &centres,
                                           const std::vector<FieldBlob> &markers, const VisionConfig &config);
    // Duplicate rejection: one detection per id (the most confident), and of
    // two robots closer than duplicateDistance_m only the more confident.
    static void removeDuplicates(std::vector<RobotDetection> &robots, const VisionConfig &config);
};

} // namespace ssl::vision
