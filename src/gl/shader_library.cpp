// Textual includes with #line bookkeeping: the first line of every file must be #version or an
// include target, and #version stays first in the resolved text (rewritten for the dialect).
#include "gl/shader_library.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/file_input.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

std::string shown(const std::string& path) { return terminalSafe(path, kQuotedPathBytes); }

// The target of an `#include "name"` line, or nullopt for any other line. Throws on a malformed
// include or on a name that leaves the directory (absolute, or with a .. component): --shaders
// reads the files in DIR, nothing else.
std::optional<std::string> includeTarget(const std::string& line, const std::string& file, int lineNumber) {
  const std::string trimmed = line.substr(std::min(line.size(), line.find_first_not_of(" \t")));
  if (trimmed.rfind("#include", 0) != 0) return std::nullopt;
  const std::size_t open = trimmed.find('"'), close = trimmed.rfind('"');
  if (open == std::string::npos || close <= open)
    throw std::runtime_error(shown(file) + ":" + std::to_string(lineNumber) + ": malformed #include");
  std::string name = trimmed.substr(open + 1, close - open - 1);
  const bool escapes = name.empty() || name.front() == '/' || name == ".." || name.rfind("../", 0) == 0 ||
                       name.find("/../") != std::string::npos ||
                       (name.size() >= 3 && name.compare(name.size() - 3, 3, "/..") == 0);
  if (escapes)
    throw std::runtime_error(shown(file) + ":" + std::to_string(lineNumber) + ": #include \"" +
                             terminalSafe(name) +
                             "\": must name a file in the shader directory (no absolute path, no ..)");
  return name;
}

// GLSL source is text: a NUL byte would end it early where the driver reads a C string.
void requireNoNul(const std::string& text, const std::string& path) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return;
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
  throw std::runtime_error(shown(path) + ":" + std::to_string(line) +
                           ": contains a NUL byte (a shader file is text, which has none)");
}

// What the shipped files start with, and what it becomes in GLSL ES 3.00. ES has no default
// float precision in fragment shaders; highp everywhere gives the desktop's 32-bit floats (and the
// same precision in both stages, which ES requires of uniforms they share).
constexpr const char* kCoreVersion = "#version 330 core";
constexpr const char* kEsPrefix = "#version 300 es\nprecision highp float;\nprecision highp int;\n";

}  // namespace

ShaderLibrary::ShaderLibrary(std::map<std::string, std::string> files, std::string name)
    : directory_(std::move(name)),
      snapshot_(std::make_shared<const std::map<std::string, std::string>>(std::move(files))) {}

ShaderLibrary ShaderLibrary::embeddedWith(std::map<std::string, std::string> files) {
  ShaderLibrary library;
  library.extra_ = std::make_shared<const std::map<std::string, std::string>>(std::move(files));
  return library;
}

ShaderLibrary ShaderLibrary::withFile(const std::string& name, const std::string& text, int firstLine) const {
  ShaderLibrary copy = *this;
  auto files = extra_ ? *extra_ : std::map<std::string, std::string>();
  files[name] = text;
  copy.extra_ = std::make_shared<const std::map<std::string, std::string>>(std::move(files));
  auto bases = firstLines_ ? *firstLines_ : std::map<std::string, int>();
  bases[name] = firstLine;
  copy.firstLines_ = std::make_shared<const std::map<std::string, int>>(std::move(bases));
  return copy;
}

int ShaderLibrary::firstLine(const std::string& name) const {
  if (!firstLines_) return 1;
  const auto found = firstLines_->find(name);
  return found == firstLines_->end() ? 1 : found->second;
}

std::string ShaderLibrary::read(const std::string& name) const {
  if (extra_) {
    const auto found = extra_->find(name);
    if (found != extra_->end()) return found->second;
  }
  if (snapshot_) {
    const auto found = snapshot_->find(name);
    if (found == snapshot_->end()) {
      // One line with the reason, as every error (docs/robustness.md).
      std::string reason = std::strerror(ENOENT);
      if (missingReasons_)
        if (const auto known = missingReasons_->find(name); known != missingReasons_->end())
          reason = known->second;
      throw std::runtime_error(shown(*directory_ + "/" + name) + ": cannot read shader file: " + reason);
    }
    requireNoNul(found->second, *directory_ + "/" + name);
    return found->second;
  }
  if (directory_) {
    const std::string path = *directory_ + "/" + name;
    std::string text;
    try {
      text =
          readRegularFile(path, kMaxShaderFileBytes, "is larger than 256 KiB, the most a shader file may be");
    } catch (const FileInputError& e) {
      throw std::runtime_error(shown(path) + ": cannot read shader file: " + e.what());
    }
    requireNoNul(text, path);
    return text;
  }
  for (const ShaderFile& f : embeddedShaders())
    if (name == f.name) return f.text;
  throw std::runtime_error(shown(name) + ": no such embedded shader");
}

