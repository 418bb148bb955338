// Run log format: round trip of synthetic frames with every optional field on
// and off, events interleaved with frames, truncation, corruption, bad headers
// and the .partial / atomic-close behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

namespace fs = std::filesystem;
using namespace cp;

namespace {

std::string tempDir(const std::string& name) {
  fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_log_tests" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

Frame syntheticFrame(uint64_t i, bool truth, bool camPose, bool labels, bool image = true, int w = 208, int h = 160) {
  std::mt19937_64 rng(1000 + i);
  Frame f;
  f.index = i;
  f.timestamp = i / 30.0 + 1e-17 * i;  // odd bit patterns survive
  f.odometry = {0.001 * i, -0.0002, 0.01};
  f.odometryPose = {0.1 * i, -0.3, 3.14159 - 0.001 * i};
  f.head = {0.5, -0.25};
  if (truth) f.truePose = Pose2{0.1 * i + 1e-3, -0.31, 3.1};
  if (camPose) {
    f.cameraPose = CameraPose::fromEuler(Eigen::Vector3d(1, 2, 0.3), 0.4, -0.2, 0.01 * i);
  }
  if (image) {
    f.image.create(h, w, CV_8UC3);
    for (size_t k = 0; k < f.image.total() * 3; ++k) f.image.data[k] = static_cast<uint8_t>(rng());
  }
  if (labels) {
    f.labels.create(h, w, CV_8UC1);
    for (size_t k = 0; k < f.labels.total(); ++k) f.labels.data[k] = static_cast<uint8_t>(rng() % 6);
  }
  return f;
}

void expectSameMat(const cv::Mat& a, const cv::Mat& b) {
  ASSERT_EQ(a.empty(), b.empty());
  if (a.empty()) return;
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.cols, b.cols);
  ASSERT_EQ(a.type(), b.type());
  for (int r = 0; r < a.rows; ++r) ASSERT_EQ(0, std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()));
}

uint64_t bits(double d) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  return v;
}

void expectSameFrame(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(bits(a.timestamp), bits(b.timestamp));
  EXPECT_EQ(bits(a.odometry.dx), bits(b.odometry.dx));
  EXPECT_EQ(bits(a.odometry.dy), bits(b.odometry.dy));
  EXPECT_EQ(bits(a.odometry.dtheta), bits(b.odometry.dtheta));
  EXPECT_EQ(bits(a.odometryPose.x), bits(b.odometryPose.x));
  EXPECT_EQ(bits(a.odometryPose.y), bits(b.odometryPose.y));
  EXPECT_EQ(bits(a.odometryPose.theta), bits(b.odometryPose.theta));
  EXPECT_EQ(bits(a.head.pan), bits(b.head.pan));
  EXPECT_EQ(bits(a.head.tilt), bits(b.head.tilt));
  ASSERT_EQ(a.truePose.has_value(), b.truePose.has_value());
  if (a.truePose) {
    EXPECT_EQ(bits(a.truePose->x), bits(b.truePose->x));
    EXPECT_EQ(bits(a.truePose->y), bits(b.truePose->y));
    EXPECT_EQ(bits(a.truePose->theta), bits(b.truePose->theta));
  }
  ASSERT_EQ(a.cameraPose.has_value(), b.cameraPose.has_value());
  if (a.cameraPose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(a.cameraPose->R(r, c)), bits(b.cameraPose->R(r, c)));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(a.cameraPose->t(k)), bits(b.cameraPose->t(k)));
  }
  expectSameMat(a.image, b.image);
  expectSameMat(a.labels, b.labels);
}

RunLogMetadata testMeta() {
  RunLogMetadata m;
  m.source = "synthetic test frames";
  m.world = "nowhere";
  m.intrinsics.fps = 29.97;
  m.intrinsics.hfov = 0.987654321;
  m.extra = {{"run", "unit"}, {"n", 7}};
  return m;
}

