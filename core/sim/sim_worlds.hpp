// Small programmatic worlds for simulator tests and benchmarks (no files needed).
#pragma once

#include <cstdint>

#include "chromaplan/world/world.hpp"

namespace cp::sim {

// A realistic ERS-7 soccer world, ~45 regions: carpet, 12 white line segments, 4
// walls, two goals (3 panels each), 4 beacons (3 billboard bands each), 6 clutter
// panels with background colours (some close to model colours), standard lab light.
World makeSoccerWorld();

// `landmarks` landmarks scattered uniformly (seeded) over a square field sized for about one
// per `spacing`^2 square metres, for the constraint check's tests and benchmark. With
// `mixed` false all are two-band beacons (as in the probe's 2,000-beacon world); with `mixed`
// true also single-color upright panels in three sizes (rule 2 applies), flat mats and a few
// panels 5-20 m wide. Random placement makes some pairs violate the 600 mm rule.
World makeCrowdedWorld(int landmarks, uint64_t seed, double spacing = 1.0, bool mixed = false);

// Adds a colour to `w` and returns its index.
int addColor(World& w, const std::string& name, const Eigen::Vector3d& refl, bool background = false);
// Adds an object with one region; returns the object index.
int addRegionObject(World& w, ObjectKind kind, const std::string& id, const std::string& color, const Pose2& pose,
                    const Eigen::Vector3d& offset, double width, double height, double tilt = 0, double yaw = 0,
                    bool billboard = false);

}  // namespace cp::sim
