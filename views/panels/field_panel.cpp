// Field 3D panel: the Field3D VTK view as an image, a toolbar and object dragging
// in the top-down view (undoable).
#include <imgui.h>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

void drawFieldPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Field), &wb.visible(Panel::Field))) {
    ImGui::End();
    return;
  }
  Field3DView& view = wb.field();
  bool td = view.topDown();
  if (ImGui::Checkbox("Top-down (T)", &td)) view.setTopDown(td);
  ImGui::SameLine();
  if (ImGui::Button("Reset camera")) view.resetCamera();
  ImGui::SameLine();
  WorldDocument& doc = wb.document();
  if (!doc.violatingObjects().empty())
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%zu constraint violation(s)", doc.violations().size());
  else
    ImGui::TextDisabled(td ? "drag objects to move them" : "drag: orbit, right: pan, wheel: zoom");
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  view.drawImGui(avail, true);

  static World before;  // world at drag start (one drag at a time)
  if (auto d = view.takeDrag()) {
    World& w = doc.mutableWorld();
    if (d->object >= 0 && d->object < static_cast<int>(w.objects.size())) {
      if (d->phase == Field3DView::Drag::Phase::Begin) {
        before = w;
        doc.select(d->object);
      }
      w.objects[d->object].pose.x = d->world.x();
      w.objects[d->object].pose.y = d->world.y();
      doc.worldChanged();
      if (d->phase == Field3DView::Drag::Phase::End) {
        World after = w;
        w = before;
        doc.edit("drag " + after.objects[d->object].id, [&](World& x) { x = after; });
      }
    }
  }
  ImGui::End();
}

}  // namespace cp::views
