// libFuzzer target for the shader preprocessor (#include with #line bookkeeping) against an
// in-memory directory: whatever the files say, resolve() either gives a source within the bounds
// (docs/robustness.md: at most 64 inclusions, 1 MiB) or throws a one-line, terminal-safe
// message; it never hangs or grows without bound. Input: files as "=== NAME\n" then the text up
// to the next "\n=== " (texts may hold any byte, NUL included); the first file is resolved.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>

#include "core/terminal_text.hpp"
#include "gl/shader_library.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace eggshade;
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::map<std::string, std::string> files;
  std::string top;
  static const std::string kHeader = "=== ";
  std::size_t at = input.rfind(kHeader, 0) == 0 ? 0 : std::string::npos;
  while (at != std::string::npos) {
    const std::size_t nameStart = at + kHeader.size();
    const std::size_t newline = input.find('\n', nameStart);
    const std::string name =
        input.substr(nameStart, newline == std::string::npos ? std::string::npos : newline - nameStart);
    const std::size_t textStart = newline == std::string::npos ? input.size() : newline + 1;
    const std::size_t next = input.find("\n" + kHeader, textStart);
    files[name] = input.substr(textStart, next == std::string::npos ? std::string::npos : next - textStart);
    if (top.empty()) top = name.empty() ? std::string(" ") : name;
    at = next == std::string::npos ? std::string::npos : next + 1;
  }
  if (files.empty()) files[top = "main.frag"] = input;  // no headers: one file
  const ShaderLibrary library(files, "fuzz");
  try {
    const ResolvedSource out = library.resolve(top, "#define FUZZ 1\n");
    if (out.files.size() > ShaderLibrary::kMaxIncludes + 1) {
      std::fprintf(stderr, "%zu files in one resolve\n", out.files.size());
      std::abort();
    }
    // Each line of the output is a source line (bounded) or one of the #line directives, which
    // come two per inclusion and one per #version.
    if (out.text.size() > ShaderLibrary::kMaxResolvedBytes + 256 * 1024 + 64 * (out.files.size() + 8)) {
      std::fprintf(stderr, "%zu bytes resolved\n", out.text.size());
      std::abort();
    }
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos || terminalSafe(what, 1 << 20) != what) {
      std::fprintf(stderr, "a message that is not one terminal-safe line: %s\n",
                   terminalSafe(what, 1 << 20).c_str());
      std::abort();
    }
  }
  return 0;
}
