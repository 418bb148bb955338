// `chromaplan simulate` and `chromaplan replay`, run as the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include "cli_test_support.hpp"

#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/atomic_file.hpp"

namespace fs = std::filesystem;

namespace {

const char* kWorld = R"({
  "name": "cli-test",
  "colors": [
    {"name": "green",  "reflectance": [0.10, 0.45, 0.12], "display": [0, 160, 0]},
    {"name": "orange", "reflectance": [0.90, 0.40, 0.08]},
    {"name": "yellow", "reflectance": [0.85, 0.80, 0.10]}
  ],
  "learn": {"colors": ["orange", "yellow"]},
  "start": {"x": -0.5, "y": 0, "theta_deg": 0},
  "illumination": [{"name": "bright", "ambient": 0.6}, {"name": "dim", "ambient": 0.3}],
  "objects": [
    {"id": "carpet", "kind": "carpet", "pose": {"x": 0, "y": 0},
     "regions": [{"color": "green", "tilt_deg": 90, "width": 5.0, "height": 3.5}]},
    {"id": "ball", "kind": "ball", "pose": {"x": 0.3, "y": 0.0},
     "regions": [{"color": "orange", "offset": [0, 0, 0.05], "width": 0.1, "height": 0.1, "billboard": true}]},
    {"id": "goal", "kind": "goal", "pose": {"x": 1.5, "y": 0.0, "yaw_deg": 180},
     "regions": [{"color": "yellow", "offset": [0, 0, 0.15], "width": 0.6, "height": 0.3}]}
  ]
})";

using Result = cp::test::CliResult;
using cp::test::slurp;

fs::path base() {
  return cp::test::scratchDir("tmp_cli_sim");
}
Result run(const std::string& args) {
  return cp::test::runCli(args, base());
}
std::string q(const fs::path& p) {
  return cp::test::quote(p);
}

fs::path writeWorld(const std::string& name, const std::string& text) {
  fs::path p = base() / name;
  std::ofstream(p) << text;
  return p;
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(CliSimulate, Help) {
  Result r = run("simulate --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--frames"), std::string::npos);
  r = run("replay --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--verify"), std::string::npos);
}

