#include "chromaplan/stream/run_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <utility>

#include "chromaplan/util/byte_io.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/read_file.hpp"

namespace cp {

namespace {

constexpr char kFileMagic[8] = {'C', 'P', 'L', 'O', 'G', '\r', '\n', '\x1a'};
constexpr uint32_t kRecordMagic = 0x43525043u;  // bytes "CPRC" little-endian
constexpr uint64_t kMaxMetadata = 16ull << 20;  // 16 MiB
constexpr uint64_t kMaxPayload = 1ull << 30;    // 1 GiB
constexpr size_t kHeaderFixed = 8 + 4 + 4 + 8;
constexpr size_t kRecordHead = 4 + 4 + 8;

// Frame flags.
constexpr uint32_t kHasTruePose = 1u << 0;
constexpr uint32_t kHasCameraPose = 1u << 1;
constexpr uint32_t kHasLabels = 1u << 2;
constexpr uint32_t kKnownFlags = kHasTruePose | kHasCameraPose | kHasLabels;

// Little-endian encoding: the one implementation in util/byte_io.hpp.
using Enc = LeWriter;
using Dec = LeReader;

std::string hex32(uint32_t v) {
  char b[9];
  std::snprintf(b, sizeof b, "%08x", v);
  return b;
}

void encodeMat(Enc& e, const cv::Mat& m) {
  if (m.empty()) {
    e.i32(0), e.i32(0), e.i32(0), e.u64(0);
    return;
  }
  if (m.dims != 2) throw std::invalid_argument("run log: only 2-D images can be recorded");
  e.i32(m.rows);
  e.i32(m.cols);
  e.i32(m.type());
  const size_t rowBytes = static_cast<size_t>(m.cols) * m.elemSize();
  e.u64(static_cast<uint64_t>(rowBytes) * static_cast<uint64_t>(m.rows));
  // Element bytes in the machine's order: CV_8U images (everything chromaplan
  // records) are byte-exact on any host. Wider depths assume a little-endian host.
  for (int r = 0; r < m.rows; ++r) e.bytes(m.ptr(r), rowBytes);
}

cv::Mat decodeMat(Dec& d, const char* what) {
  const int32_t rows = d.i32(what), cols = d.i32(what), type = d.i32(what);
  const uint64_t n = d.u64(what);
  if (rows == 0 && cols == 0 && n == 0) return {};
  if (rows <= 0 || cols <= 0 || rows > 65536 || cols > 65536)
    throw std::length_error(std::string(what) + ": invalid size " + std::to_string(rows) + "x" + std::to_string(cols));
  const int depth = CV_MAT_DEPTH(type), ch = CV_MAT_CN(type);
  if (type < 0 || depth > CV_64F || depth == 7 || ch < 1 || ch > 4 || type != CV_MAKETYPE(depth, ch))
    throw std::length_error(std::string(what) + ": invalid OpenCV type code " + std::to_string(type));
  // Size checks before the allocation: the header alone may claim 65536 x 65536 x 32 bytes.
  const uint64_t expect = static_cast<uint64_t>(rows) * static_cast<uint64_t>(cols) * CV_ELEM_SIZE(type);
  if (n != expect)
    throw std::length_error(std::string(what) + ": byte count " + std::to_string(n) + " does not match " +
                            std::to_string(rows) + "x" + std::to_string(cols) + " type " + std::to_string(type));
  const uint8_t* src = d.take(static_cast<size_t>(n), what);
  cv::Mat m(rows, cols, type);
  std::memcpy(m.data, src, static_cast<size_t>(n));  // freshly allocated Mat is continuous
  return m;
}

std::string encodeFrame(const Frame& f) {
  Enc e;
  e.u64(f.index);
  e.f64(f.timestamp);
  e.f64(f.odometry.dx), e.f64(f.odometry.dy), e.f64(f.odometry.dtheta);
  e.f64(f.odometryPose.x), e.f64(f.odometryPose.y), e.f64(f.odometryPose.theta);
  e.f64(f.head.pan), e.f64(f.head.tilt);
  uint32_t flags = 0;
  if (f.truePose) flags |= kHasTruePose;
  if (f.cameraPose) flags |= kHasCameraPose;
  if (!f.labels.empty()) flags |= kHasLabels;
  e.u32(flags);
  if (f.truePose) e.f64(f.truePose->x), e.f64(f.truePose->y), e.f64(f.truePose->theta);
  if (f.cameraPose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) e.f64(f.cameraPose->R(r, c));
    for (int k = 0; k < 3; ++k) e.f64(f.cameraPose->t(k));
  }
  encodeMat(e, f.image);
  if (!f.labels.empty()) encodeMat(e, f.labels);
  return std::move(e.str());
}

// Frames carry poses, odometry and times: NaN or infinity there is corruption, never data.
// Returns the name of the first non-finite field, or nullptr.
const char* nonFiniteField(const Frame& f) {
  const auto bad = [](std::initializer_list<double> v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
  };
  if (bad({f.timestamp})) return "timestamp";
  if (bad({f.odometry.dx, f.odometry.dy, f.odometry.dtheta})) return "odometry";
  if (bad({f.odometryPose.x, f.odometryPose.y, f.odometryPose.theta})) return "odometry pose";
  if (bad({f.head.pan, f.head.tilt})) return "head angles";
  if (f.truePose && bad({f.truePose->x, f.truePose->y, f.truePose->theta})) return "true pose";
  if (f.cameraPose && (!f.cameraPose->R.allFinite() || !f.cameraPose->t.allFinite())) return "camera pose";
  return nullptr;
}

Frame decodeFrame(Dec& d) {
  Frame f;
  f.index = d.u64("frame index");
  f.timestamp = d.f64("timestamp");
  f.odometry.dx = d.f64("odometry"), f.odometry.dy = d.f64("odometry"), f.odometry.dtheta = d.f64("odometry");
  f.odometryPose.x = d.f64("odometry pose"), f.odometryPose.y = d.f64("odometry pose");
  f.odometryPose.theta = d.f64("odometry pose");
  f.head.pan = d.f64("head angles"), f.head.tilt = d.f64("head angles");
  const uint32_t flags = d.u32("flags");
  if (flags & ~kKnownFlags) throw std::length_error("unknown frame flags 0x" + hex32(flags));
  if (flags & kHasTruePose) {
    Pose2 p;
    p.x = d.f64("true pose"), p.y = d.f64("true pose"), p.theta = d.f64("true pose");
    f.truePose = p;
  }
  if (flags & kHasCameraPose) {
    CameraPose cpose;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) cpose.R(r, c) = d.f64("camera pose");
    for (int k = 0; k < 3; ++k) cpose.t(k) = d.f64("camera pose");
    f.cameraPose = cpose;
  }
  f.image = decodeMat(d, "image");
  if (flags & kHasLabels) f.labels = decodeMat(d, "labels");
  if (d.left() != 0) throw std::length_error(std::to_string(d.left()) + " unexpected bytes after the frame data");
  if (const char* field = nonFiniteField(f)) throw std::length_error(std::string("non-finite ") + field);
  return f;
}

}  // namespace

