// `simulate --static` and `learn --camera` with pose refinement, through the CLI.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

fs::path dir() {
  return cp::test::scratchDir("tmp_cli_static");
}
std::string world() {
  return cp::test::quote(fs::path(CHROMAPLAN_SOURCE_DIR) / "worlds/default.json");
}

TEST(CliStatic, SimulateStaticWritesFramesFromOneUnmovingPose) {
  const auto r = cp::test::runCli(
      "simulate " + world() + " --static 0,-1.6,1.0,90,-25,0 --frames 4 --out " + cp::test::quote(dir() / "s"), dir());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "s/frames/frame_00003.png"));
  const auto s = nlohmann::json::parse(cp::test::slurp(dir() / "s/summary.json"));
  EXPECT_EQ(s.dump().find("\"static_camera\":null"), std::string::npos);
  for (const char* bad : {"0,-1.6,1.0,90,-25", "0,-1.6,1.0,90,-25,0,1", "0,-1.6,x,90,-25,0"})
    EXPECT_EQ(
        cp::test::runCli("simulate " + world() + " --static " + bad + " --out " + cp::test::quote(dir() / "t"), dir())
            .code,
        2)
        << bad;
  EXPECT_EQ(cp::test::runCli("simulate " + world() + " --static 0,-1.6,1.0,90,-25,0 --walk 0.1,0 --out " +
                                 cp::test::quote(dir() / "t"),
                             dir())
                .code,
            2);
}

TEST(CliStatic, LearnRefinesAPoseThatIsOffAndRefusesOneThatShowsSomethingElse) {
  ASSERT_EQ(cp::test::runCli("simulate " + world() + " --static 0,-1.6,1.0,90,-25,0 --frames 6 --out " +
                                 cp::test::quote(dir() / "s"),
                             dir())
                .code,
            0);
  const std::string cam = " --camera " + cp::test::quote(dir() / "s/frames");
  auto r = cp::test::runCli(
      "learn " + world() + cam + " --camera-pose 0.06,-1.5,1.05,92,-23,1 --out " + cp::test::quote(dir() / "out"),
      dir());
  EXPECT_EQ(r.code == 0 || r.code == 1, true) << r.err;  // 1: not every color learnt
  EXPECT_NE(r.out.find("camera pose refined"), std::string::npos) << r.out << r.err;
  const auto s = nlohmann::json::parse(cp::test::slurp(dir() / "out/summary.json"));
  EXPECT_TRUE(s["pose_refinement"]["refined"].get<bool>());
  EXPECT_LT(s["pose_refinement"]["residual_px"].get<double>(), s["pose_refinement"]["residual_px_given"].get<double>());
  EXPECT_TRUE(s["colors"]["green"]["learnt"].get<bool>());

  r = cp::test::runCli(
      "learn " + world() + cam + " --camera-pose 1.5,-1.6,1.0,130,-25,0 --out " + cp::test::quote(dir() / "wrong"),
      dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--camera-pose"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "wrong"));
}

}  // namespace
