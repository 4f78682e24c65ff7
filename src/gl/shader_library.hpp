// Where the GLSL sources come from: the copies embedded at build time, or a directory on disk
// (--shaders DIR). Resolves our `#include "file"` lines, which GLSL 330 itself lacks, and writes
// the sources in the GLSL dialect of the context they are compiled for.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace eggshade {

struct ShaderFile {
  const char* name;
  const char* text;
};
// Generated from shaders/ by cmake/EmbedShaders.cmake.
const std::vector<ShaderFile>& embeddedShaders();

// A shader stage's source after includes, with the list of files it came from: file k of the
// list is GLSL source-string number k in `#line` directives, so compiler logs can be mapped back.
struct ResolvedSource {
  std::string text;
  std::vector<std::string> files;
};

// The GLSL a context compiles. The files under shaders/ are written once, as `#version 330 core`
// bodies that are also valid GLSL ES 3.00; for WebGL 2 only their first line differs (docs/browser.md,
// "The browser").
enum class GlslDialect {
  Core330,  // desktop OpenGL 3.3 core: the files as they are
  Es300,    // OpenGL ES 3.0 / WebGL 2: `#version 300 es` and highp default precisions instead
};

class ShaderLibrary {
 public:
  // Bounds on what a --shaders directory can make eggshade read and build (docs/robustness.md):
  // every file is read whole before anything is compiled, so each is bounded.
  static constexpr std::size_t kMaxShaderFileBytes = 256 * 1024;  // the embedded ones are < 8 KiB
  static constexpr std::size_t kMaxShaderFiles = 64;              // in one snapshot
  static constexpr std::size_t kMaxIncludes = 64;                 // inclusions in one resolve()
  static constexpr int kMaxIncludeDepth = 8;
  static constexpr std::size_t kMaxResolvedBytes = 1 << 20;  // one stage's source, included

  // Embedded sources.
  ShaderLibrary() = default;
  // Sources read from `directory` at each resolve() (so edits are picked up).
  explicit ShaderLibrary(std::string directory) : directory_(std::move(directory)) {}
  // Sources held in memory, name -> text, as a directory's snapshot is (tests, fuzzing); `name`
  // stands for the directory in messages.
  explicit ShaderLibrary(std::map<std::string, std::string> files, std::string name = "(in memory)");
  // The embedded sources plus `files` (name → text), which come first: how a program that is
  // not part of eggshade (a test's) includes the shipped lighting.glsl.
  static ShaderLibrary embeddedWith(std::map<std::string, std::string> files);

  // The text of file `name` as it is, without resolving its includes (throws as resolve()).
  std::string text(const std::string& name) const { return read(name); }
  // The same sources with `name` holding `text` instead (the user's equation.glsl), its lines
  // numbered from `firstLine` in the #line directives: a number no other file reaches tells its
  // lines apart in a compiler's log even where the compiler gets the source-string number wrong
  // (Mesa's, for an error found after parsing, names string 0).
  ShaderLibrary withFile(const std::string& name, const std::string& text, int firstLine = 1) const;
  // The same sources, resolved for `dialect` (snapshots keep it).
  ShaderLibrary withDialect(GlslDialect dialect) const {
    ShaderLibrary copy = *this;
    copy.dialect_ = dialect;
    return copy;
  }
  GlslDialect dialect() const { return dialect_; }
  // The embedded sources in this library's dialect: what stands in when a --shaders directory's
  // file is missing or broken (a plain ShaderLibrary() would be desktop GLSL in the browser).
  ShaderLibrary embedded() const { return ShaderLibrary().withDialect(dialect_); }

  bool fromDisk() const { return directory_.has_value(); }
  const std::optional<std::string>& directory() const { return directory_; }
  // The directory's files as they are now, served from memory from then on: what compiled stays
  // compilable (for combinations built later) while the files on disk are being edited. Only
  // the files a program can use are read: those named as an embedded shader, and the files they
  // #include, transitively, each a regular file of at most kMaxShaderFileBytes without NUL. The
  // embedded library is returned as it is. Throws std::runtime_error when the directory is gone
  // or a file breaks a bound.
  ShaderLibrary snapshot() const;
  // The names a snapshot (or an in-memory library) holds; empty otherwise.
  std::vector<std::string> files() const;
  // Whether `name` exists (on disk, in the snapshot, or embedded).
  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the file when it is missing or holds a NUL byte, when an
  // include is malformed, leaves the directory or recurses, when the bounds above are passed, or
  // when its #version line is not `#version 330 core` and the dialect must replace it.
  // `defines` (whole lines) go right after the top file's #version, line numbers unchanged.
  ResolvedSource resolve(const std::string& name, const std::string& defines = {}) const;

 private:
  std::string read(const std::string& name) const;
  void append(const std::string& name, const std::string& defines, ResolvedSource& out,
              std::vector<std::string>& stack) const;
  std::optional<std::string> directory_;
  GlslDialect dialect_ = GlslDialect::Core330;
  std::shared_ptr<const std::map<std::string, std::string>> snapshot_;  // set by snapshot()
  std::shared_ptr<const std::map<std::string, std::string>> extra_;     // set by embeddedWith()
  std::shared_ptr<const std::map<std::string, int>> firstLines_;        // set by withFile()
  int firstLine(const std::string& name) const;
  // Why a file the snapshot looked for is not in it, when that is not "No such file or
  // directory" (a directory that cannot be searched, a name too long...).
  std::shared_ptr<const std::map<std::string, std::string>> missingReasons_;
};

}  // namespace eggshade