// Writes `n` frames (all optional fields on) with an event before every frame.
std::string writeLog(const std::string& dir, int n, std::vector<Frame>* frames = nullptr, int width = 208,
                     int height = 160) {
  const std::string path = dir + "/run.cplog";
  RunLogWriter w(path, testMeta());
  for (int i = 0; i < n; ++i) {
    w.writeEvent("{\"frame\":" + std::to_string(i) + "}");
    Frame f = syntheticFrame(i, true, true, true, true, width, height);
    w.writeFrame(f);
    if (frames) frames->push_back(f);
  }
  w.close();
  return path;
}

// Record start offsets of a log (header skipped), from an intact read.
std::vector<uint64_t> recordOffsets(const std::string& path) {
  RunLogReader r(path);
  std::vector<uint64_t> offs;
  LogRecord rec;
  while (r.next(rec)) offs.push_back(rec.offset);
  return offs;
}

void writeBytes(const std::string& path, const std::vector<uint8_t>& b, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
}

// Little-endian u32 at `at` (header and record fields).
void putU32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<uint8_t>(v >> (8 * k));
}

// Offset of the header CRC (after the metadata) of a log's bytes.
size_t headerCrcOffset(const std::vector<uint8_t>& b) {
  uint64_t m = 0;
  for (int k = 0; k < 8; ++k) m |= static_cast<uint64_t>(b[16 + k]) << (8 * k);
  return 24 + static_cast<size_t>(m);
}

// The same log as a version 1 file: version 1 and the CRC over the metadata only.
std::vector<uint8_t> asVersion1(std::vector<uint8_t> b) {
  putU32(b, 8, 1);
  const size_t at = headerCrcOffset(b);
  putU32(b, at, crc32(b.data() + 24, at - 24));
  return b;
}

// Overwrites the f64 at `at` inside the record starting at `record` and fixes the record's CRC.
void patchRecordF64(std::vector<uint8_t>& b, uint64_t record, size_t at, double v) {
  std::memcpy(&b[at], &v, 8);  // little-endian host
  uint64_t len = 0;
  for (int k = 0; k < 8; ++k) len |= static_cast<uint64_t>(b[record + 8 + k]) << (8 * k);
  putU32(b, record + 16 + len, crc32(b.data() + record + 16, len));
}

// Reads every record of `path`; returns the error text (empty if none).
std::string readAllError(const std::string& path, uint64_t* framesRead = nullptr) {
  std::string err;
  try {
    RunLogReader r(path);
    Frame f;
    try {
      while (r.nextFrame(f)) {
      }
    } catch (const InputError& e) {
      err = e.what();
    }
    if (framesRead) *framesRead = r.framesRead();
  } catch (const InputError& e) {
    err = e.what();
  }
  return err;
}

}  // namespace

TEST(LogRoundTrip, AllOptionalFieldCombinations) {
  const std::string dir = tempDir("combos");
  const std::string path = dir + "/combos.cplog";
  std::vector<Frame> written;
  {
    RunLogWriter w(path, testMeta());
    uint64_t i = 0;
    for (int mask = 0; mask < 16; ++mask) {
      Frame f = syntheticFrame(i++, mask & 1, mask & 2, mask & 4, !(mask & 8));
      w.writeFrame(f);
      written.push_back(f);
      if (mask % 3 == 0) w.writeEvent("{\"mask\":" + std::to_string(mask) + ",\"s\":\"x\\u00e9\"}");
    }
    // An image that is not continuous in memory (ROI) and of another type.
    cv::Mat big(300, 400, CV_16UC2, cv::Scalar(1234, 65535));
    Frame roi = syntheticFrame(i++, false, false, false, false);
    roi.image = big(cv::Rect(3, 5, 50, 40));
    w.writeFrame(roi);
    written.push_back(roi);
    EXPECT_FALSE(fs::exists(path)) << "log must not appear before close()";
    EXPECT_TRUE(fs::exists(w.partialPath()));
    w.close();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));

  RunLogReader r(path);
  EXPECT_EQ(r.version(), kRunLogVersion);
  EXPECT_EQ(r.metadata().source, "synthetic test frames");
  EXPECT_EQ(r.metadata().world, "nowhere");
  EXPECT_EQ(bits(r.metadata().intrinsics.fps), bits(29.97));
  EXPECT_EQ(bits(r.metadata().intrinsics.hfov), bits(0.987654321));
  EXPECT_EQ(r.metadata().extra["n"], 7);
  size_t fi = 0;
  int events = 0;
  LogRecord rec;
  while (r.next(rec)) {
    if (rec.type == LogRecordType::Frame) {
      ASSERT_LT(fi, written.size());
      expectSameFrame(written[fi++], rec.frame);
    } else {
      ASSERT_EQ(rec.type, LogRecordType::Event);
      auto j = nlohmann::json::parse(rec.event);
      EXPECT_EQ(j["mask"].get<int>() % 3, 0);
      EXPECT_EQ(j["s"], "x\xc3\xa9");
      ++events;
    }
  }
  EXPECT_EQ(fi, written.size());
  EXPECT_EQ(events, 6);
  EXPECT_TRUE(r.complete());
  EXPECT_FALSE(r.next(rec));  // stays at end
}

