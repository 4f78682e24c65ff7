// The shader library's GLSL dialects: for WebGL 2 (GLSL ES 3.00) only the #version line of the
// shipped sources changes; a source that is not `#version 330 core` is refused rather than guessed at.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gl/lighting_variant.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {
namespace {

constexpr const char* kEsPrefix = "#version 300 es\nprecision highp float;\nprecision highp int;\n";

TEST(GlslDialect, Es300ChangesOnlyTheVersionLineOfEveryShippedStage) {
  const ShaderLibrary core;
  const ShaderLibrary es = core.withDialect(GlslDialect::Es300);
  EXPECT_EQ(core.dialect(), GlslDialect::Core330);
  EXPECT_EQ(es.dialect(), GlslDialect::Es300);
  const std::string defines = LightingVariant{2, false, 7, false}.defines();
  int stages = 0;
  for (const ShaderFile& file : embeddedShaders()) {
    const std::string name = file.name;
    if (name.size() < 5 ||
        (name.substr(name.size() - 5) != ".vert" && name.substr(name.size() - 5) != ".frag"))
      continue;
    ++stages;
    const ResolvedSource desktop = core.resolve(name, defines), browser = es.resolve(name, defines);
    const std::string version = "#version 330 core\n";
    ASSERT_EQ(desktop.text.rfind(version, 0), 0u) << name;
    EXPECT_EQ(browser.text, kEsPrefix + desktop.text.substr(version.size())) << name;
    EXPECT_EQ(browser.files, desktop.files) << name;
  }
  int files = 0;  // the stages under shaders/, from the directory itself
  for (const auto& entry : std::filesystem::directory_iterator(EGGSHADE_SHADER_DIR)) {
    const std::string ext = entry.path().extension().string();
    files += ext == ".vert" || ext == ".frag";
  }
  EXPECT_GT(files, 0);
  EXPECT_EQ(stages, files) << "every .vert and .frag under shaders/ is checked";
}

TEST(GlslDialect, Es300RefusesOtherVersionsAndNamesTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "eggshade-glsl-dialect";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "old.vert") << "// comment\n#version 410 core\nvoid main() {}\n";
  std::ofstream(dir / "plain.frag") << "#version 330\nvoid main() {}\n";
  const ShaderLibrary es = ShaderLibrary(dir.string()).withDialect(GlslDialect::Es300);
  for (const auto& [file, expected] :
       {std::pair<std::string, std::string>{"old.vert",
                                            "old.vert:2: #version 410 core: only `#version 330 core`"},
        {"plain.frag", "plain.frag:1: #version 330: only `#version 330 core`"}}) {
    try {
      es.resolve(file);
      ADD_FAILURE() << file << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
    }
  }
  // The desktop dialect passes them on as they are (the GL's compiler judges them).
  EXPECT_EQ(ShaderLibrary(dir.string()).resolve("plain.frag").text.rfind("#version 330\n", 0), 0u);
  // A snapshot keeps the dialect.
  EXPECT_EQ(es.snapshot().dialect(), GlslDialect::Es300);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace eggshade
