#include "chromaplan/stream/video_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/util/read_file.hpp"

namespace cp {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool parseDouble(const std::string& s, double& out) {
  const std::string t = trim(s);
  if (t.empty()) return false;
  size_t used = 0;
  try {
    out = std::stod(t, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == t.size() && std::isfinite(out);
}

bool isDeviceNumber(const std::string& s) {
  return !s.empty() && s.size() < 4 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::vector<PoseTrackRow> loadPoseTrack(const std::string& path) {
  std::istringstream in(readFileText(path));  // regular files only, bounded
  std::vector<PoseTrackRow> rows;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(t);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    std::vector<double> v(cells.size());
    bool numeric = true;
    for (size_t i = 0; i < cells.size(); ++i) numeric &= parseDouble(cells[i], v[i]);
    if (!numeric) {
      if (rows.empty() && lineNo == 1) continue;  // header line
      throw InputError(path + ": line " + std::to_string(lineNo) + ": expected numbers in every column");
    }
    if (v.size() != 4 && v.size() != 6)
      throw InputError(path + ": line " + std::to_string(lineNo) +
                       ": expected 4 or 6 columns "
                       "(timestamp,x,y,theta_deg[,pan_deg,tilt_deg]), got " +
                       std::to_string(v.size()));
    PoseTrackRow r;
    r.timestamp = v[0];
    r.pose = Pose2{v[1], v[2], v[3] * kPi / 180};
    if (v.size() == 6) r.head = HeadAngles{v[4] * kPi / 180, v[5] * kPi / 180};
    if (!rows.empty() && r.timestamp < rows.back().timestamp)
      throw InputError(path + ": line " + std::to_string(lineNo) + ": timestamps must not decrease");
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(path + ": pose track has no rows");
  return rows;
}

VideoSource::VideoSource(const VideoSourceConfig& cfg) : cfg_(cfg), k_(cfg.intrinsics) {
  namespace fs = std::filesystem;
  if (!cfg_.poseTrack.empty()) track_ = loadPoseTrack(cfg_.poseTrack);
  const std::string& in = cfg_.input;
  if (in.empty()) throw InputError("video source: no input given");
  std::error_code ec;
  if (isDeviceNumber(in) && !fs::exists(in, ec)) {
    kind_ = Kind::Device;
    cap_ = std::make_unique<cv::VideoCapture>(std::stoi(in));
    if (!cap_->isOpened()) throw InputError("camera device " + in + ": cannot open");
  } else if (fs::is_directory(in, ec)) {
    kind_ = Kind::Folder;
    for (const auto& e : fs::directory_iterator(in, ec)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = lower(e.path().extension().string());
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") files_.push_back(e.path().string());
    }
    if (ec) throw InputError(in + ": cannot list directory: " + ec.message());
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) throw InputError(in + ": folder contains no *.png, *.jpg, *.jpeg or *.bmp images");
  } else {
    kind_ = Kind::File;
    if (!fs::exists(in, ec)) throw InputError(in + ": no such file, folder or camera device");
    cap_ = std::make_unique<cv::VideoCapture>(in);
    if (!cap_->isOpened()) throw InputError(in + ": cannot open as a video (unsupported format or codec)");
  }
  if (cfg_.fps > 0) {
    k_.fps = cfg_.fps;
  } else if (cap_) {
    const double f = cap_->get(cv::CAP_PROP_FPS);
    k_.fps = (f > 0 && f < 1000) ? f : 30;
  } else {
    k_.fps = 30;
  }
  opened_ = std::chrono::steady_clock::now();
  if (!grab(pending_, pendingTs_)) throw InputError(in + ": contains no readable frames");
  hasPending_ = true;
  k_.width = pending_.cols;
  k_.height = pending_.rows;
}

VideoSource::~VideoSource() = default;

bool VideoSource::grab(cv::Mat& bgr, double& ts) {
  const double byIndex = static_cast<double>(index_) / k_.fps;
  if (kind_ == Kind::Folder) {
    if (fileIndex_ >= files_.size()) return false;
    const std::string& f = files_[fileIndex_++];
    bgr = cv::imread(f, cv::IMREAD_COLOR);
    if (bgr.empty()) throw InputError(f + ": cannot read image");
    ts = byIndex;
    return true;
  }
  if (!cap_->read(bgr) || bgr.empty()) return false;
  if (bgr.type() == CV_8UC1) cv::merge(std::vector<cv::Mat>{bgr, bgr, bgr}, bgr);
  if (bgr.type() != CV_8UC3) throw InputError(cfg_.input + ": unsupported pixel format from capture");
  if (kind_ == Kind::Device) {
    ts = std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  } else {
    // The container's position when it is usable, else index/fps; always increasing.
    const double ms = cap_->get(cv::CAP_PROP_POS_MSEC);
    const bool valid = std::isfinite(ms) && ms >= 0 && (index_ == 0 || ms / 1000 > lastTs_);
    ts = valid ? ms / 1000 : (index_ == 0 ? 0.0 : std::max(byIndex, lastTs_ + 1.0 / k_.fps));
  }
  return true;
}

const PoseTrackRow* VideoSource::poseAt(double t) const {
  if (track_.empty()) return nullptr;
  auto it = std::lower_bound(track_.begin(), track_.end(), t,
                             [](const PoseTrackRow& r, double v) { return r.timestamp < v; });
  if (it == track_.end()) return &track_.back();
  if (it == track_.begin()) return &*it;
  auto prev = std::prev(it);
  return (t - prev->timestamp <= it->timestamp - t) ? &*prev : &*it;
}

bool VideoSource::next(Frame& out) {
  if (cfg_.maxFrames && index_ >= cfg_.maxFrames) return false;
  cv::Mat bgr;
  double ts = 0;
  if (hasPending_) {
    bgr = pending_;
    ts = pendingTs_;
    hasPending_ = false;
    pending_.release();
  } else if (!grab(bgr, ts)) {
    return false;
  }
  if (bgr.cols != k_.width || bgr.rows != k_.height) {
    const std::string where = kind_ == Kind::Folder ? files_[fileIndex_ - 1] : cfg_.input;
    throw InputError(where + ": frame " + std::to_string(index_) + " is " + std::to_string(bgr.cols) + "x" +
                     std::to_string(bgr.rows) + ", expected " + std::to_string(k_.width) + "x" +
                     std::to_string(k_.height));
  }
  out = Frame{};
  out.index = index_;
  out.timestamp = ts;
  out.image = color::toYcbcr(bgr, color::ChannelOrder::kBgr, cfg_.convention);
  if (const PoseTrackRow* r = poseAt(ts)) {
    out.odometryPose = r->pose;
    out.head = r->head;
    if (prevPose_) {
      const double c = std::cos(prevPose_->theta), s = std::sin(prevPose_->theta);
      const double dx = r->pose.x - prevPose_->x, dy = r->pose.y - prevPose_->y;
      out.odometry = OdometryDelta{c * dx + s * dy, -s * dx + c * dy, wrapAngle(r->pose.theta - prevPose_->theta)};
    }
    prevPose_ = r->pose;
    out.cameraPose = CameraPose::fromRobot(r->pose, r->head, cfg_.head);
  } else if (cfg_.fixedCameraPose) {
    out.cameraPose = *cfg_.fixedCameraPose;
  }
  lastTs_ = ts;
  ++index_;
  return true;
}

std::string VideoSource::describe() const {
  const char* kind = kind_ == Kind::Device ? "camera device" : kind_ == Kind::Folder ? "image folder" : "video file";
  std::string d = std::string(kind) + " " + cfg_.input;
  if (!cfg_.poseTrack.empty())
    d += " poses=" + cfg_.poseTrack;
  else if (cfg_.fixedCameraPose)
    d += " fixed camera pose";
  return d;
}

}  // namespace cp
