// World editor: object list, add/remove/duplicate, pose/region editing, start
// pose, live constraint check (offenders red here and in the 3D view), undo/redo.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chromaplan/util/math.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/panels/text_fit.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {
namespace {

const ImVec4 kBad(1.0f, 0.35f, 0.35f, 1.0f);

std::string uniqueId(const World& w, const std::string& base) {
  auto taken = [&](const std::string& id) {
    return std::any_of(w.objects.begin(), w.objects.end(), [&](const WorldObject& o) { return o.id == id; });
  };
  if (!taken(base)) return base;
  for (int n = 2;; ++n) {
    const std::string id = base + "_" + std::to_string(n);
    if (!taken(id)) return id;
  }
}

int firstLabelColor(const World& w) {
  for (int i = 0; i < static_cast<int>(w.colors.size()); ++i)
    if (!w.colors[i].background && w.colors[i].name != "green" && w.colors[i].name != "white") return i;
  return w.colors.empty() ? -1 : 0;
}

WorldObject makePanel(const World& w) {
  WorldObject o;
  o.id = uniqueId(w, "panel");
  o.kind = ObjectKind::Panel;
  RegionDef r;
  r.colorIndex = firstLabelColor(w);
  r.color = r.colorIndex >= 0 ? w.colors[r.colorIndex].name : "";
  r.offset = Eigen::Vector3d(0, 0, 0.15);
  r.width = 0.3;
  r.height = 0.3;
  o.regions.push_back(r);
  return o;
}

WorldObject makeBeacon(const World& w) {
  WorldObject o;
  o.id = uniqueId(w, "beacon");
  o.kind = ObjectKind::Beacon;
  const char* bands[] = {"white", "pink", "yellow"};
  for (int i = 0; i < 3; ++i) {
    RegionDef r;
    r.colorIndex = w.colorIndex(bands[i]);
    if (r.colorIndex < 0) r.colorIndex = firstLabelColor(w);
    r.color = r.colorIndex >= 0 ? w.colors[r.colorIndex].name : "";
    r.width = 0.1;
    r.height = i == 0 ? 0.2 : 0.1;
    r.offset = Eigen::Vector3d(0, 0, i == 0 ? 0.1 : 0.25 + 0.1 * (i - 1));
    r.billboard = true;
    o.regions.push_back(r);
  }
  return o;
}

bool dragDouble(const char* label, double& v, float speed, double lo, double hi, const char* fmt, double scale = 1) {
  float f = static_cast<float>(v / scale);
  const bool ch = ImGui::DragFloat(label, &f, speed, static_cast<float>(lo), static_cast<float>(hi), fmt);
  if (ch) v = f * scale;
  return ch;
}

// Call right after a drag widget whose value is already applied to doc.mutableWorld():
// the whole drag becomes one undo step, a click without change none.
void trackItemEdit(WorldDocument& doc, const char* what) {
  if (ImGui::IsItemActivated()) doc.beginContinuousEdit();
  if (ImGui::IsItemDeactivated()) doc.endContinuousEdit(what, ImGui::IsItemDeactivatedAfterEdit());
}

}  // namespace

void drawWorldEditorPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::WorldEditor), &wb.visible(Panel::WorldEditor))) {
    ImGui::End();
    return;
  }
  WorldDocument& doc = wb.document();
  const World& w = doc.world();
  const auto bad = doc.violatingObjects();
  auto isBad = [&](int i) { return std::binary_search(bad.begin(), bad.end(), i); };
  ImGui::Text("%s%s", w.name.c_str(), doc.dirty() ? "  [unsaved]" : "");
  textFit(doc.path().empty() ? "(not saved yet)" : doc.path().c_str(), true);

  if (ImGui::Button("Add panel")) {
    WorldObject o = makePanel(w);
    doc.edit("add " + o.id, [&](World& x) { x.objects.push_back(o); });
    doc.select(static_cast<int>(doc.world().objects.size()) - 1);
  }
  ImGui::SameLine();
  if (ImGui::Button("Add beacon")) {
    WorldObject o = makeBeacon(w);
    doc.edit("add " + o.id, [&](World& x) { x.objects.push_back(o); });
    doc.select(static_cast<int>(doc.world().objects.size()) - 1);
  }
  const int sel = doc.selected();
  ImGui::BeginDisabled(sel < 0);
  ImGui::SameLine();
  if (ImGui::Button("Duplicate") && sel >= 0) {
    WorldObject o = w.objects[sel];
    o.id = uniqueId(w, o.id + "_copy");
    o.pose.x += 0.3;
    doc.edit("duplicate " + w.objects[sel].id, [&](World& x) { x.objects.push_back(o); });
    doc.select(static_cast<int>(doc.world().objects.size()) - 1);
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove") && sel >= 0) {
    const std::string id = w.objects[sel].id;
    doc.edit("remove " + id, [&](World& x) { x.objects.erase(x.objects.begin() + sel); });
    doc.select(-1);
  }
  ImGui::EndDisabled();

  // Object list.
  const float listH = std::max(80.0f, ImGui::GetContentRegionAvail().y * 0.33f);
  if (ImGui::BeginChild("objects", ImVec2(0, listH), true)) {
    for (int i = 0; i < static_cast<int>(doc.world().objects.size()); ++i) {
      const WorldObject& o = doc.world().objects[i];
      char label[160];
      std::snprintf(label, sizeof label, "%s%s  (%s)", isBad(i) ? "! " : "", o.id.c_str(), toString(o.kind));
      if (isBad(i)) ImGui::PushStyleColor(ImGuiCol_Text, kBad);
      if (ImGui::Selectable(label, i == doc.selected())) doc.select(i);
      if (isBad(i)) ImGui::PopStyleColor();
    }
  }
  ImGui::EndChild();

  // Selected object.
  const int s = doc.selected();
  if (s >= 0 && s < static_cast<int>(doc.world().objects.size())) {
    World& mw = doc.mutableWorld();
    WorldObject& o = mw.objects[s];
    ImGui::PushID(s);
    ImGui::Text("Object %s", o.id.c_str());
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    if (dragDouble("x (m)", o.pose.x, 0.01f, -4, 4, "%.3f")) doc.worldChanged();
    trackItemEdit(doc, "move x");
    if (dragDouble("y (m)", o.pose.y, 0.01f, -3, 3, "%.3f")) doc.worldChanged();
    trackItemEdit(doc, "move y");
    if (dragDouble("yaw (deg)", o.pose.theta, 1.0f, -360, 360, "%.1f", kDegToRad)) doc.worldChanged();
    trackItemEdit(doc, "rotate");
    for (int r = 0; r < static_cast<int>(o.regions.size()); ++r) {
      RegionDef& rd = o.regions[r];
      ImGui::PushID(r);
      char hdr[64];
      std::snprintf(hdr, sizeof hdr, "region %d: %s", r, rd.color.c_str());
      if (ImGui::TreeNode(hdr)) {
        if (ImGui::BeginCombo("color", rd.color.c_str())) {
          for (int c = 0; c < static_cast<int>(mw.colors.size()); ++c)
            if (ImGui::Selectable(mw.colors[c].name.c_str(), c == rd.colorIndex) && c != rd.colorIndex) {
              const std::string name = mw.colors[c].name;
              doc.edit("recolor", [&](World& x) {
                x.objects[s].regions[r].color = name;
                x.objects[s].regions[r].colorIndex = c;
              });
            }
          ImGui::EndCombo();
        }
        // `o`/`rd` may be stale after edit() above; re-fetch.
        RegionDef& rr = doc.mutableWorld().objects[s].regions[r];
        if (dragDouble("width (m)", rr.width, 0.005f, 0.01, 6, "%.3f")) doc.worldChanged();
        trackItemEdit(doc, "resize");
        if (dragDouble("height (m)", rr.height, 0.005f, 0.01, 6, "%.3f")) doc.worldChanged();
        trackItemEdit(doc, "resize");
        if (dragDouble("centre z (m)", rr.offset.z(), 0.005f, 0, 3, "%.3f")) doc.worldChanged();
        trackItemEdit(doc, "lift");
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
    ImGui::PopItemWidth();
    ImGui::PopID();
  } else {
    ImGui::TextDisabled("select an object (list or top-down view)");
  }

  ImGui::Separator();
  {
    Pose2& st = doc.mutableWorld().start;
    ImGui::Text("Start pose");
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.28f);
    if (dragDouble("##sx", st.x, 0.01f, -3, 3, "x %.2f")) doc.worldChanged();
    trackItemEdit(doc, "start x");
    ImGui::SameLine();
    if (dragDouble("##sy", st.y, 0.01f, -2, 2, "y %.2f")) doc.worldChanged();
    trackItemEdit(doc, "start y");
    ImGui::SameLine();
    if (dragDouble("##st", st.theta, 1.0f, -360, 360, "%.0f deg", kDegToRad)) doc.worldChanged();
    trackItemEdit(doc, "start heading");
    ImGui::PopItemWidth();
  }

  ImGui::Separator();
  const auto& vs = doc.violations();
  if (vs.empty()) {
    ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "Constraints: OK");
  } else {
    ImGui::TextColored(kBad, "Constraints: %zu violation(s)", vs.size());
    for (size_t i = 0; i < vs.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      if (wrappedSelectable("##violation", vs[i].message.c_str(), ImGui::ColorConvertFloat4ToU32(kBad)))
        doc.select(vs[i].objectA);
      ImGui::PopID();
    }
  }
  ImGui::End();
}

}  // namespace cp::views
