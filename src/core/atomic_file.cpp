// Temporary file + fsync + rename: the POSIX recipe for an all-or-nothing file replacement, with
// the rules of docs/robustness.md for what already is at the path.
#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/random.h>  // getentropy
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/file_input.hpp"
#include "core/signal_cleanup.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

// Symbolic links followed before a target is replaced: as many as the kernel follows (SYMLOOP_MAX
// on Linux is 40).
constexpr int kMaxSymlinks = 40;
constexpr std::string_view kTemporaryMark = ".tmp-";
constexpr std::size_t kRandomLetters = 6;

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string baseNameOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw std::runtime_error(terminalSafe(path, kQuotedPathBytes) + ": " + what + ": " + std::strerror(error));
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error(terminalSafe(path, kQuotedPathBytes) + ": " + why);
}

// The process's umask without changing it: umask(2) can only read it by setting it, and setting
// it, even for an instant, races with files other threads create (the viewer writes its
// screenshot on one thread while another may write imgui.ini). Linux shows it in
// /proc/self/status; elsewhere the set-and-restore is done once, at the first call.
mode_t processUmask() {
  static const mode_t mask = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

// The file a chain of symbolic links ends at (it may not exist yet: `ln -s new.png out.png`
// then writes new.png, as a shell's `>` would). Only the last component is resolved: a rename
// through linked directories is a rename in the directory they lead to.
std::string followSymlinks(const std::string& path) {
  std::string current = path;
  for (int k = 0; k <= kMaxSymlinks; ++k) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
    std::string target(static_cast<std::size_t>(PATH_MAX), '\0');
    const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
    if (n <= 0) fail(path, "cannot read the symbolic link", n < 0 ? errno : ENOENT);
    target.resize(static_cast<std::size_t>(n));
    current = target.front() == '/' ? target : directoryOf(current) + "/" + target;
  }
  fail(path, "cannot follow the symbolic links", ELOOP);
}

// NAME.tmp-XXXXXX beside the target. A name near NAME_MAX (255 bytes on most file systems) is
// cut, on a UTF-8 character boundary, to leave room for the suffix, so a 245-255 byte name can
// still be written; the random letters and O_EXCL keep two such names apart.
std::string temporaryName(const std::string& target) {
  const std::string directory = directoryOf(target);
  std::string base = baseNameOf(target);
  long nameMax = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  if (nameMax <= 0) nameMax = NAME_MAX;
  const std::size_t room = static_cast<std::size_t>(nameMax) - kTemporaryMark.size() - kRandomLetters;
  if (base.size() > room) {
    std::size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xc0) == 0x80) --cut;
    base.resize(cut);
  }
  static constexpr char kLetters[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char random[kRandomLetters];
  // getentropy (glibc, and Emscripten for the browser page) rather than Linux-only getrandom.
  if (::getentropy(random, sizeof random) != 0) {
    const auto seed =
        static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        static_cast<unsigned long long>(::getpid()) << 20;
    for (std::size_t k = 0; k < kRandomLetters; ++k) random[k] = static_cast<unsigned char>(seed >> (7 * k));
  }
  std::string name =
      (target.find('/') == std::string::npos ? "" : directory + "/") + base + std::string(kTemporaryMark);
  for (unsigned char r : random) name += kLetters[r % (sizeof kLetters - 1)];
  return name;
}

// Character devices and FIFOs are written in place, as `cp` and a shell's `>` write them:
// /dev/null discards, /dev/full fails with ENOSPC, a FIFO feeds the process reading it (one with
// no reader is an error at once, not a wait). Nothing is renamed over the node.
void writeInPlace(const std::string& path, std::string_view bytes, bool fifo) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (fifo && errno == ENXIO) refuse(path, "is a FIFO (named pipe) that no process is reading");
    fail(path, "cannot be opened for writing", errno);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    ::close(fd);
    refuse(path, "changed while being opened (no longer a device or a FIFO)");
  }
  // Blocking from here: a reader that is slower than we write is waited for, as by any writer.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      fail(path, "write failed", error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(path, "close failed", errno);
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw std::runtime_error("an output file name must not be empty");
  struct stat existing {};
  bool replacing = false;
  if (::stat(path.c_str(), &existing) == 0) {
    if (S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode))
      return writeInPlace(path, bytes, S_ISFIFO(existing.st_mode));
    if (!S_ISREG(existing.st_mode))
      refuse(path,
             "is " + describeFileType(existing.st_mode) +
                 "; an output replaces a regular file, or is written into a character device or a FIFO");
    if (existing.st_nlink > 1)
      refuse(path,
             "has " + std::to_string(existing.st_nlink) +
                 " hard links; replacing it would cut it off from the others (write elsewhere, or remove "
                 "it first)");
    replacing = true;
  } else if (errno != ENOENT) {
    fail(path, "cannot be written", errno);
  }
  const std::string target = followSymlinks(path);  // a link is followed: its target is replaced

  // The temporary file is covered by the signal handler before it exists (docs/robustness.md):
  // SIGINT, SIGTERM, SIGHUP or SIGXFSZ from here on leaves nothing behind.
  std::optional<TemporaryFileGuard> guard;
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    temporary = temporaryName(target);
    guard.emplace(temporary);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOCTTY | O_CLOEXEC, 0600);
    if (fd < 0 && (errno != EEXIST || attempt == 100)) {
      const int error = errno;
      guard.reset();
      fail(path, "cannot create a file in that directory", error);
    }
  }
  auto abandon = [&](const char* what, int error) {
    ::close(fd);
    ::unlink(temporary.c_str());
    guard.reset();
    fail(path, what, error);
  };
  // A replaced file keeps its owner and group where the process may set them (root, or its own
  // files), then its permission bits (without set-user-ID, set-group-ID and sticky, which a new
  // content must not inherit); a new file gets the usual 0666 under the umask.
  if (replacing) {
    if ((existing.st_uid != ::geteuid() || existing.st_gid != ::getegid()) &&
        ::fchown(fd, existing.st_uid, existing.st_gid) != 0)
      (void)!::fchown(fd, static_cast<uid_t>(-1), existing.st_gid);  // at least the group, if allowed
    if (::fchmod(fd, existing.st_mode & 0777) != 0) abandon("cannot set permissions", errno);
  } else if (::fchmod(fd, 0666 & ~processUmask()) != 0) {
    abandon("cannot set permissions", errno);
  }
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon("write failed", n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync failed", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    guard.reset();
    fail(path, "close failed", error);
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    guard.reset();
    fail(path, "cannot rename the finished file into place", error);
  }
  guard.reset();
  // Make the rename itself durable; failing here does not undo a complete, renamed file.
  const int dir = ::open(directoryOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace eggshade