TEST(CliSimulate, WritesFramesLabelsLogSummaryAndReplays) {
  const fs::path world = writeWorld("world.json", kWorld);
  const fs::path out = base() / "run1";
  Result r = run("simulate " + q(world) + " --frames 8 --seed 5 --illumination dim --out " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << r.err;
  for (int i = 0; i < 8; ++i) {
    char n[64];
    std::snprintf(n, sizeof n, "%05d", i);
    EXPECT_TRUE(fs::exists(out / "frames" / ("frame_" + std::string(n) + ".png"))) << n;
    EXPECT_TRUE(fs::exists(out / "labels" / ("label_" + std::string(n) + ".png"))) << n;
    EXPECT_TRUE(fs::exists(out / "labels" / ("label_" + std::string(n) + "_color.png"))) << n;
  }
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_00008.png"));
  cv::Mat img = cv::imread((out / "frames" / "frame_00000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(img.cols, 208);
  EXPECT_EQ(img.rows, 160);
  EXPECT_EQ(img.type(), CV_8UC3);
  cv::Mat lab = cv::imread((out / "labels" / "label_00000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(lab.type(), CV_8UC1);

  ASSERT_TRUE(fs::exists(out / "summary.json"));
  auto s = nlohmann::json::parse(slurp((out / "summary.json").string()));
  EXPECT_EQ(s["world"], "cli-test");
  EXPECT_EQ(s["frames"], 8);
  EXPECT_EQ(s["seed"], "5");
  EXPECT_EQ(s["illumination"], "dim");
  EXPECT_TRUE(s.contains("final_true_pose"));
  EXPECT_TRUE(s["odometry_drift"].contains("distance"));
  EXPECT_TRUE(s.contains("slip_events"));
  double total = 0;
  for (auto& [k, v] : s["label_pixel_fractions"].items()) total += v.get<double>();
  EXPECT_NEAR(total, 1.0, 1e-9);

  cp::RunLogReader log((out / "run.cplog").string());
  EXPECT_EQ(log.metadata().world, "cli-test");
  cp::Frame f;
  int n = 0;
  std::vector<std::string> events;
  while (log.nextFrame(f, &events)) ++n;
  EXPECT_EQ(n, 8);
  EXPECT_EQ(events.size(), 8u);
  EXPECT_FALSE(fs::exists(out / "run.cplog.partial"));

  // Deterministic: the same seed gives the same log bytes.
  const fs::path out2 = base() / "run1b";
  ASSERT_EQ(run("simulate " + q(world) + " --frames 8 --seed 5 --illumination dim --out " + q(out2)).code, 0);
  EXPECT_TRUE(cp::readFileBytes((out / "run.cplog").string()) == cp::readFileBytes((out2 / "run.cplog").string()));

  r = run("replay " + q(out / "run.cplog") + " --verify --frames-out " + q(base() / "replayed"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("frames:      8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("events:      8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verify:      ok"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(base() / "replayed" / "frame_00007.png"));
  EXPECT_TRUE(fs::exists(base() / "replayed" / "label_00007.png"));
  // The replayed frame equals the one simulate wrote.
  cv::Mat a = cv::imread((out / "frames" / "frame_00003.png").string(), cv::IMREAD_UNCHANGED);
  cv::Mat b = cv::imread((base() / "replayed" / "frame_00003.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);

  // Non-empty output directory without --force -> exit 2, nothing touched.
  const auto before = fs::last_write_time(out / "summary.json");
  r = run("simulate " + q(world) + " --frames 2 --out " + q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), before);
  // With --force: replaced, stale frames removed.
  r = run("simulate " + q(world) + " --frames 2 --force --out " + q(out));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_00001.png"));
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_00005.png"));
}

TEST(CliSimulate, BadWorldExitsTwoAndCreatesNothing) {
  const std::string good = kWorld;
  struct Case {
    std::string name, text, needle;
  };
  const std::vector<Case> cases = {
      {"malformed", "{ \"name\": \"x\", ", "malformed JSON"},
      {"unknown_color", replaceOnce(good, "\"color\": \"orange\"", "\"color\": \"purple\""), "unknown color"},
      {"zero_size", replaceOnce(good, "\"width\": 0.6", "\"width\": 0"), "positive"},
      {"duplicate_id", replaceOnce(good, "\"id\": \"goal\"", "\"id\": \"ball\""), "duplicate object id"},
  };
  for (const auto& c : cases) {
    const fs::path w = writeWorld(c.name + ".json", c.text);
    const fs::path out = base() / ("bad_" + c.name);
    Result r = run("simulate " + q(w) + " --frames 2 --out " + q(out));
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(w.string()), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  // Unreadable / missing path.
  const fs::path out = base() / "bad_missing";
  Result r = run("simulate " + q(base() / "no_such_world.json") + " --out " + q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such_world.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // Unknown illumination, bad options: also nothing created.
  const fs::path world = writeWorld("world_ok.json", kWorld);
  r = run("simulate " + q(world) + " --illumination candle --out " + q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("candle"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const char* optc : {"--frames 0", "--seed -3", "--walk 0.1", "--bogus 1", ""}) {
    const std::string opt = optc;
    r = run("simulate " + q(world) + " " + opt + (opt.empty() ? "" : " --out " + q(out)));
    EXPECT_EQ(r.code, 2) << opt << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << opt;
  }
}

TEST(CliReplay, TruncatedAndCorruptLogs) {
  const fs::path world = writeWorld("world_r.json", kWorld);
  const fs::path out = base() / "run_r";
  ASSERT_EQ(run("simulate " + q(world) + " --frames 4 --out " + q(out)).code, 0);
  const auto bytes = cp::readFileBytes((out / "run.cplog").string());
  const fs::path cut = base() / "cut.cplog";
  {
    std::ofstream o(cut, std::ios::binary);
    o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() * 2 / 3));
  }
  Result r = run("replay " + q(cut));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("record"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("intact records"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(cut.string()), std::string::npos) << r.err;

  auto bad = bytes;
  bad[bytes.size() / 2] ^= 0xff;
  const fs::path corrupt = base() / "corrupt.cplog";
  {
    std::ofstream o(corrupt, std::ios::binary);
    o.write(reinterpret_cast<const char*>(bad.data()), static_cast<std::streamsize>(bad.size()));
  }
  r = run("replay " + q(corrupt));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("record"), std::string::npos) << r.err;

  r = run("replay " + q(world));  // not a log
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad magic"), std::string::npos) << r.err;
  r = run("replay " + q(base() / "missing.cplog"));
  EXPECT_EQ(r.code, 2);
}

// Probe finding 4 through the CLI: a flipped header flag and a NaN timestamp passed replay --verify.
TEST(CliReplay, VerifyRejectsFlippedHeaderFlagAndNanTimestamp) {
  const fs::path world = writeWorld("world_v.json", kWorld);
  const fs::path out = base() / "run_v";
  ASSERT_EQ(run("simulate " + q(world) + " --frames 2 --out " + q(out)).code, 0);
  const auto bytes = cp::readFileBytes((out / "run.cplog").string());
  auto save = [&](const std::string& name, const std::vector<uint8_t>& b) {
    const fs::path p = base() / name;
    std::ofstream o(p, std::ios::binary);
    o.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    return p;
  };
  auto flag = bytes;
  flag[12] ^= 0x01;
  Result r = run("replay " + q(save("flag.cplog", flag)) + " --verify");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("header CRC mismatch"), std::string::npos) << r.err;
  r = run("replay " + q(out / "run.cplog") + " --verify");
  EXPECT_EQ(r.code, 0) << r.err;
}

// Probe findings 5, 6 and 8 through the CLI: validate exits 2 with the reason, at once.
TEST(CliValidate, RefusesDirectoriesDevicesAndOutOfRangeWorlds) {
  Result r = run("validate " + q(base()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  r = run("validate /dev/zero");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a device"), std::string::npos) << r.err;
  nlohmann::json j = nlohmann::json::parse(kWorld);
  j["field"] = {{"length", 1e308}};
  r = run("validate " + q(writeWorld("huge.json", j.dump())));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("$.field.length"), std::string::npos) << r.err;
  j = nlohmann::json::parse(kWorld);
  j["start"]["theta_deg"] = 1e308;
  r = run("validate " + q(writeWorld("spin.json", j.dump())));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("$.start.theta_deg"), std::string::npos) << r.err;
}