TEST(LogRoundTrip, LogSourceDeliversFramesAndEvents) {
  const std::string dir = tempDir("logsource");
  std::vector<Frame> frames;
  const std::string path = writeLog(dir, 5, &frames);
  LogSource src(path);
  EXPECT_EQ(src.intrinsics().width, 208);
  EXPECT_NE(src.describe().find("synthetic test frames"), std::string::npos);
  Frame f;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(src.next(f));
    expectSameFrame(frames[i], f);
    ASSERT_EQ(src.eventsBeforeLastFrame().size(), 1u);
    EXPECT_EQ(nlohmann::json::parse(src.eventsBeforeLastFrame()[0])["frame"], i);
  }
  EXPECT_FALSE(src.next(f));
  EXPECT_FALSE(src.acceptsCommands());
}

TEST(LogRoundTrip, WriterRejectsInvalidEventJson) {
  const std::string dir = tempDir("badevent");
  RunLogWriter w(dir + "/x.cplog", testMeta());
  EXPECT_THROW(w.writeEvent("{not json"), std::invalid_argument);
  w.close();
}

TEST(LogRoundTrip, InterruptedWriterLeavesUsablePartialFile) {
  const std::string dir = tempDir("partial");
  const std::string path = dir + "/run.cplog";
  std::vector<Frame> frames;
  {
    RunLogWriter w(path, testMeta(), RunLogWriterOptions{2});
    for (int i = 0; i < 5; ++i) {
      frames.push_back(syntheticFrame(i, true, false, true));
      w.writeFrame(frames.back());
    }
    w.flush();
    // destroyed without close(): simulates an interrupted run
  }
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".partial"));
  RunLogReader r(path + ".partial");
  Frame f;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(r.nextFrame(f));
    expectSameFrame(frames[i], f);
  }
  try {
    r.nextFrame(f);
    FAIL() << "expected InputError for the missing end record";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("record 5"), std::string::npos) << m;
    EXPECT_NE(m.find("end record"), std::string::npos) << m;
  }
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.framesRead(), 5u);
}

TEST(LogTruncation, EveryOffsetOfTheLastRecord) {
  const std::string dir = tempDir("trunc_last");
  // Small images keep "every offset" fast; the record still has every field.
  const std::string path = writeLog(dir, 3, nullptr, 12, 9);  // records: E F E F E F End
  const auto bytes = readFileBytes(path);
  const auto offs = recordOffsets(path);
  ASSERT_EQ(offs.size(), 6u);
  // The last frame record (record 5) and the end record (record 6) after it.
  const uint64_t lastFrameStart = offs[5];
  const std::string cut = dir + "/cut.cplog";
  for (uint64_t n = lastFrameStart; n < bytes.size(); ++n) {
    writeBytes(cut, bytes, n);
    RunLogReader r(cut);
    int frames = 0;
    Frame f;
    std::string err;
    try {
      while (r.nextFrame(f)) ++frames;
    } catch (const InputError& e) {
      err = e.what();
    }
    ASSERT_FALSE(err.empty()) << "no error at length " << n;
    EXPECT_NE(err.find(cut), std::string::npos) << err;
    EXPECT_NE(err.find("byte offset"), std::string::npos) << err;
    // The first two frames always replay; the third only if its record is whole.
    const uint64_t endStart = bytes.size() - (16 + 16 + 4);
    if (n < endStart) {
      EXPECT_EQ(frames, 2) << "length " << n;
      EXPECT_NE(err.find("record 5 "), std::string::npos) << err;
    } else {
      EXPECT_EQ(frames, 3) << "length " << n;
      EXPECT_NE(err.find("record 6 "), std::string::npos) << err;
    }
  }
}

