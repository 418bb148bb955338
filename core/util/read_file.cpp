#include "chromaplan/util/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "chromaplan/util/errors.hpp"

namespace cp {

namespace {

// What a non-regular file is, for the error message.
std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "is a directory, not a file";
  if (S_ISFIFO(m)) return "is a FIFO (pipe), not a regular file";
  if (S_ISCHR(m) || S_ISBLK(m)) return "is a device, not a regular file";
  if (S_ISSOCK(m)) return "is a socket, not a regular file";
  return "is not a regular file";
}

[[noreturn]] void failErrno(const std::string& path, int err) {
  if (err == ENOENT) throw InputError(path + ": does not exist");
  throw InputError(path + ": cannot open file for reading: " + std::strerror(err));
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

template <class Buffer>
Buffer readBounded(const std::string& path, uint64_t maxBytes) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise block before fstat can refuse it.
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) failErrno(path, errno);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) failErrno(path, errno);
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
  const auto tooLarge = [&](uint64_t n) {
    return InputError(path + ": file is " + std::to_string(n) + " bytes, more than the limit of " +
                      std::to_string(maxBytes) + " bytes");
  };
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  if (size > maxBytes) throw tooLarge(size);
  Buffer out(static_cast<size_t>(size), 0);
  size_t got = 0;
  // Read to the end, not to st_size: a file that grows meanwhile must still respect the cap.
  for (;;) {
    if (got == out.size()) {
      if (out.size() > maxBytes) throw tooLarge(out.size());
      out.resize(out.size() + 4096);
    }
    const ssize_t n = ::read(fd.get(), &out[got], out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": read error: " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  if (got > maxBytes) throw tooLarge(got);
  out.resize(got);
  return out;
}

}  // namespace

void requireRegularFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failErrno(path, errno);
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
}

std::vector<uint8_t> readFileBytes(const std::string& path, uint64_t maxBytes) {
  return readBounded<std::vector<uint8_t>>(path, maxBytes);
}

std::string readFileText(const std::string& path, uint64_t maxBytes) {
  return readBounded<std::string>(path, maxBytes);
}

}  // namespace cp
