// Layout files (assets/layout/default.ini): where each panel of the interactive GUI goes
// the first time it opens (before imgui.ini remembers the user's arrangement).
#include <sstream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/read_file.hpp"
#include "chromaplan/views/panels/panels.hpp"

namespace cp::views {

PanelRects tableLayout(Layout l) {
  PanelRects r{};
  for (const PanelSpec& s : panelTable()) r[static_cast<size_t>(s.panel)] = s.rects[static_cast<size_t>(l)];
  return r;
}

PanelRects readLayoutFile(const std::string& path) {
  std::istringstream in(readFileText(path));
  PanelRects rects{};
  std::array<bool, static_cast<size_t>(Panel::Count)> seen{};
  std::string line;
  bool inLayout = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto at = [&] { return path + ":" + std::to_string(n) + ": "; };
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#' || line[b] == ';') continue;
    line = line.substr(b, line.find_last_not_of(" \t\r") - b + 1);
    if (line.front() == '[') {
      inLayout = line == "[Layout]";
      continue;
    }
    if (!inLayout) continue;  // room for other sections
    const size_t eq = line.find('=');
    if (eq == std::string::npos) throw InputError(at() + "expected 'PANEL = X Y W H', got '" + line + "'");
    std::string title = line.substr(0, eq);
    title.erase(title.find_last_not_of(" \t") + 1);
    const PanelSpec* spec = nullptr;
    for (const PanelSpec& s : panelTable())
      if (title == s.title) spec = &s;
    if (!spec) throw InputError(at() + "unknown panel '" + title + "'");
    std::istringstream v(line.substr(eq + 1));
    PanelRect r;
    std::string extra;
    if (!(v >> r.x >> r.y >> r.w >> r.h) || (v >> extra))
      throw InputError(at() + "panel '" + title + "': expected four fractions X Y W H");
    const bool hidden = r.x == 0 && r.y == 0 && r.w == 0 && r.h == 0;
    if (!hidden && !(r.x >= 0 && r.y >= 0 && r.w > 0 && r.h > 0 && r.x + r.w <= 1.0001f && r.y + r.h <= 1.0001f))
      throw InputError(at() + "panel '" + title + "': the rectangle must lie inside 0..1 (0 0 0 0 hides it)");
    rects[static_cast<size_t>(spec->panel)] = r;
    seen[static_cast<size_t>(spec->panel)] = true;
  }
  for (const PanelSpec& s : panelTable())
    if (!seen[static_cast<size_t>(s.panel)])
      throw InputError(path + ": [Layout] has no line for panel '" + std::string(s.title) + "'");
  return rects;
}

}  // namespace cp::views
