// The Workbench's panels as one table: each panel's title, draw function and default
// rectangle per layout. The View menu, the first-frame visibility and the layout all
// iterate it, so a new panel is one draw function plus one table row (panel_table.cpp).
// Each draw function draws inside its own ImGui window whose placement the Workbench
// has already set. No ImGui or VTK here: panels include what they use.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace cp::views {
class Workbench;

enum class Panel { Field, Camera, ColorSpace, ColorsTable, RunControl, WorldEditor, Export, Count };

// Which panels a frame shows and how they are placed.
enum class Layout { All, Field, Camera, ColorSpace, Editor, Run, Export, Count };
// all|field|camera|colorspace|editor|run (field + camera + run control)|export (colors + export)
std::optional<Layout> layoutFromString(const std::string& s);

// A rectangle in fractions of the area below the menu bar; w == 0: not in the layout.
struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
  bool shown() const { return w > 0; }
};

struct PanelSpec {
  Panel panel;
  const char* title;  // also the ImGui window name
  void (*draw)(Workbench&);
  std::array<PanelRect, static_cast<size_t>(Layout::Count)> rects;  // indexed by Layout
};

// One rectangle per panel, indexed by Panel.
using PanelRects = std::array<PanelRect, static_cast<size_t>(Panel::Count)>;
// A layout's column of the panel table.
PanelRects tableLayout(Layout l);
// A layout file (assets/layout/default.ini): a [Layout] section with one line per panel,
// "TITLE = X Y W H" in fractions of the area below the menu bar, "0 0 0 0" for hidden.
// Throws cp::InputError naming PATH:LINE (or the missing panel).
PanelRects readLayoutFile(const std::string& path);

// Every panel once, in draw order (fixed, so overlap and focus never depend on history).
const std::array<PanelSpec, static_cast<size_t>(Panel::Count)>& panelTable();
const PanelSpec& panelSpec(Panel p);
const char* panelTitle(Panel p);

void drawFieldPanel(Workbench& wb);
void drawCameraPanel(Workbench& wb);
void drawColorSpacePanel(Workbench& wb);
void drawColorsTablePanel(Workbench& wb);
void drawRunControlPanel(Workbench& wb);
void drawWorldEditorPanel(Workbench& wb);
void drawExportPanel(Workbench& wb);

}  // namespace cp::views
