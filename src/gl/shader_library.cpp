// Textual includes with #line bookkeeping: the first line of every file must be #version or an
// include target, and #version stays first in the resolved text (rewritten for the dialect).
#include "gl/shader_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eggshade {
namespace {

// What the shipped files start with, and what it becomes in GLSL ES 3.00. ES has no default
// float precision in fragment shaders; highp everywhere gives the desktop's 32-bit floats (and the
// same precision in both stages, which ES requires of uniforms they share).
constexpr const char* kCoreVersion = "#version 330 core";
constexpr const char* kEsPrefix = "#version 300 es\nprecision highp float;\nprecision highp int;\n";

}  // namespace

ShaderLibrary ShaderLibrary::embeddedWith(std::map<std::string, std::string> files) {
  ShaderLibrary library;
  library.extra_ = std::make_shared<const std::map<std::string, std::string>>(std::move(files));
  return library;
}

std::string ShaderLibrary::read(const std::string& name) const {
  if (extra_) {
    const auto found = extra_->find(name);
    if (found != extra_->end()) return found->second;
  }
  if (snapshot_) {
    const auto found = snapshot_->find(name);
    if (found == snapshot_->end())
      throw std::runtime_error(*directory_ + "/" + name + ": cannot read shader file");
    return found->second;
  }
  if (directory_) {
    const std::string path = *directory_ + "/" + name;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot read shader file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  for (const ShaderFile& f : embeddedShaders())
    if (name == f.name) return f.text;
  throw std::runtime_error(name + ": no such embedded shader");
}

ShaderLibrary ShaderLibrary::snapshot() const {
  if (!directory_ || snapshot_) return *this;
  auto files = std::make_shared<std::map<std::string, std::string>>();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(*directory_, error)) {
    if (!entry.is_regular_file(error)) continue;
    const std::string name = entry.path().filename().string();
    (*files)[name] = read(name);
  }
  if (error) throw std::runtime_error(*directory_ + ": cannot list the shader directory: " + error.message());
  ShaderLibrary copy = *this;
  copy.snapshot_ = std::move(files);
  return copy;
}

bool ShaderLibrary::has(const std::string& name) const {
  if (extra_ && extra_->count(name)) return true;
  if (snapshot_) return snapshot_->count(name) > 0;
  if (directory_) return std::filesystem::is_regular_file(*directory_ + "/" + name);
  for (const ShaderFile& f : embeddedShaders())
    if (name == f.name) return true;
  return false;
}

ResolvedSource ShaderLibrary::resolve(const std::string& name, const std::string& defines) const {
  ResolvedSource out;
  append(name, defines, out, 0);
  return out;
}

void ShaderLibrary::append(const std::string& name, const std::string& defines, ResolvedSource& out,
                           int depth) const {
  if (depth > 8) throw std::runtime_error(name + ": #include nested too deep (a cycle?)");
  const int fileNumber = static_cast<int>(out.files.size());
  out.files.push_back(name);
  std::istringstream lines(read(name));
  std::string line;
  int lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    const std::string trimmed = line.substr(std::min(line.size(), line.find_first_not_of(" \t")));
    if (trimmed.rfind("#include", 0) == 0) {
      const std::size_t open = trimmed.find('"'), close = trimmed.rfind('"');
      if (open == std::string::npos || close <= open)
        throw std::runtime_error(name + ":" + std::to_string(lineNumber) + ": malformed #include");
      out.text += "#line 1 " + std::to_string(out.files.size()) + "\n";
      append(trimmed.substr(open + 1, close - open - 1), {}, out, depth + 1);
      out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileNumber) + "\n";
      continue;
    }
    const bool isVersion = trimmed.rfind("#version", 0) == 0;
    if (isVersion && dialect_ == GlslDialect::Es300) {
      std::string version = trimmed;
      while (!version.empty() && (version.back() == ' ' || version.back() == '\t' || version.back() == '\r'))
        version.pop_back();
      if (version != kCoreVersion)
        throw std::runtime_error(name + ":" + std::to_string(lineNumber) + ": " + version + ": only `" +
                                 kCoreVersion + "` sources can be compiled for WebGL 2 (GLSL ES 3.00)");
      out.text += kEsPrefix;
    } else {
      out.text += line;
      out.text += '\n';
    }
    if (!isVersion) continue;
    out.text += defines;  // the file's own numbering starts after #version and the defines
    out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileNumber) + "\n";
  }
}

}  // namespace eggshade
