// ImGui drawing of the Color space panel's parts shared by its views: the legend of
// colors, and a 2D projection (Cb-Cr, Y-Cb or Y-Cr, as in SSL-Vision's LUT view): the
// map's plane through the slice under the Gaussians' projected 1/2/3-sigma ellipses,
// ticks every 32, and a tooltip with the hovered point's Y, Cb, Cr and map label.
// The geometry is in views/run/colorspace_projection.hpp.
#pragma once

#include <imgui.h>

#include <vector>

#include "chromaplan/views/run/colorspace_projection.hpp"
#include "chromaplan/views/view_data.hpp"

namespace cp::views {
class Workbench;

// One row per color (swatch + name; "not learnt" for a color without pixels, "not
// valid" for an invalid one), right-aligned at `topRight` on a dark backing.
void drawColorLegend(ImDrawList* dl, ImVec2 topRight, const std::vector<GaussianDisplay>& gaussians);

// Lays out the projection `p` in `size` at the cursor, with the slice wb.planeSlice[p],
// over the 3D view's box (ColorSpaceView::shownBox) with the shells it draws.
void drawColorSpacePlane(Workbench& wb, Projection p, ImVec2 size);

}  // namespace cp::views
