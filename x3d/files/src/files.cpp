#include "stride/files/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace stride::files {

namespace {

// An I/O failure: ErrorKind::io, the field naming the path.
Error io_error(const std::string& path, std::string message) { return Error::io(path, std::move(message)); }

std::string reason() { return std::strerror(errno); }

// Writes all of `bytes` to `fd` (write may take less than asked); false on an error.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

}  // namespace

Result<std::string> read_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return io_error(path, path + ": cannot open the " + what + " (" + reason() + ")");
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      return Error::invalid_argument("size", path + ": the file is larger than " + std::to_string(max_bytes) +
                                                 " bytes, the most a " + what + " may be");
    }
  }
  if (in.bad()) return io_error(path, path + ": cannot read the " + what);
  return text;
}

Status write_file_atomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) return io_error(path, "the output path is empty");
  // A fresh temporary name beside the target (same directory, so the rename is atomic).
  std::string temporary = path + ".stride-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return io_error(path, path + ": cannot create a temporary file beside it (" + reason() + ")");
  // mkstemp makes the file private; give it the permissions a plain new file would have.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  bool ok = ::fchmod(fd, static_cast<mode_t>(0666 & ~mask)) == 0 && write_all(fd, bytes) && ::fsync(fd) == 0;
  std::string why = ok ? std::string() : reason();
  if (::close(fd) != 0 && ok) {
    ok = false;
    why = reason();
  }
  if (!ok) {
    std::remove(temporary.c_str());
    return io_error(path, path + ": cannot write the temporary file '" + temporary + "' (" + why + ")");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    why = reason();
    std::remove(temporary.c_str());
    return io_error(path,
                    path + ": cannot rename the temporary file '" + temporary + "' to it (" + why + ")");
  }
  return Ok{};
}

}  // namespace stride::files
