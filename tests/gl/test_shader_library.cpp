// The shader preprocessor (#include with #line bookkeeping) on in-memory directories, and its
// bounds: what a --shaders directory can make eggshade read and build (docs/robustness.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "gl/shader_library.hpp"

namespace eggshade {
namespace {

using Files = std::map<std::string, std::string>;

std::string errorOf(const ShaderLibrary& library, const std::string& name) {
  try {
    library.resolve(name);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ShaderLibrary, ResolvesIncludesWithLineDirectives) {
  const ShaderLibrary library(Files{{"main.frag", "#version 330 core\n#include \"a.glsl\"\nvoid main() {}\n"},
                                    {"a.glsl", "float a() { return 1.0; }\n"}});
  const ResolvedSource out = library.resolve("main.frag", "#define X 1\n");
  EXPECT_EQ(out.files, (std::vector<std::string>{"main.frag", "a.glsl"}));
  EXPECT_EQ(out.text,
            "#version 330 core\n#define X 1\n#line 2 0\n#line 1 1\nfloat a() { return 1.0; }\n#line 3 "
            "0\nvoid main() {}\n");
}

TEST(ShaderLibrary, AFileIncludedTwiceSideBySideIsNoCycle) {
  const ShaderLibrary library(Files{{"m", "#include \"a\"\n#include \"a\"\n"}, {"a", "x\n"}});
  EXPECT_EQ(library.resolve("m").files.size(), 3u);
}

TEST(ShaderLibrary, ACycleIsNamed) {
  const ShaderLibrary library(
      {{"m", "#include \"a\"\n"}, {"a", "#include \"b\"\n"}, {"b", "#include \"a\"\n"}});
  EXPECT_NE(errorOf(library, "m").find("#include cycle (m -> a -> b -> a)"), std::string::npos)
      << errorOf(library, "m");
}

TEST(ShaderLibrary, AFanOutStopsAtTheIncludeBound) {
  // Each file includes the next three times: 3^8 inclusions at depth 8 unless bounded.
  std::map<std::string, std::string> files;
  for (int k = 0; k < 8; ++k) {
    const std::string next = "f" + std::to_string(k + 1);
    files["f" + std::to_string(k)] =
        "#include \"" + next + "\"\n#include \"" + next + "\"\n#include \"" + next + "\"\n";
  }
  files["f8"] = "leaf\n";
  const std::string error = errorOf(ShaderLibrary(files), "f0");
  EXPECT_NE(error.find("more than 64 #includes in one shader"), std::string::npos) << error;
}

TEST(ShaderLibrary, DepthIsBounded) {
  std::map<std::string, std::string> files;
  for (int k = 0; k < 12; ++k)
    files["f" + std::to_string(k)] = "#include \"f" + std::to_string(k + 1) + "\"\n";
  files["f12"] = "leaf\n";
  const std::string error = errorOf(ShaderLibrary(files), "f0");
  EXPECT_NE(error.find("#include nested more than 8 deep"), std::string::npos) << error;
}

TEST(ShaderLibrary, IncludesStayInTheDirectory) {
  for (const char* name : {"/etc/passwd", "../x.glsl", "a/../../x", "a/..", ".."}) {
    const ShaderLibrary library(Files{{"m", std::string("#include \"") + name + "\"\n"}});
    EXPECT_NE(errorOf(library, "m").find("must name a file in the shader directory"), std::string::npos)
        << name;
  }
  EXPECT_NE(errorOf(ShaderLibrary(Files{{"m", "#include a.glsl\n"}}), "m").find("malformed #include"),
            std::string::npos);
}

TEST(ShaderLibrary, ANulByteIsAnErrorWithItsLine) {
  const ShaderLibrary library(Files{{"m", std::string("line one\nline two\0 hidden\n", 26)}}, "dir");
  EXPECT_NE(errorOf(library, "m").find("dir/m:2: contains a NUL byte"), std::string::npos)
      << errorOf(library, "m");
}

TEST(ShaderLibrary, NamesInMessagesAreEscaped) {
  const ShaderLibrary library(Files{{"m", "#include \"\x1b[2Jx\"\n"}});
  const std::string error = errorOf(library, "m");
  EXPECT_NE(error.find("\\x1b[2Jx"), std::string::npos) << error;
  EXPECT_EQ(error.find('\x1b'), std::string::npos);
}

TEST(ShaderLibrary, ASnapshotReadsOnlyTheFilesProgramsUse) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "eggshade-shader-snapshot";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "phong.frag") << "#version 330 core\n#include \"extra/helpers.glsl\"\n";
  fs::create_directories(dir / "extra");
  std::ofstream(dir / "extra/helpers.glsl") << "// helpers\n";
  std::ofstream(dir / "notes.txt") << "not a shader\n";
  std::ofstream(dir / ".phong.frag.swp") << std::string(10, '\0');
  const std::vector<std::string> files = ShaderLibrary(dir.string()).snapshot().files();
  EXPECT_EQ(files, (std::vector<std::string>{"extra/helpers.glsl", "phong.frag"}));
  // A file over the size bound is refused before it is read.
  std::ofstream(dir / "phong.frag") << std::string(ShaderLibrary::kMaxShaderFileBytes + 1, ' ');
  try {
    ShaderLibrary(dir.string()).snapshot();
    ADD_FAILURE() << "a file over 256 KiB was read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 256 KiB"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eggshade
