// Text that does not fit where it is drawn: a line cut off by its column shows the
// whole text in a tooltip, a clickable message wraps to the panel's width, and a row of
// buttons or checkboxes flows onto the next line.
// Included by panels only (it uses ImGui).
#pragma once

#include <imgui.h>

namespace cp::views {

// ImGui::TextUnformatted, with a tooltip of the whole text when it is wider than the space left.
inline void textFit(const char* text, bool disabled = false) {
  const bool cut = ImGui::CalcTextSize(text).x > ImGui::GetContentRegionAvail().x;
  if (disabled) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(text);
  if (disabled) ImGui::PopStyleColor();
  if (cut && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// Before an item `width` wide: stays on the line of the last item if it fits there, else
// starts a new line (toolbars and button rows that would be cut off in a narrow panel).
inline void sameLineIfFits(float width) {
  const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}
inline float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label).x + ImGui::GetStyle().FramePadding.x * 2;
}
inline float checkboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

// A Selectable whose label wraps to the available width (ImGui's Selectable does not wrap).
inline bool wrappedSelectable(const char* id, const char* text, ImU32 color) {
  const float wrap = ImGui::GetContentRegionAvail().x;
  const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, wrap);
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::Selectable(id, false, 0, ImVec2(0, size.y));
  ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), pos, color, text, nullptr, wrap);
  return clicked;
}

}  // namespace cp::views