ShaderLibrary ShaderLibrary::snapshot() const {
  if (!directory_ || snapshot_) return *this;
  std::error_code error;
  if (!std::filesystem::is_directory(*directory_, error))
    throw std::runtime_error(shown(*directory_) + ": cannot list the shader directory: " +
                             (error ? error.message() : "not a directory"));
  // Only the files a program can use (docs/robustness.md): those with the name of an
  // embedded shader, and what they include, transitively. An editor's swap file, a build
  // product or a 2 GB video in DIR is never read.
  auto files = std::make_shared<std::map<std::string, std::string>>();
  auto missing = std::make_shared<std::map<std::string, std::string>>();
  // Whether NAME is in the directory; when it is not for a reason other than its absence, the
  // reason is kept for the error that a program needing it gives.
  const auto present = [&](const std::string& name) {
    std::error_code statError;
    if (std::filesystem::exists(*directory_ + "/" + name, statError)) return true;
    if (statError) (*missing)[name] = statError.message();
    return false;
  };
  std::vector<std::string> pending;
  for (const ShaderFile& f : embeddedShaders())
    if (present(f.name)) pending.push_back(f.name);
  std::set<std::string> queued(pending.begin(), pending.end());
  while (!pending.empty()) {
    const std::string name = pending.back();
    pending.pop_back();
    const std::string text = read(name);
    std::istringstream lines(text);
    int lineNumber = 0;
    for (std::string line; std::getline(lines, line);) {
      ++lineNumber;
      const std::optional<std::string> target = includeTarget(line, *directory_ + "/" + name, lineNumber);
      if (!target || queued.count(*target) || !present(*target))
        continue;  // a missing target is reported by resolve(), with the including file's name
      if (queued.size() >= kMaxShaderFiles)
        throw std::runtime_error(shown(*directory_) + ": the shaders include more than " +
                                 std::to_string(kMaxShaderFiles) + " files");
      queued.insert(*target);
      pending.push_back(*target);
    }
    (*files)[name] = text;
  }
  ShaderLibrary copy = *this;
  copy.snapshot_ = std::move(files);
  copy.missingReasons_ = std::move(missing);
  return copy;
}

bool ShaderLibrary::has(const std::string& name) const {
  if (extra_ && extra_->count(name)) return true;
  if (snapshot_) return snapshot_->count(name) > 0;
  std::error_code error;  // a name that cannot be looked at is not there
  if (directory_) return std::filesystem::is_regular_file(*directory_ + "/" + name, error);
  for (const ShaderFile& f : embeddedShaders())
    if (name == f.name) return true;
  return false;
}

std::vector<std::string> ShaderLibrary::files() const {
  std::vector<std::string> names;
  if (snapshot_)
    for (const auto& [name, text] : *snapshot_) names.push_back(name);
  return names;
}

ResolvedSource ShaderLibrary::resolve(const std::string& name, const std::string& defines) const {
  ResolvedSource out;
  std::vector<std::string> stack;
  append(name, defines, out, stack);
  return out;
}

void ShaderLibrary::append(const std::string& name, const std::string& defines, ResolvedSource& out,
                           std::vector<std::string>& stack) const {
  // Bounds that keep a resolve small whatever the files say: a cycle is named as one, and a
  // fan-out (a file including another many times, nested) stops at kMaxIncludes inclusions
  // instead of growing as a power of its width.
  if (std::find(stack.begin(), stack.end(), name) != stack.end()) {
    std::string chain;
    for (const std::string& s : stack) chain += terminalSafe(s) + " -> ";
    throw std::runtime_error(shown(name) + ": #include cycle (" + chain + terminalSafe(name) + ")");
  }
  if (static_cast<int>(stack.size()) > kMaxIncludeDepth)
    throw std::runtime_error(shown(name) + ": #include nested more than " + std::to_string(kMaxIncludeDepth) +
                             " deep");
  if (out.files.size() > kMaxIncludes)
    throw std::runtime_error(shown(stack.front()) + ": more than " + std::to_string(kMaxIncludes) +
                             " #includes in one shader");
  const int fileNumber = static_cast<int>(out.files.size());
  out.files.push_back(name);
  stack.push_back(name);
  const std::string where = directory_ ? *directory_ + "/" + name : name;
  std::istringstream lines(read(name));
  std::string line;
  int lineNumber = 0;
  const int base = firstLine(name);
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (const std::optional<std::string> target = includeTarget(line, where, lineNumber)) {
      out.text +=
          "#line " + std::to_string(firstLine(*target)) + " " + std::to_string(out.files.size()) + "\n";
      append(*target, {}, out, stack);
      out.text += "#line " + std::to_string(lineNumber + base) + " " + std::to_string(fileNumber) + "\n";
      continue;
    }
    const std::string trimmed = line.substr(std::min(line.size(), line.find_first_not_of(" \t")));
    const bool isVersion = trimmed.rfind("#version", 0) == 0;
    if (isVersion && dialect_ == GlslDialect::Es300) {
      std::string version = trimmed;
      while (!version.empty() && (version.back() == ' ' || version.back() == '\t' || version.back() == '\r'))
        version.pop_back();
      if (version != kCoreVersion)
        throw std::runtime_error(shown(name) + ":" + std::to_string(lineNumber) + ": " +
                                 terminalSafe(version) + ": only `" + kCoreVersion +
                                 "` sources can be compiled for WebGL 2 (GLSL ES 3.00)");
      out.text += kEsPrefix;
    } else {
      out.text += line;
      out.text += '\n';
    }
    if (out.text.size() > kMaxResolvedBytes)
      throw std::runtime_error(shown(stack.front()) + ": more than 1 MiB of source with its #includes");
    if (!isVersion) continue;
    out.text += defines;  // the file's own numbering starts after #version and the defines
    out.text += "#line " + std::to_string(lineNumber + base) + " " + std::to_string(fileNumber) + "\n";
  }
  stack.pop_back();
}

}  // namespace eggshade
