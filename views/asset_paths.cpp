#include "chromaplan/views/asset_paths.hpp"

#include <filesystem>
#include <system_error>

namespace cp::views {
namespace fs = std::filesystem;

namespace {
fs::path executableDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}
}  // namespace

const std::string& dataDir() {
  static const std::string dir = [] {
    std::error_code ec;
    const fs::path exe = executableDir();
    // CHROMAPLAN_BIN_TO_DATA: the install's bin/ -> share/chromaplan, relative (views.cmake).
    if (!exe.empty()) {
      const fs::path installed = (exe / CHROMAPLAN_BIN_TO_DATA).lexically_normal();
      if (fs::is_directory(installed / "assets", ec)) return installed.string();
    }
    if (fs::is_directory(fs::path(CHROMAPLAN_SOURCE_DIR) / "assets", ec)) return std::string(CHROMAPLAN_SOURCE_DIR);
    return std::string(".");
  }();
  return dir;
}

std::string assetPath(const std::string& rel) {
  std::error_code ec;
  const fs::path p = fs::path(dataDir()) / "assets" / rel;
  return fs::is_regular_file(p, ec) ? p.string() : std::string();
}

std::string uiFontPath() {
  const std::string p = CHROMAPLAN_UI_FONT;
  std::error_code ec;
  return !p.empty() && fs::is_regular_file(p, ec) ? p : std::string();
}

}  // namespace cp::views