TEST(LogTruncation, MidFile) {
  const std::string dir = tempDir("trunc_mid");
  const std::string path = writeLog(dir, 6);
  const auto bytes = readFileBytes(path);
  const auto offs = recordOffsets(path);
  const std::string cut = dir + "/cut.cplog";
  // Records: E0 F1 E2 F3 E4 F5 E6 ...; cut inside record 5, the third frame.
  for (uint64_t n : {offs[5] + 1, offs[5] + 20, offs[5] + 500, offs[6] - 1}) {
    writeBytes(cut, bytes, n);
    RunLogReader r(cut);
    Frame f;
    int frames = 0;
    std::string err;
    try {
      while (r.nextFrame(f)) ++frames;
    } catch (const InputError& e) {
      err = e.what();
    }
    EXPECT_EQ(frames, 2);
    EXPECT_EQ(r.recordsRead(), 5u);
    EXPECT_NE(err.find("record 5 (byte offset " + std::to_string(offs[5]) + ")"), std::string::npos) << err;
    EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  }
}

TEST(LogTruncation, HeaderTruncatedOrEmpty) {
  const std::string dir = tempDir("trunc_header");
  const std::string path = writeLog(dir, 1);
  const auto bytes = readFileBytes(path);
  const std::string cut = dir + "/cut.cplog";
  for (size_t n : {size_t(0), size_t(3), size_t(8), size_t(23), size_t(30)}) {
    writeBytes(cut, bytes, n);
    try {
      RunLogReader r(cut);
      FAIL() << "header of " << n << " bytes accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(cut), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("header"), std::string::npos) << e.what();
    }
  }
}

TEST(LogCorruption, FlippedByteGivesCrcErrorWithRecordNumber) {
  const std::string dir = tempDir("corrupt");
  const std::string path = writeLog(dir, 4);
  auto bytes = readFileBytes(path);
  const auto offs = recordOffsets(path);
  const std::string bad = dir + "/bad.cplog";
  // Inside the image data of record 3 (the second frame).
  auto b2 = bytes;
  b2[offs[3] + 16 + 5000] ^= 0x40;
  writeBytes(bad, b2, b2.size());
  RunLogReader r(bad);
  Frame f;
  int frames = 0;
  std::string err;
  try {
    while (r.nextFrame(f)) ++frames;
  } catch (const InputError& e) {
    err = e.what();
  }
  EXPECT_EQ(frames, 1);
  EXPECT_NE(err.find("record 3 (byte offset " + std::to_string(offs[3]) + ")"), std::string::npos) << err;
  EXPECT_NE(err.find("CRC"), std::string::npos) << err;

  // In the record magic and in the length field.
  for (uint64_t at : {offs[2], offs[2] + 9}) {
    auto b3 = bytes;
    b3[at] ^= 0x01;
    writeBytes(bad, b3, b3.size());
    RunLogReader r3(bad);
    std::string e3;
    try {
      while (r3.nextFrame(f)) {
      }
    } catch (const InputError& e) {
      e3 = e.what();
    }
    EXPECT_NE(e3.find("record 2 "), std::string::npos) << e3;
    EXPECT_EQ(r3.framesRead(), 1u);
  }
  // Trailing garbage after the end record.
  auto b4 = bytes;
  b4.push_back(0);
  writeBytes(bad, b4, b4.size());
  RunLogReader r4(bad);
  EXPECT_THROW(
      {
        while (r4.nextFrame(f)) {
        }
      },
      InputError);
  EXPECT_EQ(r4.framesRead(), 4u);
}

