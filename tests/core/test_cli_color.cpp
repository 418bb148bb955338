// Runs the real `chromaplan` binary on small generated photos: learn-regions,
// segment, score, export, import. Checks exit codes (0 ok / 2 bad input) and
// that no output file appears when the input is bad.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

namespace fs = std::filesystem;
using namespace cp::color;

namespace {

class CliColor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(CHROMAPLAN_TEST_BINARY_DIR) /
           ("cli_color_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A 160x120 photo: green floor, a white bar (x 20..59, y 10..29) and an
    // orange block (x 100..139, y 60..99), pixels drawn from the soccer Gaussians.
    const ColorModelSet s = soccerModelSet();
    cv::Mat truth(120, 160, CV_8UC1, cv::Scalar(1));
    truth(cv::Rect(20, 10, 40, 20)).setTo(2);
    truth(cv::Rect(100, 60, 40, 40)).setTo(3);
    cv::RNG rng(3);
    cv::Mat ycc(truth.size(), CV_8UC3);
    for (int i = 0; i < static_cast<int>(truth.total()); ++i)
      ycc.at<cv::Vec3b>(i) = samplePixel(s, truth.at<uint8_t>(i), rng);
    cv::imwrite(p("img.png"), ycbcrToBgr(ycc));
    cv::imwrite(p("mask.png"), truth);
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  int run(const std::string& args) const {
    const std::string cmd = std::string(CHROMAPLAN_CLI) + " " + args + " >" + p("stdout.txt") + " 2>" + p("stderr.txt");
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string out() const { return cp::readFileText(p("stdout.txt")); }
  std::string err() const { return cp::readFileText(p("stderr.txt")); }
  std::string learnArgs() const {
    return "learn-regions " + p("img.png") +
           " --region green:0,40,90,70 --region white:22,12,36,16 --region orange:102,62,36,36";
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CliColor, HelpForEveryCommand) {
  for (const char* c : {"masks", "learn-regions", "segment", "score", "export", "import"}) {
    EXPECT_EQ(run(std::string(c) + " --help"), 0) << c;
    EXPECT_NE(out().find("usage: chromaplan"), std::string::npos) << c;
  }
}

TEST_F(CliColor, LearnSegmentScore) {
  ASSERT_EQ(run(learnArgs() + " --out " + p("map.cpmap")), 0) << err();
  const MapBundle b = loadCpmap(p("map.cpmap"));
  ASSERT_EQ(b.set.size(), 3u);
  EXPECT_EQ(b.set.at(2).name, "white");
  EXPECT_NEAR(b.set.at(2).stats.mean(0), 215, 3);

  // No silent overwrite; --force allows it.
  const auto before = fs::last_write_time(p("map.cpmap"));
  EXPECT_EQ(run(learnArgs() + " --out " + p("map.cpmap")), 2);
  EXPECT_NE(err().find("--force"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(p("map.cpmap")), before);
  EXPECT_EQ(run(learnArgs() + " --out " + p("map.cpmap") + " --force"), 0) << err();

  ASSERT_EQ(run("segment " + p("map.cpmap") + " " + p("img.png") + " --out " + p("seg.png") + " --labels-out " +
                p("lab.png")),
            0)
      << err();
  const cv::Mat seg = cv::imread(p("seg.png")), lab = cv::imread(p("lab.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(seg.size(), cv::Size(160, 120));
  EXPECT_EQ(seg.at<cv::Vec3b>(20, 40), cv::Vec3b(255, 255, 255));  // white bar in white
  EXPECT_EQ(lab.at<uint8_t>(80, 120), 3);
  ASSERT_EQ(run("segment " + p("map.cpmap") + " " + p("img.png") + " --blend 0.5 --out " + p("blend.png")), 0) << err();

  ASSERT_EQ(run("score " + p("map.cpmap") + " " + p("img.png") + " --labels " + p("mask.png") +
                " --classes 1=green,2=white,3=orange --json"),
            0)
      << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_GT(j["accuracy"].get<double>(), 0.95);
  ASSERT_EQ(j["classes"].size(), 3u);
  EXPECT_GT(j["classes"][1]["recall"].get<double>(), 0.9);
  EXPECT_EQ(j["scored_pixels"].get<int>(), 160 * 120);
  // Text output and ignored values: only class 2 scored.
  ASSERT_EQ(run("score " + p("map.cpmap") + " " + p("img.png") + " --labels " + p("mask.png") + " --classes 2=white"),
            0);
  EXPECT_NE(out().find("800 pixels"), std::string::npos) << out();
}

// Issue 10: `segment --blend` drew unknown pixels as the photo itself, so an
// unlabelled field looked like a green-tinted one; now they are hatched.
TEST_F(CliColor, BlendHatchesUnknownPixels) {
  // With a bound, so that magenta (far from every color) is unknown.
  ASSERT_EQ(run(learnArgs() + " --unknown-bound 3.5 --out " + p("map.cpmap")), 0) << err();
  const cv::Vec3b magenta(255, 0, 255);  // BGR, far from green, white and orange
  cv::imwrite(p("magenta.png"), cv::Mat(8, 8, CV_8UC3, cv::Scalar(magenta[0], magenta[1], magenta[2])));
  ASSERT_EQ(run("segment " + p("map.cpmap") + " " + p("magenta.png") + " --blend 0.5 --out " + p("seg.png") +
                " --labels-out " + p("lab.png")),
            0)
      << err();
  EXPECT_NE(out().find("unknown: 100% (hatched)"), std::string::npos) << out();
  const cv::Mat seg = cv::imread(p("seg.png")), lab = cv::imread(p("lab.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(cv::countNonZero(lab), 0) << "every pixel must be unknown for this test";
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_NE(seg.at<cv::Vec3b>(y, x), magenta) << x << "," << y;
  EXPECT_EQ(seg.at<cv::Vec3b>(0, 0), cv::Vec3b(kHatchGrey, kHatchGrey, kHatchGrey));  // on a stripe
  EXPECT_EQ(seg.at<cv::Vec3b>(5, 5), cv::Vec3b(102, 0, 102));                         // the photo dimmed to 40%
  // Without --blend unknown stays black.
  ASSERT_EQ(run("segment " + p("map.cpmap") + " " + p("magenta.png") + " --out " + p("black.png")), 0) << err();
  EXPECT_EQ(cv::countNonZero(cv::imread(p("black.png"), cv::IMREAD_GRAYSCALE)), 0);
}

TEST_F(CliColor, LearnFromMaskAndRegionsJson) {
  ASSERT_EQ(run("learn-regions " + p("img.png") + " --mask " + p("mask.png") +
                " --classes 1=green,2=white,3=orange --out " + p("m.cpmap")),
            0)
      << err();
  EXPECT_EQ(loadCpmap(p("m.cpmap")).set.at(3).name, "orange");
  cp::writeFileAtomic(p("r.json"), R"({"regions":[{"color":"white","rect":[22,12,36,16],"image":"img.png"},
                                                   {"color":"orange","rect":[102,62,36,36]}]})");
  ASSERT_EQ(run("learn-regions --regions " + p("r.json") + " --out " + p("j.cpmap")), 0) << err();
  const MapBundle b = loadCpmap(p("j.cpmap"));
  EXPECT_EQ(b.set.at(1).name, "white");
  EXPECT_EQ(b.set.at(2).stats.count(), 36u * 36u);
}

TEST_F(CliColor, BadInputExitsTwoAndWritesNothing) {
  const std::string o = " --out " + p("bad.cpmap");
  EXPECT_EQ(run("learn-regions " + p("missing.png") + " --region white:0,0,4,4" + o), 2);
  EXPECT_NE(err().find("missing.png"), std::string::npos);
  EXPECT_EQ(run("learn-regions " + p("img.png") + " --region white:150,100,40,40" + o), 2);
  EXPECT_NE(err().find("outside"), std::string::npos);
  EXPECT_EQ(run("learn-regions " + p("img.png") + " --region white:1,2,3" + o), 2);
  EXPECT_EQ(run("learn-regions " + p("img.png") + " --mask " + p("mask.png") + " --classes 1=a,1=b" + o), 2);
  EXPECT_EQ(run("learn-regions " + p("img.png") + o), 2);  // no regions
  EXPECT_EQ(run("learn-regions " + p("img.png") + " --region white:0,0,4,4 --bogus 1" + o), 2);
  EXPECT_FALSE(fs::exists(p("bad.cpmap")));

  ASSERT_EQ(run(learnArgs() + " --out " + p("map.cpmap")), 0);
  auto bytes = cp::readFileBytes(p("map.cpmap"));
  bytes[bytes.size() / 2] ^= 1;
  cp::writeFileAtomic(p("corrupt.cpmap"), bytes.data(), bytes.size());
  EXPECT_EQ(run("segment " + p("corrupt.cpmap") + " " + p("img.png") + " --out " + p("seg.png")), 2);
  EXPECT_NE(err().find("checksum"), std::string::npos);
  EXPECT_FALSE(fs::exists(p("seg.png")));
  EXPECT_EQ(run("score " + p("map.cpmap") + " " + p("img.png") + " --labels " + p("mask.png") + " --classes 1=purple"),
            2);
  cp::writeFileAtomic(p("short.col"), std::string(1000, '\0'));
  EXPECT_EQ(run("import " + p("short.col") + " --format col --out " + p("imp.cpmap")), 2);
  EXPECT_NE(err().find("2097152"), std::string::npos);
  EXPECT_EQ(run("import " + p("map.cpmap") + " --format rle --out " + p("imp.cpmap")), 2);
  EXPECT_EQ(run("export " + p("corrupt.cpmap") + " --format col --out " + p("x.col")), 2);
  EXPECT_FALSE(fs::exists(p("imp.cpmap")));
  EXPECT_FALSE(fs::exists(p("x.col")));
}

TEST_F(CliColor, ExportImportEveryFormat) {
  // The paper's model (independent Gaussians, equal priors), whose table is the
  // Gaussians' rebuild, so that the JSON round trip is exact too.
  ASSERT_EQ(run(learnArgs() + " --model independent --priors equal --out " + p("map.cpmap")), 0);
  const MapBundle orig = loadCpmap(p("map.cpmap"));
  int formats = 0;
  for (const ColorFormat& fmt : colorFormats()) {
    const std::string f = fmt.name, file = p("out." + f);
    if (fmt.encode) {
      ASSERT_EQ(run("export " + p("map.cpmap") + " --format " + f + " --out " + file), 0) << f << err();
      EXPECT_GT(fs::file_size(file), 0u);
      EXPECT_EQ(run("export " + p("map.cpmap") + " --format " + f + " --out " + file), 2) << f;  // exists
      ++formats;
    }
    if (!fmt.decode || !fmt.encode) continue;
    ASSERT_EQ(run("import " + file + " --format " + f + " --out " + p("in_" + f + ".cpmap")), 0) << f << err();
    const MapBundle b = loadCpmap(p("in_" + f + ".cpmap"));
    ASSERT_NE(b.map.lookup(215, 128, 128), 0) << f;
    EXPECT_EQ(b.set.at(b.map.lookup(215, 128, 128)).name, "white") << f;
    if (f == "cpmap" || f == "json") {
      EXPECT_TRUE(b.map == orig.map) << f;
    }
    // export -> import -> export gives the same file.
    ASSERT_EQ(run("export " + p("in_" + f + ".cpmap") + " --format " + f + " --out " + p("again." + f)), 0)
        << f << err();
    EXPECT_EQ(cp::readFileBytes(file), cp::readFileBytes(p("again." + f))) << f;
  }
  EXPECT_GE(formats, 6);
  EXPECT_EQ(fs::file_size(p("out.col")), 2097152u);
  EXPECT_FALSE(cv::imread(p("out.png")).empty());
  EXPECT_EQ(run("import " + p("out.col") + " --format col --names g=1,w=2,o=3 --out " + p("names.cpmap")), 0) << err();
  EXPECT_EQ(loadCpmap(p("names.cpmap")).set.at(2).name, "w");
  EXPECT_EQ(run("export " + p("map.cpmap") + " --format col --sigma 2 --out " + p("x.col")), 2);
  EXPECT_NE(err().find("--sigma applies to --format cmvision"), std::string::npos) << err();
}

// Issue 11: export and import keep the map corrections where the format carries
// the list (.cpmap, JSON), every table format has them in its table, and both
// commands print the count.
TEST_F(CliColor, ExportImportKeepTheCorrections) {
  ASSERT_EQ(run(learnArgs() + " --model independent --priors equal --out " + p("plain.cpmap")), 0) << err();
  MapBundle a = loadCpmap(p("plain.cpmap"));
  const Label orange = a.set.find("orange");
  ASSERT_NE(orange, 0);
  a.corrections = {correctionOfPixels({{40, 40, 220}, {41, 40, 220}}, orange),
                   correctionOfPixels({{215, 128, 128}}, 0)};
  applyCorrections(a.corrections, a.map);
  saveCpmap(p("map.cpmap"), a);
  for (const std::string f : {"json", "cpmap", "col"}) {
    ASSERT_EQ(run("export " + p("map.cpmap") + " --format " + f + " --out " + p("out." + f)), 0) << f << err();
    EXPECT_NE(out().find("(3 colors, 2 corrections (2 cells))"), std::string::npos) << out();
    ASSERT_EQ(run("import " + p("out." + f) + " --format " + f + " --out " + p("in_" + f + ".cpmap")), 0) << err();
    const MapBundle b = loadCpmap(p("in_" + f + ".cpmap"));
    ASSERT_NE(b.map.lookup(40, 40, 220), 0) << f;
    EXPECT_EQ(b.set.at(b.map.lookup(40, 40, 220)).name, "orange") << f;
    EXPECT_EQ(b.map.lookup(215, 128, 128), 0) << f;
    if (f == "col") {
      EXPECT_NE(out().find(" colors, 0 corrections (0 cells))"), std::string::npos) << out();  // the table only
    } else {
      EXPECT_TRUE(b.corrections == a.corrections) << f;
      EXPECT_TRUE(b.map == a.map) << f;
      EXPECT_NE(out().find("(3 colors, 2 corrections (2 cells))"), std::string::npos) << out();
    }
  }
}

// Finding 8 and item 9: unmapped .col colors are named in a note; a color that
// was never learnt never blocks an export; the CMVision agreement is printed.
TEST_F(CliColor, ExportNotesAndNeverLearntColors) {
  ASSERT_EQ(run("learn-regions " + p("img.png") +
                " --colors green,white,teal,clutter --region green:0,40,90,70 --region white:22,12,36,16"
                " --region teal:102,62,36,36 --out " +
                p("map.cpmap")),
            0)
      << err();
  EXPECT_EQ(run("export " + p("map.cpmap") + " --format col --out " + p("a.col")), 2);
  EXPECT_NE(err().find("'teal'"), std::string::npos) << err();
  ASSERT_EQ(run("export " + p("map.cpmap") + " --format col --col-unmapped undefined --out " + p("a.col")), 0) << err();
  EXPECT_NE(out().find("note: 'teal' has no UT Austin Villa number and is written as UNDEFINED"), std::string::npos)
      << out();
  EXPECT_EQ(out().find("'clutter' has no"), std::string::npos) << "never learnt: nothing to note";
  ASSERT_EQ(run("export " + p("map.cpmap") + " --format cmvision --out " + p("c.txt")), 0) << err();
  EXPECT_NE(out().find("note: the boxes agree with the map on "), std::string::npos) << out();
  EXPECT_NE(out().find("never learnt, left out: clutter"), std::string::npos) << out();
  ASSERT_EQ(run("export " + p("map.cpmap") + " --format json --out " + p("c.json")), 0) << err();
  EXPECT_EQ(cp::readFileText(p("c.json")).find("clutter"), std::string::npos);
}

TEST_F(CliColor, ImportWarnsWhenCmvisionWouldMisreadTheFile) {
  cp::writeFileAtomic(p("nb.txt"), std::string("[Colors]\n(1,2,3) 0.5 1 a\n[Thresholds]\n(0:9,0:9,0:9)\n"));
  ASSERT_EQ(run("import " + p("nb.txt") + " --format cmvision --out " + p("nb.cpmap")), 0) << err();
  EXPECT_NE(err().find("warning: " + p("nb.txt") + ":3: no blank line before [Thresholds]"), std::string::npos)
      << err();
}

// Probe finding 2: --force replaces regular files only.
TEST_F(CliColor, ForceNeverReplacesSpecialFiles) {
  ASSERT_EQ(run(learnArgs() + " --out " + p("map.cpmap")), 0);
  ASSERT_EQ(::mkfifo(p("fifo").c_str(), 0644), 0);
  fs::create_symlink(p("map.cpmap"), p("link.cpmap"));
  for (const std::string node : {"fifo", "link.cpmap"}) {
    EXPECT_EQ(run("export " + p("map.cpmap") + " --format json --out " + p(node) + " --force"), 2) << node;
    EXPECT_NE(err().find("not a regular file"), std::string::npos) << err();
    EXPECT_EQ(run("import " + p("map.cpmap") + " --format cpmap --out " + p(node) + " --force"), 2) << node;
  }
  EXPECT_TRUE(fs::is_fifo(p("fifo")));
  EXPECT_TRUE(fs::is_symlink(p("link.cpmap")));
  // Every writer goes through writeFileAtomic, which refuses too.
  EXPECT_THROW(cp::writeFileAtomic(p("fifo"), std::string("x")), cp::InputError);
  EXPECT_TRUE(fs::is_fifo(p("fifo")));
}

// Probe finding 7: a name with invalid UTF-8 is refused on load (exit 2, not a raw JSON exception).
TEST_F(CliColor, InvalidUtf8NameIsRefusedOnLoad) {
  ASSERT_EQ(run(learnArgs() + " --out " + p("map.cpmap")), 0);
  auto bytes = cp::readFileBytes(p("map.cpmap"));
  bytes[57] = 0xFF;  // first byte of the first color's name
  const uint32_t c = cp::crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<uint8_t>(c >> (8 * i));
  cp::writeFileAtomic(p("bad.cpmap"), bytes.data(), bytes.size());
  EXPECT_EQ(run("export " + p("bad.cpmap") + " --format json --out " + p("bad.json")), 2);
  EXPECT_NE(err().find("not valid UTF-8"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(p("bad.json")));
}
