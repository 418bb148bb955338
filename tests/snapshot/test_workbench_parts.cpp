// The Workbench's GL-free parts, without a display: the run player (frames, play
// state, stepping, reset), the panel table (every panel once, layouts inside the
// screen and not overlapping) and the CPU side of the camera and map-slice textures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/camera_image.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/run_player.hpp"

namespace cp::views {
namespace {

// Ten frames at 30 fps; the phase changes at frame 5, the color at frame 7.
class FakeTimeline : public RunTimeline {
 public:
  std::string describe() const override { return "fake"; }
  int frameCount() const override { return 10; }
  int nextPhaseFrame(int f) const override { return f < 5 ? 5 : -1; }
  int nextColorFrame(int f) const override { return f < 7 ? 7 : -1; }
  RunState state(int frame) const override {
    RunState s;
    s.frame = frame;
    s.phase = frame < 5 ? "Walk" : "Learn";
    return s;
  }
};

TEST(RunPlayer, FramesAreClampedAndReported) {
  RunPlayer p;
  int notified = 0;
  p.setListener([&] { ++notified; });
  p.setFrame(3);  // no timeline: nothing happens
  EXPECT_EQ(notified, 0);
  p.setTimeline(std::make_unique<FakeTimeline>());
  EXPECT_EQ(p.frame(), 0);
  EXPECT_EQ(notified, 1);
  p.setFrame(42);
  EXPECT_EQ(p.frame(), 9);
  EXPECT_EQ(p.state().frame, 9);
  EXPECT_EQ(p.state().phase, "Learn");
  p.setFrame(9);  // unchanged: not reported again
  EXPECT_EQ(notified, 2);
  p.setFrame(-5);
  EXPECT_EQ(p.frame(), 0);
  p.stepPhase();
  EXPECT_EQ(p.frame(), 5);
  p.stepColor();
  EXPECT_EQ(p.frame(), 7);
  p.stepPhase();  // no further phase change: the last frame
  EXPECT_EQ(p.frame(), 9);
}

TEST(RunPlayer, PlaysAtTheTimelineRateAndStopsAtTheEnd) {
  RunPlayer p;
  p.setTimeline(std::make_unique<FakeTimeline>());
  p.advance(1.0);  // paused: no motion
  EXPECT_EQ(p.frame(), 0);
  p.togglePlaying();
  p.advance(0.05);  // 1.5 frames at 30 fps
  EXPECT_EQ(p.frame(), 1);
  p.advance(0.05);  // the carried half frame makes it 3
  EXPECT_EQ(p.frame(), 3);
  p.advance(10.0);
  EXPECT_EQ(p.frame(), 9);
  EXPECT_TRUE(p.playing());
  p.advance(0.1);  // at the end: stops
  EXPECT_FALSE(p.playing());
}

TEST(RunPlayer, SpeedScalesPlaybackWithinAQuarterAndFourTimes) {
  RunPlayer p;
  p.setTimeline(std::make_unique<FakeTimeline>());
  p.setPlaying(true);
  p.setSpeed(4);
  p.advance(0.05);  // 1.5 frames at 30 fps, times 4: 6
  EXPECT_EQ(p.frame(), 6);
  p.setFrame(0);
  p.setSpeed(0.25);
  p.advance(0.2);  // 6 frames of real time, a quarter of them
  EXPECT_EQ(p.frame(), 1);
  p.setSpeed(100);
  EXPECT_EQ(p.speed(), RunPlayer::kMaxSpeed);
  p.setSpeed(0);
  EXPECT_EQ(p.speed(), RunPlayer::kMinSpeed);
  p.faster();
  p.faster();
  EXPECT_EQ(p.speed(), 1.0);
  p.slower();
  p.slower();
  p.slower();  // clamped at a quarter
  EXPECT_EQ(p.speed(), 0.25);
}

TEST(RunPlayer, ResetDropsTheRun) {
  RunPlayer p;
  int notified = 0;
  p.setListener([&] { ++notified; });
  p.setTimeline(std::make_unique<FakeTimeline>());
  p.setFrame(4);
  p.setPlaying(true);
  p.updateState([](RunState& s) { s.event = "stream frame"; });
  EXPECT_EQ(p.state().event, "stream frame");
  EXPECT_EQ(notified, 3);
  EXPECT_EQ(p.poll(), RunPlayer::JobOutcome::None);  // no job
  p.reset();
  EXPECT_EQ(notified, 4);
  EXPECT_EQ(p.timeline(), nullptr);
  EXPECT_EQ(p.frame(), 0);
  EXPECT_FALSE(p.playing());
  EXPECT_TRUE(p.state().phase.empty());
}

TEST(PanelTable, EveryPanelOnceAndLayoutsTileTheScreen) {
  const auto& table = panelTable();
  std::set<int> panels;
  std::set<std::string> titles;
  for (const PanelSpec& s : table) {
    panels.insert(static_cast<int>(s.panel));
    titles.insert(s.title);
    EXPECT_NE(s.draw, nullptr);
    EXPECT_STREQ(panelTitle(s.panel), s.title);
  }
  EXPECT_EQ(panels.size(), static_cast<size_t>(Panel::Count));
  EXPECT_EQ(titles.size(), static_cast<size_t>(Panel::Count));
  for (int l = 0; l < static_cast<int>(Layout::Count); ++l) {
    double area = 0;
    int shown = 0;
    for (size_t i = 0; i < table.size(); ++i) {
      const PanelRect& a = table[i].rects[l];
      if (!a.shown()) continue;
      ++shown;
      area += a.w * a.h;
      EXPECT_GE(a.x, 0);
      EXPECT_GE(a.y, 0);
      EXPECT_LE(a.x + a.w, 1.0f + 1e-6f) << table[i].title << " in layout " << l;
      EXPECT_LE(a.y + a.h, 1.0f + 1e-6f) << table[i].title << " in layout " << l;
      for (size_t j = i + 1; j < table.size(); ++j) {
        const PanelRect& b = table[j].rects[l];
        if (!b.shown()) continue;
        const bool apart = a.x + a.w <= b.x + 1e-6f || b.x + b.w <= a.x + 1e-6f || a.y + a.h <= b.y + 1e-6f ||
                           b.y + b.h <= a.y + 1e-6f;
        EXPECT_TRUE(apart) << table[i].title << " overlaps " << table[j].title << " in layout " << l;
      }
    }
    EXPECT_GT(shown, 0) << "layout " << l;
    EXPECT_NEAR(area, 1.0, 1e-5) << "layout " << l << " leaves part of the screen empty";
  }
  EXPECT_EQ(layoutFromString("editor"), Layout::Editor);
  EXPECT_EQ(layoutFromString("Editor"), std::nullopt);
}

// The shipped default layout is the snapshots' "all" layout, so the README's
// screenshots show what a new user's first start shows.
TEST(LayoutFile, DefaultLayoutIsTheSnapshotLayout) {
  const std::string path = assetPath("layout/default.ini");
  ASSERT_FALSE(path.empty()) << "no assets/layout/default.ini under " << dataDir();
  const PanelRects file = readLayoutFile(path), table = tableLayout(Layout::All);
  for (const PanelSpec& s : panelTable()) {
    const PanelRect &a = file[static_cast<size_t>(s.panel)], &b = table[static_cast<size_t>(s.panel)];
    EXPECT_FLOAT_EQ(a.x, b.x) << s.title;
    EXPECT_FLOAT_EQ(a.y, b.y) << s.title;
    EXPECT_FLOAT_EQ(a.w, b.w) << s.title;
    EXPECT_FLOAT_EQ(a.h, b.h) << s.title;
  }
}

std::string layoutError(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / "chromaplan_layout_test.ini").string();
  std::ofstream(path) << text;
  try {
    readLayoutFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LayoutFile, BadLinesNameTheFileAndLine) {
  std::string all = "[Layout]\n";
  for (const PanelSpec& s : panelTable()) all += std::string(s.title) + " = 0 0 0 0\n";
  EXPECT_EQ(layoutError(all), "");  // every panel hidden is a layout
  EXPECT_NE(layoutError("[Layout]\nField 3D = 0 0 1\n").find(":2: panel 'Field 3D': expected four fractions"),
            std::string::npos);
  EXPECT_NE(layoutError("# x\n[Layout]\nNope = 0 0 1 1\n").find(":3: unknown panel 'Nope'"), std::string::npos);
  EXPECT_NE(layoutError("[Layout]\nCamera = 0.5 0 0.6 1\n").find(":2: panel 'Camera': the rectangle must lie"),
            std::string::npos);
  EXPECT_NE(layoutError("[Layout]\nCamera = 0 0 1 1\n").find("no line for panel"), std::string::npos);
}

TEST(CameraImage, AcceptedPixelsAreTintedAndEmptyFramesGiveNothing) {
  CameraFrameView cam;
  EXPECT_TRUE(composeCameraImage(cam, nullptr, {}, -1).empty());
  cam.ycbcr = cv::Mat(4, 6, CV_8UC3, cv::Scalar(128, 128, 128));  // mid grey
  cam.accepted = cv::Mat::zeros(4, 6, CV_8UC1);
  cam.accepted.at<uint8_t>(1, 2) = 255;
  const cv::Mat rgba = composeCameraImage(cam, nullptr, {}, -1);
  ASSERT_EQ(rgba.type(), CV_8UC4);
  ASSERT_TRUE(rgba.isContinuous());
  const cv::Vec4b grey = rgba.at<cv::Vec4b>(0, 0), tinted = rgba.at<cv::Vec4b>(1, 2);
  EXPECT_EQ(grey[0], grey[2]);
  EXPECT_LT(tinted[0], grey[0]);  // cyan: less red,
  EXPECT_GT(tinted[2], grey[2]);  // more blue
  CameraOverlayOptions off;
  off.accepted = false;
  EXPECT_EQ(composeCameraImage(cam, nullptr, off, -1).at<cv::Vec4b>(1, 2), grey);
}

TEST(CameraImage, MapSliceShowsLabelsWithCrUp) {
  color::ColorModelSet set;
  const color::Label pink = set.add("pink", {250, 20, 200});
  color::ColorMap map;
  map.cell(100 >> 1, 3, 120) = pink;  // luma 100, Cb cell 3, Cr cell 120
  const auto rgba = mapSliceImage(map, set, Projection::CbCr, 100);
  const int n = color::ColorMap::kSide;
  ASSERT_EQ(rgba.size(), static_cast<size_t>(n) * n * 4);
  auto px = [&](int row, int col) { return &rgba[(static_cast<size_t>(row) * n + col) * 4]; };
  const uint8_t* p = px(n - 1 - 120, 3);
  EXPECT_EQ(p[0], 250);
  EXPECT_EQ(p[1], 20);
  EXPECT_EQ(p[2], 200);
  EXPECT_EQ(p[3], 255);
  EXPECT_EQ(px(0, 0)[0], 28);                                       // unknown: dark grey
  EXPECT_EQ(mapSliceImage(map, set, Projection::CbCr, 90)[0], 28);  // another luma plane is empty
  // Y-Cr through Cb = 7 (cell 3): Y across, Cr up.
  const auto ycr = mapSliceImage(map, set, Projection::YCr, 7);
  EXPECT_EQ(ycr[(static_cast<size_t>(n - 1 - 120) * n + 50) * 4], 250);
}

}  // namespace
}  // namespace cp::views
