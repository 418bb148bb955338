// frameDamage (views/frame_damage.hpp): which rectangles of the window a new frame changes.
#include <gtest/gtest.h>

#include "chromaplan/views/frame_damage.hpp"

namespace cp::views {
namespace {

// A 200x100 window with one list: a quad (two triangles) per box, each its own command.
struct Quad {
  float x0, y0, x1, y1;
  ImU32 col = 0xffffffff;
  ImTextureID tex = nullptr;
};

FrameRecord frame(const std::vector<Quad>& quads, const char* owner = "Panel") {
  FrameRecord f;
  f.displaySize = ImVec2(200, 100);
  FrameRecord::List l;
  l.owner = owner;
  for (const Quad& q : quads) {
    const auto v0 = static_cast<ImDrawIdx>(l.vtx.size());
    for (const ImVec2& p : {ImVec2(q.x0, q.y0), ImVec2(q.x1, q.y0), ImVec2(q.x1, q.y1), ImVec2(q.x0, q.y1)}) {
      ImDrawVert v{};
      v.pos = p;
      v.col = q.col;
      l.vtx.push_back(v);
    }
    const unsigned i0 = static_cast<unsigned>(l.idx.size());
    for (int k : {0, 1, 2, 0, 2, 3}) l.idx.push_back(static_cast<ImDrawIdx>(v0 + k));
    l.cmds.push_back({ImVec4(0, 0, 200, 100), q.tex, 0, i0, 6, nullptr, nullptr});
  }
  f.lists.push_back(l);
  return f;
}

ImTextureID tex(intptr_t t) {
  return reinterpret_cast<ImTextureID>(t);
}

TEST(FrameDamage, SameFrameNoDamage) {
  const FrameRecord a = frame({{10, 10, 20, 20}, {100, 50, 150, 90}});
  EXPECT_TRUE(frameDamage(a, a, {}).empty());
}

TEST(FrameDamage, ChangedColorDamagesOnlyThatQuadPlusAPixel) {
  const FrameRecord a = frame({{10, 10, 20, 20}, {100, 50, 150, 90}});
  const FrameRecord b = frame({{10, 10, 20, 20}, {100, 50, 150, 90, 0xff0000ff}});
  const auto d = frameDamage(a, b, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], (PixelRect{99, 49, 151, 91}));
}

TEST(FrameDamage, MovedQuadDamagesOldAndNewPlace) {
  const FrameRecord a = frame({{10, 10, 20, 20}});
  const FrameRecord b = frame({{60, 10, 70, 20}});
  const auto d = frameDamage(a, b, {});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], (PixelRect{9, 9, 21, 21}));
  EXPECT_EQ(d[1], (PixelRect{59, 9, 71, 21}));
}

TEST(FrameDamage, NewPixelsInATextureDamageWhereItIsShown) {
  const FrameRecord a = frame({{10, 10, 20, 20}, {100, 50, 150, 90, 0xffffffff, tex(7)}});
  auto d = frameDamage(a, a, {tex(7)});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], (PixelRect{99, 49, 151, 91}));
  EXPECT_TRUE(frameDamage(a, a, {tex(8)}).empty());  // a texture not shown
}

TEST(FrameDamage, NewLayoutDamagesTheWindowThenAndNow) {
  const FrameRecord a = frame({{10, 10, 20, 20}});
  const FrameRecord b = frame({{10, 10, 20, 20}, {30, 10, 40, 20}});  // one more command
  const auto d = frameDamage(a, b, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], (PixelRect{9, 9, 41, 21}));
}

TEST(FrameDamage, UnmatchedFramesAndLargeDamageRedrawAll) {
  const PixelRect all{0, 0, 200, 100};
  const FrameRecord a = frame({{10, 10, 20, 20}});
  FrameRecord resized = a;
  resized.displaySize = ImVec2(300, 100);
  EXPECT_EQ(frameDamage(a, resized, {}), std::vector<PixelRect>{(PixelRect{0, 0, 300, 100})});
  EXPECT_EQ(frameDamage(a, frame({{10, 10, 20, 20}}, "Other"), {}), std::vector<PixelRect>{all});
  const FrameRecord big = frame({{0, 0, 190, 90}});
  EXPECT_EQ(frameDamage(big, frame({{0, 0, 190, 90, 0xff00ff00}}), {}), std::vector<PixelRect>{all});
}

TEST(FrameDamage, TouchingRectanglesMerge) {
  const FrameRecord a = frame({{10, 10, 20, 20}, {21, 10, 30, 20}});
  const FrameRecord b = frame({{10, 10, 20, 20, 0xff0000ff}, {21, 10, 30, 20, 0xff0000ff}});
  EXPECT_EQ(frameDamage(a, b, {}), std::vector<PixelRect>{(PixelRect{9, 9, 31, 21})});
}

void opaqueStart(const ImDrawList*, const ImDrawCmd*) {}

TEST(FrameDamage, OpaqueImageCoversWhatIsBehindIt) {
  FrameRecord f = frame({{0, 0, 200, 100}, {50, 20, 150, 80, 0xffffffff, tex(7)}});
  FrameRecord::List& l = f.lists[0];
  // The image's command follows the callback that turns blending off.
  l.cmds.insert(l.cmds.begin() + 1, {ImVec4(0, 0, 200, 100), nullptr, 0, 6, 0, opaqueStart, nullptr});
  const auto c = opaqueCover(f, PixelRect{40, 10, 160, 90}, opaqueStart);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->cmd, 2u);
  EXPECT_EQ(c->covered, (PixelRect{50, 20, 150, 80}));
  EXPECT_FALSE(opaqueCover(f, PixelRect{40, 10, 160, 90}, nullptr).has_value());  // another callback
  const auto rest = around(PixelRect{40, 10, 160, 90}, c->covered);
  long area = 0;
  for (const auto& r : rest) area += r.area();
  EXPECT_EQ(area + c->covered.area(), (PixelRect{40, 10, 160, 90}).area());
}

}  // namespace
}  // namespace cp::views
