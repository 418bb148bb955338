// A learning run or a log replay on a worker thread, so the GUI stays responsive.
// The Workbench polls it each frame (progress bar) and takes the RecordedRun
// when it is finished. The worker owns its World copy; no GL calls on it.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "chromaplan/views/run/recorded_run.hpp"

namespace cp::views {

class RunJob {
 public:
  ~RunJob();
  // Starts a job; returns false if one is already running.
  bool startLive(const World& world, const LiveRunRequest& req);
  bool startReplay(const World& world, const std::string& logPath);
  bool running() const { return running_.load(); }
  bool finished() const { return finished_.load(); }
  void cancel() { cancel_.store(true); }
  float progress() const { return progress_.load(); }
  std::string status() const;
  std::string error() const;
  // The finished run (once), or null.
  std::unique_ptr<RecordedRun> take();
  // Blocks until the worker ends.
  void wait();

 private:
  template <class F>
  bool start(F&& body);
  std::thread thread_;
  std::atomic<bool> running_{false}, finished_{false}, cancel_{false};
  std::atomic<float> progress_{0};
  mutable std::mutex mu_;
  std::string status_, error_;
  std::unique_ptr<RecordedRun> result_;
};

}  // namespace cp::views
