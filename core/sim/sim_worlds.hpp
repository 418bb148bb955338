// Small programmatic worlds for simulator tests and benchmarks (no files needed).
#pragma once

#include "chromaplan/world/world.hpp"

namespace cp::sim {

// A realistic ERS-7 soccer world, ~45 regions: carpet, 12 white line segments, 4
// walls, two goals (3 panels each), 4 beacons (3 billboard bands each), 6 clutter
// panels with background colours (some close to model colours), standard lab light.
World makeSoccerWorld();

// Adds a colour to `w` and returns its index.
int addColor(World& w, const std::string& name, const Eigen::Vector3d& refl, bool background = false);
// Adds an object with one region; returns the object index.
int addRegionObject(World& w, ObjectKind kind, const std::string& id, const std::string& color, const Pose2& pose,
                    const Eigen::Vector3d& offset, double width, double height, double tilt = 0, double yaw = 0,
                    bool billboard = false);

}  // namespace cp::sim
