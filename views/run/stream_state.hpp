// What the views show for a live camera stream (`chromaplan-gui --camera`): the
// newest frame, color-space samples from it and the loaded map's Gaussians.
#pragma once

#include "chromaplan/views/run_timeline.hpp"

namespace cp::color {
struct MapBundle;
}

namespace cp::views {

// Puts `frame` into `state` (camera, samples on a 4-pixel grid labelled by the frame's
// segmentation, and one Gaussian per color of `map`, none if map is null).
void applyStreamFrame(CameraFrameView frame, const color::MapBundle* map, RunState& state);

}  // namespace cp::views