TEST(LogHeader, WrongMagicVersionAndMetadataCrc) {
  const std::string dir = tempDir("header");
  const std::string path = writeLog(dir, 1);
  const auto bytes = readFileBytes(path);
  const std::string bad = dir + "/bad.cplog";
  auto expectError = [&](const std::vector<uint8_t>& b, const std::string& needle) {
    writeBytes(bad, b, b.size());
    try {
      RunLogReader r(bad);
      FAIL() << "accepted; expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  };
  auto m = bytes;
  m[0] = 'X';
  expectError(m, "bad magic");
  auto v = bytes;
  v[8] = 9;
  expectError(v, "unsupported run log version 9");
  auto c = bytes;
  c[30] ^= 0x20;  // inside the metadata JSON
  expectError(c, "CRC");
  std::vector<uint8_t> text = {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'};
  expectError(text, "bad magic");
  EXPECT_THROW(RunLogReader{dir + "/does_not_exist.cplog"}, InputError);
  EXPECT_THROW(RunLogReader{dir}, InputError);
}

// Probe finding 4: the header's flags (byte 12) were outside every checksum.
TEST(LogHeader, EveryHeaderByteIsUnderTheCrc) {
  const std::string dir = tempDir("header_crc");
  const auto bytes = readFileBytes(writeLog(dir, 1));
  const std::string bad = dir + "/bad.cplog";
  for (size_t at = 8; at < headerCrcOffset(bytes) + 4; ++at) {
    auto b = bytes;
    b[at] ^= 0x01;
    writeBytes(bad, b, b.size());
    const std::string err = readAllError(bad);
    EXPECT_NE(err.find(bad), std::string::npos) << "flipping header byte " << at << " passed: " << err;
  }
  auto flags = bytes;
  flags[12] ^= 0x01;
  writeBytes(bad, flags, flags.size());
  EXPECT_NE(readAllError(bad).find("header CRC mismatch"), std::string::npos) << readAllError(bad);
}

TEST(LogHeader, Version1LogsAreStillRead) {
  const std::string dir = tempDir("header_v1");
  std::vector<Frame> frames;
  const auto v1 = asVersion1(readFileBytes(writeLog(dir, 3, &frames)));
  const std::string old = dir + "/old.cplog";
  writeBytes(old, v1, v1.size());
  RunLogReader r(old);
  EXPECT_EQ(r.version(), 1u);
  EXPECT_EQ(r.metadata().source, "synthetic test frames");
  Frame f;
  size_t n = 0;
  while (r.nextFrame(f)) expectSameFrame(frames.at(n++), f);
  EXPECT_EQ(n, 3u);
  EXPECT_TRUE(r.complete());
  // Version 1 had no CRC over the flags, but they were reserved as 0: nonzero flags are refused.
  auto flagged = v1;
  flagged[12] = 0x04;
  writeBytes(old, flagged, flagged.size());
  EXPECT_NE(readAllError(old).find("header flags 0x00000004 are reserved"), std::string::npos) << readAllError(old);
}

TEST(LogHeader, NonFiniteOrOutOfRangeIntrinsicsAreRejected) {
  const std::string dir = tempDir("header_intrinsics");
  const auto bytes = readFileBytes(writeLog(dir, 1));
  const std::string bad = dir + "/bad.cplog";
  const size_t at = headerCrcOffset(bytes);
  const std::string meta(bytes.begin() + 24, bytes.begin() + static_cast<std::ptrdiff_t>(at));
  const std::vector<std::pair<std::string, std::string>> cases = {{"\"width\":208", "\"width\":1e300"},
                                                                  {"\"height\":160", "\"height\":-3"},
                                                                  {"\"fps\":29.97", "\"fps\":0"},
                                                                  {"\"width\":208", "\"width\":20.5"}};
  for (const auto& [from, to] : cases) {
    std::string m = meta;
    ASSERT_NE(m.find(from), std::string::npos) << m;
    m.replace(m.find(from), from.size(), to);
    // A version 1 header (CRC over the metadata only) keeps the rebuild short.
    std::vector<uint8_t> b(bytes.begin(), bytes.begin() + 24);
    for (int k = 0; k < 8; ++k) b[16 + k] = static_cast<uint8_t>(static_cast<uint64_t>(m.size()) >> (8 * k));
    b.insert(b.end(), m.begin(), m.end());
    b.resize(b.size() + 4);
    b.insert(b.end(), bytes.begin() + static_cast<std::ptrdiff_t>(at) + 4, bytes.end());
    b = asVersion1(b);
    writeBytes(bad, b, b.size());
    const std::string err = readAllError(bad);
    EXPECT_NE(err.find("intrinsics."), std::string::npos) << to << ": " << err;
  }
}

// Probe finding 4: a NaN frame timestamp passed replay --verify.
TEST(LogCorruption, NonFiniteFrameFieldsAreRejectedWithTheRecordNumber) {
  const std::string dir = tempDir("nonfinite");
  const std::string path = writeLog(dir, 3);
  const auto bytes = readFileBytes(path);
  const auto offs = recordOffsets(path);  // event, frame, event, frame, ...
  const std::string bad = dir + "/bad.cplog";
  // Payload offsets in a frame: index 0, timestamp 8, odometry 16, odometry pose 40, head 64,
  // flags 80, true pose 84, camera pose 108.
  const std::vector<std::pair<size_t, std::string>> fields = {{8, "timestamp"},          {16 + 16, "odometry"},
                                                              {40 + 8, "odometry pose"}, {64, "head angles"},
                                                              {84 + 16, "true pose"},    {108 + 8 * 10, "camera pose"}};
  for (const auto& [off, name] : fields)
    for (double v : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      auto b = bytes;
      patchRecordF64(b, offs[3], offs[3] + 16 + off, v);
      writeBytes(bad, b, b.size());
      uint64_t framesRead = 0;
      const std::string err = readAllError(bad, &framesRead);
      EXPECT_NE(err.find("record 3 (byte offset " + std::to_string(offs[3]) + "): non-finite " + name),
                std::string::npos)
          << name << " = " << v << ": " << err;
      EXPECT_EQ(framesRead, 1u);
    }
  // The writer refuses what the reader would reject.
  RunLogWriter w(dir + "/nan.cplog", testMeta());
  Frame f = syntheticFrame(0, true, false, false);
  f.timestamp = std::nan("");
  EXPECT_THROW(w.writeFrame(f), std::invalid_argument);
  f = syntheticFrame(0, true, false, false);
  f.truePose->theta = HUGE_VAL;
  EXPECT_THROW(w.writeFrame(f), std::invalid_argument);
}

// Probe finding 8: bytes appended after the end record named the (intact) end record.
TEST(LogCorruption, BytesAfterTheEndRecordAreReportedAtTheirOffset) {
  const std::string dir = tempDir("trailing");
  const std::string path = writeLog(dir, 2);
  auto bytes = readFileBytes(path);
  const size_t end = bytes.size();
  const size_t endRecord = recordOffsets(path).size();  // 4 records before the end record
  bytes.insert(bytes.end(), {'x', 'y', 'z'});
  const std::string bad = dir + "/bad.cplog";
  writeBytes(bad, bytes, bytes.size());
  uint64_t framesRead = 0;
  const std::string err = readAllError(bad, &framesRead);
  EXPECT_NE(err.find("3 unexpected bytes at byte offset " + std::to_string(end) + ", after the end record"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("record " + std::to_string(endRecord) + " ("), std::string::npos) << err;
  EXPECT_EQ(framesRead, 2u);
}

TEST(LogHeader, FifoAndDevicesAreRefusedAtOnce) {
  EXPECT_THROW(RunLogReader{"/dev/zero"}, InputError);
  try {
    RunLogReader r("/dev/null");
    FAIL() << "/dev/null accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a device"), std::string::npos) << e.what();
  }
}
