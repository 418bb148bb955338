#include "chromaplan/views/document/file_listing.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace cp::views {

namespace fs = std::filesystem;

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Absolute and without "." / ".." / a trailing separator, even for paths that do not exist.
fs::path normalised(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  if (a.has_relative_path() && a.filename().empty()) a = a.parent_path();
  return a;
}
}  // namespace

bool matchesExtension(const std::string& name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  const std::string n = lower(name);
  for (const std::string& e : extensions) {
    const std::string x = lower(e);
    if (n.size() > x.size() && n.compare(n.size() - x.size(), x.size(), x) == 0) return true;
  }
  return false;
}

DirectoryListing listDirectory(const std::string& dir, const std::vector<std::string>& extensions, bool showHidden) {
  DirectoryListing out;
  out.dir = normalised(dir.empty() ? fs::path(".") : fs::path(dir)).string();
  std::error_code ec;
  if (!fs::exists(out.dir, ec)) {
    out.error = ec ? out.dir + ": " + ec.message() : "no such directory: " + out.dir;
    return out;
  }
  if (!fs::is_directory(out.dir, ec)) {
    out.error = "not a directory: " + out.dir;
    return out;
  }
  fs::directory_iterator it(out.dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = out.dir + ": " + ec.message();
    return out;
  }
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) {
      out.error = out.dir + ": " + ec.message();
      break;
    }
    FileEntry e;
    e.name = it->path().filename().string();
    if (!showHidden && !e.name.empty() && e.name[0] == '.') continue;
    std::error_code ec2;
    e.directory = it->is_directory(ec2);  // follows links: a link to a directory is one
    if (!e.directory) {
      if (!matchesExtension(e.name, extensions)) continue;
      const uintmax_t s = it->file_size(ec2);
      e.size = ec2 ? 0 : s;
    }
    out.entries.push_back(std::move(e));
  }
  std::sort(out.entries.begin(), out.entries.end(), [](const FileEntry& a, const FileEntry& b) {
    if (a.directory != b.directory) return a.directory;
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  });
  return out;
}

std::string absolutePath(const std::string& path) {
  return normalised(path).string();
}

std::string parentDirectory(const std::string& dir) {
  const fs::path p = normalised(dir);
  return (p.has_relative_path() ? p.parent_path() : p).string();
}

PathChoice resolveTypedPath(const std::string& typed, const std::string& base) {
  PathChoice c;
  fs::path p(typed);
  if (!typed.empty() && typed[0] == '~') {
    if (const char* home = std::getenv("HOME")) p = fs::path(home) / typed.substr(typed.size() > 1 ? 2 : 1);
  }
  if (p.is_relative()) p = fs::path(base) / p;
  c.path = normalised(p).string();
  std::error_code ec;
  if (fs::is_directory(c.path, ec))
    c.kind = PathChoice::Kind::Directory;
  else if (fs::exists(c.path, ec))
    c.kind = PathChoice::Kind::File;
  return c;
}

}  // namespace cp::views
