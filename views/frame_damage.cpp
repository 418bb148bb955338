#include "chromaplan/views/frame_damage.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace cp::views {

namespace {

// More rectangles than this are drawn as their bounding box: every rectangle is one more
// pass over the draw data.
constexpr size_t kMaxRects = 8;
// Covering most of the window anyway: one pass over all of it.
constexpr double kFullShare = 0.7;

// A box in ImGui coordinates, empty while lo > hi.
struct Box {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  void add(const ImVec2& p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  void add(const Box& b) {
    if (b.x0 > b.x1) return;
    x0 = std::min(x0, b.x0), y0 = std::min(y0, b.y0), x1 = std::max(x1, b.x1), y1 = std::max(y1, b.y1);
  }
  Box clipped(const ImVec4& c) const {
    Box r{std::max(x0, c.x), std::max(y0, c.y), std::min(x1, c.z), std::min(y1, c.w)};
    if (r.x0 > r.x1 || r.y0 > r.y1) return Box{};
    return r;
  }
};

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) {
  return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

bool sameRect(const ImVec4& a, const ImVec4& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

// Everything but the clip rectangle.
bool sameCommand(const FrameRecord::Cmd& a, const FrameRecord::Cmd& b) {
  return a.texture == b.texture && a.vtxOffset == b.vtxOffset && a.idxOffset == b.idxOffset &&
         a.elemCount == b.elemCount && a.callback == b.callback && a.callbackData == b.callbackData;
}

// The triangles of command `c` of list `l` that `pick(triangle's first index)` selects, clipped.
template <class Pick>
Box commandBox(const FrameRecord::List& l, const FrameRecord::Cmd& c, Pick pick) {
  Box b;
  if (c.callback) return b;  // draws nothing itself
  for (unsigned k = c.idxOffset; k + 2 < c.idxOffset + c.elemCount && k + 2 < l.idx.size(); k += 3) {
    if (!pick(k)) continue;
    for (unsigned j = 0; j < 3; ++j) {
      const size_t v = c.vtxOffset + l.idx[k + j];
      if (v < l.vtx.size()) b.add(l.vtx[v].pos);
    }
  }
  return b.clipped(c.clip);
}

Box listBox(const FrameRecord::List& l) {
  Box b;
  for (const auto& c : l.cmds) b.add(commandBox(l, c, [](unsigned) { return true; }));
  return b;
}

PixelRect toPixels(const Box& b, const FrameRecord& f) {
  if (b.x0 > b.x1) return {};
  // Out by one pixel: antialiased edges and rounding of the scissor box.
  PixelRect r{static_cast<int>(std::floor((b.x0 - f.displayPos.x) * f.fbScale.x)) - 1,
              static_cast<int>(std::floor((b.y0 - f.displayPos.y) * f.fbScale.y)) - 1,
              static_cast<int>(std::ceil((b.x1 - f.displayPos.x) * f.fbScale.x)) + 1,
              static_cast<int>(std::ceil((b.y1 - f.displayPos.y) * f.fbScale.y)) + 1};
  r.x0 = std::max(r.x0, 0), r.y0 = std::max(r.y0, 0);
  r.x1 = std::min(r.x1, f.fbWidth()), r.y1 = std::min(r.y1, f.fbHeight());
  return r;
}

bool touch(const PixelRect& a, const PixelRect& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

std::vector<PixelRect> merged(std::vector<PixelRect> rs, const PixelRect& full) {
  rs.erase(std::remove_if(rs.begin(), rs.end(), [](const PixelRect& r) { return r.empty(); }), rs.end());
  for (bool again = true; again;) {
    again = false;
    for (size_t i = 0; i < rs.size() && !again; ++i)
      for (size_t j = i + 1; j < rs.size() && !again; ++j)
        if (touch(rs[i], rs[j])) {
          rs[i] = unite(rs[i], rs[j]);
          rs.erase(rs.begin() + static_cast<long>(j));
          again = true;
        }
  }
  if (rs.size() > kMaxRects) {
    PixelRect u = rs[0];
    for (const auto& r : rs) u = unite(u, r);
    rs = {u};
  }
  long area = 0;
  for (const auto& r : rs) area += r.area();
  if (area > kFullShare * full.area()) rs = {full};
  return rs;
}

}  // namespace

FrameRecord FrameRecord::of(const ImDrawData& d) {
  FrameRecord f;
  f.displayPos = d.DisplayPos;
  f.displaySize = d.DisplaySize;
  f.fbScale = d.FramebufferScale;
  f.lists.resize(static_cast<size_t>(d.CmdListsCount));
  for (int i = 0; i < d.CmdListsCount; ++i) {
    const ImDrawList& l = *d.CmdLists[i];
    List& out = f.lists[static_cast<size_t>(i)];
    out.owner = l._OwnerName ? l._OwnerName : "";
    out.vtx.assign(l.VtxBuffer.Data, l.VtxBuffer.Data + l.VtxBuffer.Size);
    out.idx.assign(l.IdxBuffer.Data, l.IdxBuffer.Data + l.IdxBuffer.Size);
    for (const ImDrawCmd& c : l.CmdBuffer)
      out.cmds.push_back(
          {c.ClipRect, c.TextureId, c.VtxOffset, c.IdxOffset, c.ElemCount, c.UserCallback, c.UserCallbackData});
  }
  return f;
}

std::vector<PixelRect> frameDamage(const FrameRecord& last, const FrameRecord& next,
                                   const std::vector<ImTextureID>& changedTextures) {
  const PixelRect full{0, 0, next.fbWidth(), next.fbHeight()};
  auto same2 = [](const ImVec2& a, const ImVec2& b) { return a.x == b.x && a.y == b.y; };
  if (!same2(last.displayPos, next.displayPos) || !same2(last.displaySize, next.displaySize) ||
      !same2(last.fbScale, next.fbScale) || last.lists.size() != next.lists.size())
    return {full};
  auto changed = [&](ImTextureID t) {
    return std::find(changedTextures.begin(), changedTextures.end(), t) != changedTextures.end();
  };
  std::vector<PixelRect> rects;
  for (size_t li = 0; li < next.lists.size(); ++li) {
    const FrameRecord::List &a = last.lists[li], &b = next.lists[li];
    if (a.owner != b.owner) return {full};
    bool sameShape = a.vtx.size() == b.vtx.size() && a.idx.size() == b.idx.size() && a.cmds.size() == b.cmds.size();
    for (size_t ci = 0; sameShape && ci < b.cmds.size(); ++ci) sameShape = sameCommand(a.cmds[ci], b.cmds[ci]);
    if (!sameShape) {  // the window's contents were laid out anew: all of it, then and now
      rects.push_back(toPixels(listBox(a), last));
      rects.push_back(toPixels(listBox(b), next));
      continue;
    }
    for (size_t ci = 0; ci < b.cmds.size(); ++ci) {
      const FrameRecord::Cmd &ca = a.cmds[ci], &cb = b.cmds[ci];
      const bool whole = !sameRect(ca.clip, cb.clip) || changed(cb.texture);
      auto differs = [&](unsigned k) {
        if (whole) return true;
        for (unsigned j = 0; j < 3; ++j) {
          if (a.idx[k + j] != b.idx[k + j]) return true;
          const size_t v = cb.vtxOffset + b.idx[k + j];
          if (v >= b.vtx.size() || !sameVertex(a.vtx[v], b.vtx[v])) return true;
        }
        return false;
      };
      rects.push_back(toPixels(commandBox(a, ca, differs), last));
      rects.push_back(toPixels(commandBox(b, cb, differs), next));
    }
  }
  return merged(std::move(rects), full);
}

std::optional<OpaqueCover> opaqueCover(const FrameRecord& f, const PixelRect& r, ImDrawCallback opaqueStart) {
  std::optional<OpaqueCover> best;
  for (size_t li = 0; li < f.lists.size(); ++li) {
    const FrameRecord::List& l = f.lists[li];
    for (size_t ci = 1; ci < l.cmds.size(); ++ci) {
      const FrameRecord::Cmd& c = l.cmds[ci];
      if (l.cmds[ci - 1].callback != opaqueStart || c.callback || c.elemCount != 6) continue;
      if (c.idxOffset + 6 > l.idx.size()) continue;
      // Axis-aligned: every corner is one of its bounding box's.
      Box whole;
      for (unsigned k = c.idxOffset; k < c.idxOffset + 6; ++k)
        if (c.vtxOffset + l.idx[k] < l.vtx.size()) whole.add(l.vtx[c.vtxOffset + l.idx[k]].pos);
      bool aligned = true;
      for (unsigned k = c.idxOffset; aligned && k < c.idxOffset + 6; ++k) {
        const size_t v = c.vtxOffset + l.idx[k];
        aligned = v < l.vtx.size() && (l.vtx[v].pos.x == whole.x0 || l.vtx[v].pos.x == whole.x1) &&
                  (l.vtx[v].pos.y == whole.y0 || l.vtx[v].pos.y == whole.y1);
      }
      const Box b = whole.clipped(c.clip);
      if (!aligned || b.x0 > b.x1) continue;
      // The pixels whose centers are inside, rounded inwards.
      PixelRect in{static_cast<int>(std::ceil((b.x0 - f.displayPos.x) * f.fbScale.x)),
                   static_cast<int>(std::ceil((b.y0 - f.displayPos.y) * f.fbScale.y)),
                   static_cast<int>(std::floor((b.x1 - f.displayPos.x) * f.fbScale.x)),
                   static_cast<int>(std::floor((b.y1 - f.displayPos.y) * f.fbScale.y))};
      in = {std::max(in.x0, r.x0), std::max(in.y0, r.y0), std::min(in.x1, r.x1), std::min(in.y1, r.y1)};
      if (!in.empty() && (!best || in.area() > best->covered.area())) best = OpaqueCover{li, ci, in};
    }
  }
  return best;
}

std::vector<PixelRect> around(const PixelRect& r, const PixelRect& hole) {
  std::vector<PixelRect> out{{r.x0, r.y0, r.x1, hole.y0},
                             {r.x0, hole.y1, r.x1, r.y1},
                             {r.x0, hole.y0, hole.x0, hole.y1},
                             {hole.x1, hole.y0, r.x1, hole.y1}};
  out.erase(std::remove_if(out.begin(), out.end(), [](const PixelRect& p) { return p.empty(); }), out.end());
  return out;
}

}  // namespace cp::views
