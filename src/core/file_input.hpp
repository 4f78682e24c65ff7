// Reading an input file (a scene, a shader, the recent-files list) without hanging on what is not
// a regular file and without reading more than a bound.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace eggshade {

// Why an input could not be read; what() is the reason alone ("is a FIFO (named pipe), not a
// regular file"), the caller names the file in its own message format.
class FileInputError : public std::runtime_error {
 public:
  enum class Kind { CannotOpen, NotRegular, Directory, TooLarge, ReadFailed };
  FileInputError(Kind kind, const std::string& reason) : std::runtime_error(reason), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// The whole of the regular file at `path`, at most `maxBytes` of it (docs/robustness.md):
// what stat() finds there is checked before the file is opened, so a FIFO, a device or a socket
// is refused without being opened (opening a FIFO blocks until a writer comes; opening a device
// can act on it); the open itself is non-blocking and checked again with fstat(), for a path
// swapped in between. A file larger than `maxBytes` is refused before it is read (and a file
// that grows while being read, at maxBytes + 1). `tooLargeReason` is the TooLarge message.
std::string readRegularFile(const std::string& path, std::size_t maxBytes, const std::string& tooLargeReason);

// "a FIFO (named pipe)", "a character device", … for a stat() mode that is not a regular file.
std::string describeFileType(unsigned mode);

// Whether `a` and `b` name the same existing file (device and inode, as `cp` and `mv` decide
// it), whatever the spelling: links, "./", "..", hard links.
bool isSameFile(const std::string& a, const std::string& b);

}  // namespace eggshade
