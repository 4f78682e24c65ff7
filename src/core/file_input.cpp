// stat, then a non-blocking open checked with fstat, then a bounded read: no input can hang us.
#include "core/file_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace eggshade {

std::string describeFileType(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string readRegularFile(const std::string& path, std::size_t maxBytes,
                            const std::string& tooLargeReason) {
  using Kind = FileInputError::Kind;
  auto refuseType = [](unsigned mode) {
    if (S_ISDIR(mode)) return FileInputError(Kind::Directory, "is a directory");
    return FileInputError(Kind::NotRegular, "is " + describeFileType(mode) + ", not a regular file");
  };
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0)
    throw FileInputError(Kind::CannotOpen, std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(before.st_mode)) throw refuseType(before.st_mode);
  if (static_cast<unsigned long long>(before.st_size) > maxBytes)
    throw FileInputError(Kind::TooLarge, tooLargeReason);

  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw FileInputError(Kind::CannotOpen, std::string("cannot be read: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat opened {};
  if (::fstat(fd, &opened) != 0)
    throw FileInputError(Kind::ReadFailed, std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(opened.st_mode)) throw refuseType(opened.st_mode);  // swapped since the stat()

  std::string text;
  text.reserve(static_cast<std::size_t>(opened.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileInputError(Kind::ReadFailed, std::string("read failed: ") + std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > maxBytes) throw FileInputError(Kind::TooLarge, tooLargeReason);
  }
  return text;
}

bool isSameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

}  // namespace eggshade
