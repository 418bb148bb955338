#include "chromaplan/color/file_io.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {
cv::Mat decode(const std::string& path, int flags) {
  const std::vector<uint8_t> bytes = readFileBytes(path);
  cv::Mat img;
  try {
    img = cv::imdecode(bytes, flags);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw InputError(path + ": not an image OpenCV can decode");
  return img;
}
}  // namespace

cv::Mat readImageBgr(const std::string& path) {
  cv::Mat img = decode(path, cv::IMREAD_UNCHANGED);
  if (img.depth() != CV_8U) throw InputError(path + ": only 8-bit images are supported");
  if (img.channels() == 1)
    cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
  else if (img.channels() == 4)
    cv::cvtColor(img, img, cv::COLOR_BGRA2BGR);
  else if (img.channels() != 3)
    throw InputError(path + ": unsupported channel count " + std::to_string(img.channels()));
  return img;
}

cv::Mat readLabelMask(const std::string& path, cv::Size expected) {
  cv::Mat m = decode(path, cv::IMREAD_UNCHANGED);
  if (m.depth() != CV_8U) throw InputError(path + ": label mask must be 8-bit");
  if (m.channels() == 3 || m.channels() == 4) {
    std::vector<cv::Mat> ch;
    cv::split(m, ch);
    if (cv::countNonZero(ch[0] != ch[1]) || cv::countNonZero(ch[0] != ch[2]))
      throw InputError(path + ": label mask must be single-channel (or grey stored as RGB)");
    m = ch[0];
  } else if (m.channels() != 1) {
    throw InputError(path + ": label mask must be single-channel");
  }
  if (m.size() != expected)
    throw InputError(path + ": mask is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                     " but the image is " + std::to_string(expected.width) + "x" + std::to_string(expected.height));
  return m;
}

bool isUnknownClassName(const std::string& name) {
  return name == "unknown" || name == "background";
}

std::map<int, std::string> parseClassList(const std::string& spec, const std::string& what) {
  std::map<int, std::string> out;
  size_t start = 0;
  while (start <= spec.size()) {
    size_t end = spec.find(',', start);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(start, end - start);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError(what + ": entry '" + item + "' is not VALUE=NAME");
    int v = -1;
    try {
      size_t used = 0;
      v = std::stoi(item.substr(0, eq), &used);
      if (used != eq) v = -1;
    } catch (const std::exception&) {
      v = -1;
    }
    if (v < 0 || v > 255) throw InputError(what + ": value in '" + item + "' must be an integer 1..255");
    if (v == 0) throw InputError(what + ": '" + item + "': mask value 0 means 'not labelled' and cannot name a class");
    const std::string name = item.substr(eq + 1);
    if (out.count(v)) throw InputError(what + ": value " + std::to_string(v) + " listed twice");
    if (!isUnknownClassName(name)) checkColorName(name);
    out[v] = isUnknownClassName(name) ? std::string(kUnknownClass) : name;
    start = end + 1;
  }
  return out;
}

void checkOutputPath(const std::string& path, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  checkReplaceable(path);  // directories, devices, FIFOs and symlinks: never, even with --force
  if (fs::exists(path, ec) && !force) throw InputError(path + ": output file exists (use --force to overwrite)");
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError(path + ": output directory " + parent.string() + " does not exist");
}

std::vector<uint8_t> encodeImage(const cv::Mat& image, const std::string& ext, const std::string& what) {
  std::vector<uint8_t> buf;
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(ext, image, buf);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok || buf.empty()) throw InputError(what + ": cannot encode an image with extension '" + ext + "'");
  return buf;
}

void writeImageFile(const std::string& path, const cv::Mat& image) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty()) ext = ".png";
  const std::vector<uint8_t> buf = encodeImage(image, ext, path);
  writeFileAtomic(path, buf.data(), buf.size());
}

}  // namespace cp::color
