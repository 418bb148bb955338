#include "chromaplan/util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "chromaplan/util/errors.hpp"

namespace cp {

void writeFileAtomic(const std::string& path, const void* data, size_t size) {
  namespace fs = std::filesystem;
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

}  // namespace cp
