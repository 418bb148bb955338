#include "chromaplan/views/run/run_job.hpp"

namespace cp::views {

RunJob::~RunJob() {
  cancel();
  wait();
}

void RunJob::wait() {
  if (thread_.joinable()) thread_.join();
}

template <class F>
bool RunJob::start(F&& body) {
  if (running_.load()) return false;
  wait();
  running_ = true;
  finished_ = false;
  cancel_ = false;
  progress_ = 0;
  {
    std::lock_guard<std::mutex> l(mu_);
    status_ = "starting";
    error_.clear();
    result_.reset();
  }
  thread_ = std::thread([this, body = std::forward<F>(body)]() mutable {
    auto report = [this](float p, const std::string& s) {
      progress_ = p;
      std::lock_guard<std::mutex> l(mu_);
      status_ = s;
    };
    std::unique_ptr<RecordedRun> run;
    std::string err;
    try {
      run = body(report, &cancel_);
    } catch (const std::exception& e) {
      err = e.what();
    }
    {
      std::lock_guard<std::mutex> l(mu_);
      result_ = std::move(run);
      error_ = err;
      status_ = err.empty() ? "done" : "failed";
    }
    finished_ = true;
    running_ = false;
  });
  return true;
}

bool RunJob::startLive(const World& world, const LiveRunRequest& req) {
  return start(
      [world, req](const RunProgressFn& p, const std::atomic<bool>* c) { return recordLearningRun(world, req, p, c); });
}

bool RunJob::startReplay(const World& world, const std::string& logPath) {
  return start([world, logPath](const RunProgressFn& p, const std::atomic<bool>* c) {
    return recordReplay(world, logPath, p, c);
  });
}

std::string RunJob::status() const {
  std::lock_guard<std::mutex> l(mu_);
  return status_;
}

std::string RunJob::error() const {
  std::lock_guard<std::mutex> l(mu_);
  return error_;
}

std::unique_ptr<RecordedRun> RunJob::take() {
  std::lock_guard<std::mutex> l(mu_);
  finished_ = false;
  return std::move(result_);
}

}  // namespace cp::views
