#include <stdexcept>

#include "chromaplan/views/panels/panels.hpp"

namespace cp::views {

namespace {

constexpr PanelRect kOff{};
constexpr PanelRect kFull{0, 0, 1, 1};

// Rows in draw order; columns: All, Field, Camera, ColorSpace, Editor, Run, Export.
// "All": editor and colors on the left quarter, field and run control in the middle
// half, camera, color space and export on the right.
const std::array<PanelSpec, static_cast<size_t>(Panel::Count)> kPanels = {{
    {Panel::WorldEditor,
     "World editor",
     drawWorldEditorPanel,
     {{{0, 0, 0.24f, 0.62f}, kOff, kOff, kOff, {0, 0, 0.36f, 1}, kOff, kOff}}},
    {Panel::ColorsTable,
     "Colors",
     drawColorsTablePanel,
     {{{0, 0.62f, 0.24f, 0.38f}, kOff, kOff, kOff, kOff, kOff, {0, 0, 0.55f, 1}}}},
    {Panel::Field,
     "Field 3D",
     drawFieldPanel,
     {{{0.24f, 0, 0.48f, 0.72f}, kFull, kOff, kOff, {0.36f, 0, 0.64f, 1}, {0, 0, 0.55f, 0.70f}, kOff}}},
    {Panel::RunControl,
     "Run control",
     drawRunControlPanel,
     {{{0.24f, 0.72f, 0.48f, 0.28f}, kOff, kOff, kOff, kOff, {0, 0.70f, 1, 0.30f}, kOff}}},
    {Panel::Camera,
     "Camera",
     drawCameraPanel,
     {{{0.72f, 0, 0.28f, 0.40f}, kOff, kFull, kOff, kOff, {0.55f, 0, 0.45f, 0.70f}, kOff}}},
    {Panel::ColorSpace,
     "Color space",
     drawColorSpacePanel,
     {{{0.72f, 0.40f, 0.28f, 0.45f}, kOff, kOff, kFull, kOff, kOff, kOff}}},
    {Panel::Export,
     "Export",
     drawExportPanel,
     {{{0.72f, 0.85f, 0.28f, 0.15f}, kOff, kOff, kOff, kOff, kOff, {0.55f, 0, 0.45f, 1}}}},
}};

}  // namespace

const std::array<PanelSpec, static_cast<size_t>(Panel::Count)>& panelTable() {
  return kPanels;
}

const PanelSpec& panelSpec(Panel p) {
  for (const PanelSpec& s : kPanels)
    if (s.panel == p) return s;
  throw std::logic_error("panel missing from the panel table");
}

const char* panelTitle(Panel p) {
  return panelSpec(p).title;
}

std::optional<Layout> layoutFromString(const std::string& s) {
  static const struct {
    const char* name;
    Layout layout;
  } kNames[] = {{"all", Layout::All},       {"field", Layout::Field},
                {"camera", Layout::Camera}, {"colorspace", Layout::ColorSpace},
                {"editor", Layout::Editor}, {"run", Layout::Run},
                {"export", Layout::Export}};
  for (const auto& n : kNames)
    if (s == n.name) return n.layout;
  return std::nullopt;
}

}  // namespace cp::views
