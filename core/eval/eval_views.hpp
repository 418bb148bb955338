// Standing views of the world for scoring and for the reference maps, rendered
// by the camera simulator under the trial's light (no driving: a view costs one
// render, a driven pose seconds of localization).
//  - landmarkViews: the scored views that look at every landmark (each goal,
//    beacon, ball or other object carrying a schedule color), so the landmark
//    colors get enough scored pixels beside carpet and lines.
//  - referenceTrainingViews: the frames the reference maps (HLabel and the
//    Gaussian one) are built from: other distances and bearings to the same
//    landmarks plus random field views, with their own noise seeds. They never
//    share a pose or a render seed with the scored views or the drive.
#pragma once

#include <cstdint>
#include <vector>

#include "chromaplan/eval/map_score.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/sim/camera_simulator.hpp"

namespace cp {

std::vector<DriveFrame> landmarkViews(const World& world, const CameraSimulator& sim, const RobotConfig& robot,
                                      uint64_t seed);
std::vector<DriveFrame> referenceTrainingViews(const World& world, const CameraSimulator& sim, const RobotConfig& robot,
                                               uint64_t seed);

}  // namespace cp