// ---- metadata ---------------------------------------------------------------

nlohmann::json metadataToJson(const RunLogMetadata& m) {
  nlohmann::json j;
  j["format"] = "chromaplan-log";
  j["source"] = m.source;
  j["world"] = m.world;
  j["intrinsics"] = {{"width", m.intrinsics.width},
                     {"height", m.intrinsics.height},
                     {"hfov_rad", m.intrinsics.hfov},
                     {"vfov_rad", m.intrinsics.vfov},
                     {"fps", m.intrinsics.fps}};
  j["extra"] = m.extra.is_null() ? nlohmann::json::object() : m.extra;
  return j;
}

RunLogMetadata metadataFromJson(const nlohmann::json& j, const std::string& source) {
  auto bad = [&](const std::string& what) { throw InputError(source + ": header metadata: " + what); };
  if (!j.is_object()) bad("expected a JSON object");
  RunLogMetadata m;
  auto str = [&](const char* k) -> std::string {
    if (!j.contains(k)) return {};
    if (!j[k].is_string()) bad(std::string("'") + k + "' must be a string");
    return j[k].get<std::string>();
  };
  m.source = str("source");
  m.world = str("world");
  if (j.contains("intrinsics")) {
    const auto& k = j["intrinsics"];
    if (!k.is_object()) bad("'intrinsics' must be an object");
    auto num = [&](const char* key, double& out) {
      if (!k.contains(key)) return;
      if (!k[key].is_number()) bad(std::string("'intrinsics.") + key + "' must be a number");
      out = k[key].get<double>();
    };
    double w = m.intrinsics.width, h = m.intrinsics.height;
    num("width", w), num("height", h), num("hfov_rad", m.intrinsics.hfov), num("vfov_rad", m.intrinsics.vfov);
    num("fps", m.intrinsics.fps);
    // A size such as 1e300 must not reach the int cast; rates and angles must be usable.
    for (const auto& [key, v] : {std::pair<const char*, double>{"width", w}, {"height", h}})
      if (!(v >= 1 && v <= 65536) || v != std::floor(v))
        bad(std::string("'intrinsics.") + key + "' must be an integer from 1 to 65536");
    for (const auto& [key, v] : {std::pair<const char*, double>{"hfov_rad", m.intrinsics.hfov},
                                 {"vfov_rad", m.intrinsics.vfov},
                                 {"fps", m.intrinsics.fps}})
      if (!std::isfinite(v) || v <= 0) bad(std::string("'intrinsics.") + key + "' must be a finite positive number");
    m.intrinsics.width = static_cast<int>(w), m.intrinsics.height = static_cast<int>(h);
  }
  if (j.contains("extra")) m.extra = j["extra"];
  return m;
}

