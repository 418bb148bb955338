// The Workbench's files: File > Open world / run log / color map / image through the file
// dialog, recent files (kept in the ini file), a map without a world (--camera/--map),
// the export directory next to the world or log, and the Camera panel's native-size export.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/run/run_outputs.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/views/workbench.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {

namespace fs = std::filesystem;

namespace {
using Kind = RecentFile::Kind;

const char* kindName(Kind k) {
  switch (k) {
    case Kind::World:
      return "world";
    case Kind::RunLog:
      return "log";
    case Kind::ColorMap:
      return "map";
    case Kind::Image:
      return "image";
  }
  return "world";
}

void throwIfMissing(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) && !ec) throw InputError("file not found: " + path);
}
}  // namespace

void Workbench::showOpenDialog(Kind kind) {
  static const struct {
    Kind kind;
    const char* title;
    FileFilter filter;
  } kDialogs[] = {
      {Kind::World, "Open world", {"Worlds (*.json)", {".json"}}},
      {Kind::RunLog, "Open run log", {"Run logs (*.cplog)", {".cplog"}}},
      {Kind::ColorMap, "Open color map", {"Color maps (*.cpmap)", {".cpmap"}}},
      {Kind::Image, "Open image", {"Images (*.png, *.jpg, *.ppm, *.bmp)", {".png", ".jpg", ".jpeg", ".ppm", ".bmp"}}},
  };
  for (const auto& d : kDialogs) {
    if (d.kind != kind) continue;
    // Start where the last file of the kind was, else the last file, else next to the world.
    std::string start = doc_.path().empty() ? std::string() : parentDirectory(absolutePath(doc_.path()));
    if (!recent_.empty()) start = parentDirectory(recent_.front().path);
    for (const RecentFile& r : recent_)
      if (r.kind == kind) {
        start = parentDirectory(r.path);
        break;
      }
    if (kind == Kind::World && !doc_.path().empty()) start = doc_.path();
    dialogKind_ = kind;
    dialogSave_ = false;
    fileDialog_.open(d.title, start, {d.filter});
  }
}

void Workbench::openFile(Kind kind, const std::string& path) {
  switch (kind) {
    case Kind::World:
      loadWorldFile(path);
      break;
    case Kind::RunLog:
      openRunLog(path);
      break;
    case Kind::ColorMap:
      openColorMap(path);
      break;
    case Kind::Image:
      openImage(path);
      break;
  }
}

bool Workbench::openRunLog(const std::string& path, std::string* error) {
  const bool ok = reportFailure(
      [&] {
        throwIfMissing(path);
        const std::string dir = fs::path(absolutePath(path)).parent_path().string();
        const std::string world = findWorldForLog(path, "", {dir, ".", dataDir()});
        World w = loadWorld(world);  // before anything changes: a bad world keeps the old one
        doc_.set(w, world);
        worldReplaced();
        mapOverRun_ = false;
        startReplay(path);
        setExportDir(exportDirFor(path));
        addRecent(Kind::RunLog, path);
      },
      error);
  if (!ok) showError(lastError_);
  return ok;
}

bool Workbench::openColorMap(const std::string& path, std::string* error) {
  const bool ok = reportFailure(
      [&] {
        throwIfMissing(path);
        auto map = std::make_shared<color::MapBundle>(color::loadCpmap(path));
        setMapBundle(map);
        mapOverRun_ = true;
        applyState();  // the Color space shows the map's Gaussians (and marks the camera dirty)
        // Without a world of its own (or with the map's world only) the colors are the map's.
        if (doc_.path().empty()) showWithoutWorld(map);
        statusMessage = "opened color map " + path + " (" + color::mapSummary(*map) + ")";
        if (exportDir_[0] == 0 || doc_.path().empty()) setExportDir(exportDirFor(path));
        addRecent(Kind::ColorMap, path);
      },
      error);
  if (!ok) showError(lastError_);
  return ok;
}

void Workbench::showWithoutWorld(const std::shared_ptr<const color::MapBundle>& map) {
  World w;
  w.name = "(no world)";
  w.description = "only a color map and camera images: no field, no objects";
  w.objects.clear();
  if (map)
    for (size_t k = 1; k <= map->set.size(); ++k) {
      const color::ColorModel& m = map->set.at(static_cast<color::Label>(k));
      ColorDef c;
      c.name = m.name;
      c.display = {m.display.r, m.display.g, m.display.b};
      w.colors.push_back(c);
    }
  setWorld(w, "");
  for (const Panel p : {Panel::Field, Panel::WorldEditor, Panel::RunControl}) visible(p) = false;
  visible(Panel::Camera) = visible(Panel::ColorsTable) = true;
  // The layout's places of the panels left would leave two thirds of the window empty and the
  // camera small: the camera and its colors on the left, color space and export on the right.
  PanelRects r{};
  r[static_cast<size_t>(Panel::Camera)] = {0.0f, 0.0f, 0.6f, 0.62f};
  r[static_cast<size_t>(Panel::ColorsTable)] = {0.0f, 0.62f, 0.6f, 0.38f};
  r[static_cast<size_t>(Panel::ColorSpace)] = {0.6f, 0.0f, 0.4f, 0.62f};
  r[static_cast<size_t>(Panel::Export)] = {0.6f, 0.62f, 0.4f, 0.38f};
  noWorldRects_ = r;
}

void Workbench::addRecent(Kind kind, const std::string& path) {
  const std::string a = absolutePath(path);
  recent_.erase(std::remove_if(recent_.begin(), recent_.end(), [&](const RecentFile& r) { return r.path == a; }),
                recent_.end());
  recent_.insert(recent_.begin(), RecentFile{kind, a});
  if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
  settingsChanged();
}

