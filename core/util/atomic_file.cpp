#include "chromaplan/util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "chromaplan/util/errors.hpp"

namespace cp {

void checkReplaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // absent (or unreachable: the write reports it)
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": output path is a directory");
  if (!S_ISREG(st.st_mode))
    throw InputError(path +
                     ": exists and is not a regular file (device, FIFO, socket or symlink); refusing to replace it");
}

void writeFileAtomic(const std::string& path, const void* data, size_t size) {
  namespace fs = std::filesystem;
  checkReplaceable(path);
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  int fd = ::mkstemp(buf.data());
  if (fd < 0) throw std::runtime_error("cannot create temporary file in " + dir.string() + ": " + std::strerror(errno));
  const auto* p = static_cast<const char*>(data);
  size_t left = size;
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      ::unlink(buf.data());
      throw std::runtime_error("write failed for " + path + ": " + std::strerror(err));
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int err = errno;
    ::unlink(buf.data());
    throw std::runtime_error("flush failed for " + path + ": " + std::strerror(err));
  }
  // mkstemp creates 0600; give the file ordinary permissions.
  ::chmod(buf.data(), 0644);
  if (::rename(buf.data(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(buf.data());
    throw std::runtime_error("rename to " + path + " failed: " + std::strerror(err));
  }
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  writeFileAtomic(path, content.data(), content.size());
}

void ensureDirectory(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) throw InputError(path + ": exists and is not a directory");
  fs::create_directories(path, ec);
  if (ec) throw InputError(path + ": cannot create directory: " + ec.message());
}

namespace {
void fsyncPath(const std::string& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

StagedDirectory::StagedDirectory(std::string target, bool replace, const std::vector<std::string>& ownNames)
    : target_(std::move(target)) {
  namespace fs = std::filesystem;
  while (target_.size() > 1 && target_.back() == '/') target_.pop_back();
  struct stat st {};
  if (::lstat(target_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw InputError(target_ + ": exists and is not a directory");
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(target_, ec)) {
      const std::string name = e.path().filename().string();
      if (!replace) throw InputError(target_ + ": directory is not empty (use --force to replace its results)");
      const bool own = std::find(ownNames.begin(), ownNames.end(), name) != ownNames.end();
      if (!own || !e.is_regular_file(ec) || e.is_symlink(ec))
        throw InputError(target_ + ": holds '" + name +
                         "', which this command does not write; refusing to replace the directory");
    }
    if (ec) throw InputError(target_ + ": cannot list directory: " + ec.message());
  }
  const fs::path t(target_);
  const fs::path parent = t.parent_path().empty() ? fs::path(".") : t.parent_path();
  ensureDirectory(parent.string());
  std::string tmpl = (parent / ("." + t.filename().string() + ".partial.XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw InputError(target_ + ": cannot create a staging directory beside it: " + std::strerror(errno));
  ::chmod(tmpl.c_str(), 0755);
  staging_ = tmpl;
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void StagedDirectory::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(staging_, ec)) fsyncPath(e.path().string(), O_RDONLY);
  fsyncPath(staging_, O_RDONLY | O_DIRECTORY);
  struct stat st {};
  if (::lstat(target_.c_str(), &st) != 0) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error("rename " + staging_ + " -> " + target_ + " failed: " + std::strerror(errno));
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    throw std::runtime_error("cannot swap " + staging_ + " with " + target_ + ": " + std::strerror(errno));
  }
  committed_ = true;
  const fs::path parent = fs::path(target_).parent_path().empty() ? fs::path(".") : fs::path(target_).parent_path();
  fsyncPath(parent.string(), O_RDONLY | O_DIRECTORY);
  fs::remove_all(staging_, ec);  // after the exchange: the old set (absent if the target was new)
}

}  // namespace cp