// ---- writer -----------------------------------------------------------------

RunLogWriter::RunLogWriter(const std::string& path, const RunLogMetadata& meta, const RunLogWriterOptions& opt)
    : path_(path), partial_(path + ".partial"), opt_(opt) {
  file_ = std::fopen(partial_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot create " + partial_ + ": " + std::strerror(errno));
  const std::string js = metadataToJson(meta).dump();
  Enc e;
  e.bytes(kFileMagic, 8);
  e.u32(kRunLogVersion);
  e.u32(0);  // flags, reserved
  e.u64(js.size());
  e.bytes(js.data(), js.size());
  e.u32(crc32(e.str().data(), e.str().size()));  // the whole header so far
  writeRaw(e.str().data(), e.str().size());
  flush();
}

RunLogWriter::~RunLogWriter() {
  if (file_) {
    try {
      flush();
    } catch (...) {
    }
    std::fclose(file_);
    file_ = nullptr;
  }
}

void RunLogWriter::writeRaw(const void* p, size_t n) {
  if (!file_) throw std::logic_error("RunLogWriter: write after close");
  if (n && std::fwrite(p, 1, n, file_) != n)
    throw std::runtime_error("write failed for " + partial_ + ": " + std::strerror(errno));
  bytes_ += n;
}

void RunLogWriter::writeRecord(LogRecordType type, const std::string& payload) {
  Enc h;
  h.u32(kRecordMagic);
  h.u32(static_cast<uint32_t>(type));
  h.u64(payload.size());
  writeRaw(h.str().data(), h.str().size());
  writeRaw(payload.data(), payload.size());
  Enc t;
  t.u32(crc32(payload.data(), payload.size()));
  writeRaw(t.str().data(), 4);
}

void RunLogWriter::writeFrame(const Frame& f) {
  if (const char* field = nonFiniteField(f))
    throw std::invalid_argument(std::string("RunLogWriter::writeFrame: non-finite ") + field + " in frame " +
                                std::to_string(f.index));
  writeRecord(LogRecordType::Frame, encodeFrame(f));
  ++frames_;
  if (opt_.flushEveryFrames > 0 && ++sinceFlush_ >= opt_.flushEveryFrames) flush();
}

void RunLogWriter::writeEvent(const std::string& json) {
  if (!nlohmann::json::accept(json)) throw std::invalid_argument("RunLogWriter::writeEvent: not valid JSON");
  writeRecord(LogRecordType::Event, json);
  ++events_;
}

void RunLogWriter::flush() {
  if (!file_) return;
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)
    throw std::runtime_error("flush failed for " + partial_ + ": " + std::strerror(errno));
  sinceFlush_ = 0;
}