bool Workbench::openRecent(size_t index) {
  if (index >= recent_.size()) return false;
  const RecentFile r = recent_[index];
  std::error_code ec;
  if (!fs::exists(r.path, ec)) {
    recent_.erase(recent_.begin() + static_cast<std::ptrdiff_t>(index));
    settingsChanged();
    showError("file not found: " + r.path + " (removed from the recent files)");
    return false;
  }
  requestOpenFile(r.kind, r.path);
  return true;
}

void Workbench::applySettings(const std::vector<std::string>& lines) {
  recent_.clear();
  for (const std::string& l : lines) {
    if (l.rfind("Tiled=", 0) == 0) tiled_ = l.substr(6) != "0";
    if (l.rfind("ExportCurrentFrame=", 0) == 0) exportCurrentFrame_ = l.substr(19) == "1";
    if (l.rfind("Recent=", 0) != 0 || recent_.size() >= kMaxRecent) continue;
    // Recent=KIND PATH
    const std::string v = l.substr(7);
    const size_t sp = v.find(' ');
    if (sp == std::string::npos) continue;
    for (const Kind k : {Kind::World, Kind::RunLog, Kind::ColorMap, Kind::Image})
      if (v.compare(0, sp, kindName(k)) == 0) recent_.push_back({k, v.substr(sp + 1)});
  }
}

std::vector<std::string> Workbench::settingsLines() const {
  std::vector<std::string> out{std::string("Tiled=") + (tiled_ ? "1" : "0"),
                               std::string("ExportCurrentFrame=") + (exportCurrentFrame_ ? "1" : "0")};
  for (const RecentFile& r : recent_) out.push_back(std::string("Recent=") + kindName(r.kind) + " " + r.path);
  return out;
}

void Workbench::settingsChanged() {
  if (onSettings) onSettings(settingsLines());
}

// ---------------------------------------------------------------- export

std::string Workbench::exportDirFor(const std::string& file) {
  const fs::path a = absolutePath(file);
  return (a.parent_path() / (a.stem().string() + "_export")).string();
}

void Workbench::setExportCurrentFrame(bool on) {
  if (on == exportCurrentFrame_) return;
  exportCurrentFrame_ = on;
  settingsChanged();
}

void Workbench::setExportDir(const std::string& dir) {
  std::snprintf(exportDir_, sizeof exportDir_, "%s", dir.c_str());
}

void Workbench::writeOrAsk(const std::vector<std::string>& files, std::function<void()> action) {
  std::vector<std::string> there;
  std::error_code ec;
  for (const std::string& f : files)
    if (fs::exists(f, ec)) there.push_back(f);
  if (there.empty()) {
    action();
    return;
  }
  promptOverwrite(there.size() == 1 ? there.front() + " exists. Overwrite?"
                                    : std::to_string(there.size()) + " files already exist (e.g. " + there.front() +
                                          ").\nOverwrite them?",
                  std::move(action));
}

void Workbench::requestExport(Export what) {
  const std::string dir = exportDir_;
  switch (what) {
    case Export::ColorMaps: {
      std::vector<std::string> files;
      for (const std::string& f : colorMapExportFiles()) files.push_back((fs::path(dir) / f).string());
      writeOrAsk(files, [this, dir] { exportColorMaps(dir, nullptr); });
      break;
    }
    case Export::StatsJson: {
      const std::string path = (fs::path(dir) / "color_stats.json").string();
      writeOrAsk({path}, [this, path] { exportStatsJson(path, nullptr); });
      break;
    }
    case Export::Camera:
      writeOrAsk(cameraExportFiles(dir), [this, dir] { exportCamera(dir, nullptr); });
      break;
  }
}

bool Workbench::correctionsUnexported() const {
  const MapEditor& e = doc_.mapEditor();
  return !e.corrections().empty() && e.revision() != exportedCorrections_;
}

std::vector<std::string> Workbench::cameraExportFiles(const std::string& dir) const {
  return {(fs::path(dir) / "camera_raw.png").string(), (fs::path(dir) / "camera_labels.png").string()};
}

bool Workbench::exportCamera(const std::string& dir, std::string* message) {
  const bool ok = reportFailure(
      [&] {
        const CameraFrameView& cam = player_.state().camera;
        if (cam.ycbcr.empty() || cam.ycbcr.type() != CV_8UC3) throw InputError("no camera image to export");
        const cv::Mat bgr = color::ycbcrToBgr(cam.ycbcr);
        cv::Mat labels(bgr.size(), CV_8UC3, cv::Scalar(0, 0, 0));
        const auto set = currentModels();
        if (const color::ColorMap* m = shownMap(); m && set)
          labels = color::renderLabels(*set, color::segment(*m, cam.ycbcr), labels, 1.0);
        ensureDirectory(dir);
        const auto files = cameraExportFiles(dir);
        for (size_t i = 0; i < files.size(); ++i) {
          std::vector<uchar> png;
          if (!cv::imencode(".png", i == 0 ? bgr : labels, png)) throw std::runtime_error("PNG encoding failed");
          writeFileAtomic(files[i], png.data(), png.size());
        }
        statusMessage = "wrote " + files[0] + " and camera_labels.png (" + std::to_string(bgr.cols) + "x" +
                        std::to_string(bgr.rows) + ")";
      },
      message);
  if (ok && message) *message = statusMessage;
  return ok;
}

}  // namespace cp::views
