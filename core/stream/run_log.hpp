// Run logs (".cplog"): a lossless binary record of any frame stream plus
// opaque JSON "event" records (e.g. the planner's state per frame).
// The byte layout is documented in docs/log-format.md; summary:
//
//   header : "CPLOG\r\n\x1a" | u32 version | u32 flags | u64 metadata length |
//            metadata (UTF-8 JSON) | u32 CRC-32 of every header byte before it
//            (version 1, still read: the CRC covers the metadata only)
//   record : u32 magic "CPRC" | u32 type | u64 payload length | payload | u32 CRC-32(payload)
//
// Everything is little-endian, fixed width; doubles are IEEE-754 binary64 bit
// patterns, so a replay is bit-identical to what was recorded.
//
// Writing is crash-safe: RunLogWriter writes to "<path>.partial", fsyncs it every
// `flushEveryFrames` frames (and on flush()), and close() appends an end record,
// fsyncs and renames onto <path>. A half-written log never appears at <path>;
// an interrupted run leaves a "<path>.partial" whose flushed prefix replays.
//
// Reading is strict: RunLogReader delivers every intact record in order and
// throws InputError "<file>: record N (byte offset X): <what>" at the first bad
// one (N counts records from 0, so N records before it were intact).
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "chromaplan/stream/frame.hpp"

namespace cp {

// Version 2 puts the whole header under its CRC; version 1 logs are still read.
constexpr uint32_t kRunLogVersion = 2;
constexpr uint32_t kRunLogOldestVersion = 1;

enum class LogRecordType : uint32_t { Frame = 1, Event = 2, End = 3 };

// What the writer stores in the header's JSON metadata.
struct RunLogMetadata {
  std::string source;  // FrameSource::describe() of the recorded stream
  CameraIntrinsics intrinsics;
  std::string world;                                // world name, empty if none
  nlohmann::json extra = nlohmann::json::object();  // free-form key/values set by the writer
};

nlohmann::json metadataToJson(const RunLogMetadata& m);
// Throws InputError (prefixed by `source`) on missing or ill-typed fields.
RunLogMetadata metadataFromJson(const nlohmann::json& j, const std::string& source);

struct RunLogWriterOptions {
  int flushEveryFrames = 30;  // fsync the .partial file this often (0 = only on flush()/close())
};

class RunLogWriter {
 public:
  // Creates "<path>.partial" and writes the header. Throws std::runtime_error on I/O failure.
  RunLogWriter(const std::string& path, const RunLogMetadata& meta, const RunLogWriterOptions& opt = {});
  ~RunLogWriter();  // if close() was not called: flushes and leaves "<path>.partial" for recovery
  RunLogWriter(const RunLogWriter&) = delete;
  RunLogWriter& operator=(const RunLogWriter&) = delete;

  // Throws std::invalid_argument if a numeric field is not finite (the reader rejects those).
  void writeFrame(const Frame& f);
  // `json` must be valid JSON text (std::invalid_argument otherwise); stored verbatim.
  void writeEvent(const std::string& json);
  // Makes everything written so far durable in "<path>.partial".
  void flush();
  // Appends the end record, fsyncs and atomically renames to <path>.
  void close();

  const std::string& path() const { return path_; }
  const std::string& partialPath() const { return partial_; }
  uint64_t framesWritten() const { return frames_; }
  uint64_t eventsWritten() const { return events_; }
  uint64_t bytesWritten() const { return bytes_; }

 private:
  void writeRecord(LogRecordType type, const std::string& payload);
  void writeRaw(const void* p, size_t n);
  std::string path_, partial_;
  std::FILE* file_ = nullptr;
  RunLogWriterOptions opt_;
  uint64_t frames_ = 0, events_ = 0, bytes_ = 0;
  int sinceFlush_ = 0;
};

// One record as read back.
struct LogRecord {
  LogRecordType type = LogRecordType::Frame;
  uint64_t recordIndex = 0;  // 0-based position among the file's records
  uint64_t offset = 0;       // byte offset of the record's magic
  Frame frame;               // type == Frame
  std::string event;         // type == Event: the JSON text
};

class RunLogReader {
 public:
  // Opens and validates the header. Throws InputError naming the file.
  explicit RunLogReader(const std::string& path);

  const std::string& path() const { return path_; }
  uint32_t version() const { return version_; }
  const nlohmann::json& metadataJson() const { return metaJson_; }
  const RunLogMetadata& metadata() const { return meta_; }

  // Reads the next frame or event. Returns false after the end record. Throws
  // InputError "<file>: record N (byte offset X): <what>" on a truncated or corrupt
  // record, or when the file ends without an end record (interrupted run); every
  // record before that has already been delivered.
  bool next(LogRecord& rec);
  // Convenience: the next frame, collecting the events before it into `events` (if given).
  bool nextFrame(Frame& f, std::vector<std::string>* events = nullptr);

  uint64_t recordsRead() const { return records_; }  // intact frame + event records delivered
  uint64_t framesRead() const { return frames_; }
  uint64_t eventsRead() const { return events_; }
  bool complete() const { return done_; }  // the end record was read and matched
  uint64_t fileSize() const { return size_; }

 private:
  [[noreturn]] void fail(uint64_t offset, const std::string& what) const;
  std::string path_;
  std::ifstream in_;
  uint64_t size_ = 0, pos_ = 0;
  uint32_t version_ = 0;
  nlohmann::json metaJson_;
  RunLogMetadata meta_;
  uint64_t records_ = 0, frames_ = 0, events_ = 0;
  bool done_ = false;
};

}  // namespace cp