void RunLogWriter::close() {
  if (!file_) return;
  Enc e;
  e.u64(frames_);
  e.u64(events_);
  writeRecord(LogRecordType::End, e.str());
  flush();
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) throw std::runtime_error("close failed for " + partial_ + ": " + std::strerror(errno));
  if (::rename(partial_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("rename " + partial_ + " -> " + path_ + " failed: " + std::strerror(errno));
}

// ---- reader -----------------------------------------------------------------

RunLogReader::RunLogReader(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a run log");
  requireRegularFile(path);  // a FIFO or device would block or never end
  in_.open(path, std::ios::binary);
  if (!in_) throw InputError(path + ": cannot open run log for reading");
  size_ = fs::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot determine file size: " + ec.message());

  uint8_t h[kHeaderFixed] = {};
  const size_t got = static_cast<size_t>(std::min<uint64_t>(size_, kHeaderFixed));
  if (!in_.read(reinterpret_cast<char*>(h), static_cast<std::streamsize>(got)))
    throw InputError(path + ": read error in header");
  if (got < kHeaderFixed) {
    if (std::memcmp(h, kFileMagic, std::min<size_t>(got, 8)) != 0)
      throw InputError(path + ": not a chromaplan run log (bad magic)");
    throw InputError(path + ": truncated header (" + std::to_string(size_) + " bytes)");
  }
  if (std::memcmp(h, kFileMagic, 8) != 0) throw InputError(path + ": not a chromaplan run log (bad magic)");
  version_ = loadU32(h + 8);
  if (version_ < kRunLogOldestVersion || version_ > kRunLogVersion)
    throw InputError(path + ": unsupported run log version " + std::to_string(version_) +
                     " (this build reads versions " + std::to_string(kRunLogOldestVersion) + " to " +
                     std::to_string(kRunLogVersion) + ")");
  const uint32_t flags = loadU32(h + 12);
  const uint64_t mlen = loadU64(h + 16);
  if (mlen > kMaxMetadata || kHeaderFixed + mlen + 4 > size_)
    throw InputError(path + ": truncated or corrupt header (metadata length " + std::to_string(mlen) + ")");
  std::string js(static_cast<size_t>(mlen), '\0');
  uint8_t crcb[4];
  if (!in_.read(js.data(), static_cast<std::streamsize>(mlen)) || !in_.read(reinterpret_cast<char*>(crcb), 4))
    throw InputError(path + ": read error in header");
  if (version_ == 1) {
    if (crc32(js.data(), js.size()) != loadU32(crcb))
      throw InputError(path + ": header metadata CRC mismatch (corrupt header)");
  } else {
    uint32_t crc = crc32(h, kHeaderFixed);
    crc = crc32(js.data(), js.size(), crc);
    if (crc != loadU32(crcb)) throw InputError(path + ": header CRC mismatch (corrupt header)");
  }
  // Checked after the CRC so that a corrupt version 2 header reports the CRC. Version 1 has
  // no CRC over the flags; they were reserved as 0 there too.
  if (flags != 0) throw InputError(path + ": header flags 0x" + hex32(flags) + " are reserved and must be 0");
  try {
    metaJson_ = nlohmann::json::parse(js);
  } catch (const std::exception& e) {
    throw InputError(path + ": header metadata is not valid JSON: " + e.what());
  }
  meta_ = metadataFromJson(metaJson_, path);
  pos_ = kHeaderFixed + mlen + 4;
}

void RunLogReader::fail(uint64_t offset, const std::string& what) const {
  throw InputError(path_ + ": record " + std::to_string(records_) + " (byte offset " + std::to_string(offset) +
                   "): " + what);
}

bool RunLogReader::next(LogRecord& rec) {
  if (done_) return false;
  const uint64_t start = pos_;
  const uint64_t remain = size_ - pos_;
  if (remain == 0) fail(start, "log ends without an end record (truncated, or the writer was interrupted)");
  if (remain < kRecordHead)
    fail(start,
         "truncated record header (" + std::to_string(remain) + " of " + std::to_string(kRecordHead) + " bytes)");
  uint8_t h[kRecordHead];
  if (!in_.read(reinterpret_cast<char*>(h), kRecordHead)) fail(start, "read error");
  const uint32_t magic = loadU32(h), type = loadU32(h + 4);
  const uint64_t len = loadU64(h + 8);
  if (magic != kRecordMagic) fail(start, "bad record magic (corrupt data or not a record boundary)");
  if (type < 1 || type > 3) fail(start, "unknown record type " + std::to_string(type));
  if (len > kMaxPayload) fail(start, "implausible payload length " + std::to_string(len));
  if (len + 4 > remain - kRecordHead)
    fail(start, "truncated record: payload of " + std::to_string(len) + " bytes + CRC needs " +
                    std::to_string(len + 4) + " bytes but only " + std::to_string(remain - kRecordHead) + " remain");
  std::vector<uint8_t> payload(static_cast<size_t>(len) + 4);
  if (!in_.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(payload.size())))
    fail(start, "read error");
  const uint32_t stored = loadU32(payload.data() + len);
  const uint32_t actual = crc32(payload.data(), static_cast<size_t>(len));
  if (stored != actual) fail(start, "CRC mismatch (record is corrupt)");
  pos_ += kRecordHead + len + 4;

  rec = LogRecord{};
  rec.type = static_cast<LogRecordType>(type);
  rec.recordIndex = records_;
  rec.offset = start;
  Dec d(payload.data(), static_cast<size_t>(len));
  try {
    if (rec.type == LogRecordType::Frame) {
      rec.frame = decodeFrame(d);
    } else if (rec.type == LogRecordType::Event) {
      rec.event.assign(reinterpret_cast<const char*>(payload.data()), static_cast<size_t>(len));
    } else {
      const uint64_t nf = d.u64("end record"), ne = d.u64("end record");
      if (nf != frames_ || ne != events_)
        fail(start, "end record counts " + std::to_string(nf) + " frames / " + std::to_string(ne) +
                        " events but the log holds " + std::to_string(frames_) + " / " + std::to_string(events_));
      // The end record itself is intact: name the extra bytes, not the record.
      if (pos_ != size_)
        throw InputError(path_ + ": " + std::to_string(size_ - pos_) + " unexpected bytes at byte offset " +
                         std::to_string(pos_) + ", after the end record (the log's " + std::to_string(records_ + 1) +
                         " records are intact)");
      done_ = true;
      return false;
    }
  } catch (const std::length_error& e) {
    fail(start, e.what());
  }
  ++records_;
  if (rec.type == LogRecordType::Frame)
    ++frames_;
  else
    ++events_;
  return true;
}

bool RunLogReader::nextFrame(Frame& f, std::vector<std::string>* events) {
  LogRecord rec;
  while (next(rec)) {
    if (rec.type == LogRecordType::Frame) {
      f = std::move(rec.frame);
      return true;
    }
    if (events) events->push_back(std::move(rec.event));
  }
  return false;
}

}  // namespace cp
