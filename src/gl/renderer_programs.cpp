// The renderer's programs: built when a frame first needs them and kept, rebuilt from disk on a
// reload, and the user's own equation compiled into the lit ones with its errors at its lines.
#include <algorithm>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gl/renderer_impl.hpp"

namespace eggshade {

const char* Renderer::Impl::fragmentFile(Kind kind) {
  static const char* const files[] = {"gouraud.frag",  "phong.frag",   "flat.frag",
                                      "analytic.frag", "normals.frag", "coverage.frag"};
  return files[static_cast<int>(kind)];
}

namespace {

constexpr const char* kEquationFile = "equation.glsl";
// The user's equation's lines are numbered from here in its programs (ShaderLibrary::withFile):
// no shipped file is this long, so a line at or past it in a log is the equation's.
constexpr int kEquationFirstLine = 100001;

// The variant the default scene draws with: what a --shaders directory is checked against.
LightingVariant defaultVariant() { return lightingVariant(lightingInputs(defaultScene())); }

// A compiler's log as problems of the equation: a line numbered from kEquationFirstLine is the
// equation's own, at its line; any other is the shipped code's around it (lighting.glsl calling
// a lightTerms() that is not there), a whole-text problem. Mesa writes "0:12(5): error: …",
// ANGLE (WebGL) "ERROR: 0:12: …". The number before the colon, the GLSL source-string number,
// is not trusted: Mesa gives 0 for an error found after parsing, whatever the #line said.
std::vector<EquationProblem> problemsFromLog(const GlslCompileError& error) {
  static const std::regex entry(R"(^\s*(?:ERROR:\s*)?(\d+):(\d+)(?:\(\d+\))?:\s*(?:error:\s*)?(.*)$)");
  std::vector<EquationProblem> problems;
  std::size_t start = 0;
  while (start < error.log.size()) {
    const std::size_t end = std::min(error.log.find('\n', start), error.log.size());
    const std::string line = error.log.substr(start, end - start);
    start = end + 1;
    std::smatch m;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line.find("warning") != std::string::npos)
      continue;
    if (!std::regex_match(line, m, entry)) {
      problems.push_back({0, line});
      continue;
    }
    const int at = std::stoi(m[2].str());
    if (at >= kEquationFirstLine)
      problems.push_back({at - kEquationFirstLine + 1, m[3].str()});
    else
      problems.push_back({0, "in the shipped shaders that call it: " + m[3].str()});
  }
  if (problems.empty()) problems.push_back({0, error.what()});
  return problems;
}

}  // namespace

Renderer::Impl::SurfaceProgram::SurfaceProgram(Program built, const std::vector<EquationParameter>& own)
    : program(std::move(built)),
      viewProjection(program.location("u_viewProjection")),
      facet(program.location("u_facet")),
      analytic(program.location("u_analytic")),
      lighting(program) {
  for (const EquationParameter& parameter : own)
    parameters.push_back(program.location(parameter.name.c_str()));
  program.checkEveryUniformIsSet();
}

Renderer::Impl::SurfaceProgram Renderer::Impl::build(const ShaderLibrary& library, const ProgramKey& key,
                                                     const std::vector<EquationParameter>& parameters) {
  const auto& [kind, variant, own] = key;
  const char* vertex = kind == Kind::Gouraud ? "gouraud.vert" : "phong.vert";
  // A --shaders directory copied before a debug view or the analytic shading existed lacks its
  // file: that program then uses the embedded copy rather than making the lesson's shaders
  // unusable (docs/viewer.md "Teaching tools", the shader watch).
  const bool lit = isLit(kind);
  const bool ownFile = (lit && kind != Kind::Analytic) || library.has(fragmentFile(kind));
  const std::string label = std::string(fragmentFile(kind)) + " program (" +
                            (lit ? variant.describe() : "no lighting") + (own ? ", your equation" : "") + ")";
  // Which program failed belongs to the error's one line; only a compiler's own log follows it.
  const auto named = [&](const std::string& what) {
    const std::size_t firstLineEnd = std::min(what.find('\n'), what.size());
    return what.substr(0, firstLineEnd) + " (compiled for " + label + ")" + what.substr(firstLineEnd);
  };
  ShaderLibrary from = ownFile ? library : library.embedded();
  if (own && !ownFile) from = from.withFile(kEquationFile, library.text(kEquationFile), kEquationFirstLine);
  try {
    return SurfaceProgram(Program(from, vertex, fragmentFile(kind), label, variant.defines()),
                          own ? parameters : std::vector<EquationParameter>{});
  } catch (const GlslCompileError& e) {
    throw GlslCompileError(named(e.what()), e.log);
  } catch (const std::exception& e) {
    throw std::runtime_error(named(e.what()));
  }
}

std::vector<Renderer::Impl::ProgramKey> Renderer::Impl::defaultKeys() {
  std::vector<ProgramKey> keys;
  for (Kind kind : {Kind::Gouraud, Kind::Phong, Kind::Flat, Kind::Analytic, Kind::Normals})
    keys.emplace_back(kind, kind == Kind::Normals ? LightingVariant{} : defaultVariant(), false);
  // Coverage is not checked here: it has no file of the lesson's to check.
  return keys;
}

Renderer::Impl::Impl(ShaderLibrary library, ShaderFallback fallback)
    : source_(std::move(library)), compiled_(source_.snapshot()), fallback_(fallback) {
  if (!source_.fromDisk()) return;  // the embedded sources are checked by the tests
  for (const ProgramKey& key : defaultKeys()) programs_.emplace(key, build(compiled_, key));
}

ShaderLibrary Renderer::Impl::ownLibrary(const ShaderLibrary& base) const {
  return base.withFile(kEquationFile, ownSource_, kEquationFirstLine);
}

std::string Renderer::Impl::reloadShaders() {
  try {
    const ShaderLibrary sources = source_.snapshot();
    ProgramCache rebuilt;
    for (const ProgramKey& key : defaultKeys()) rebuilt.emplace(key, build(sources, key));
    for (const ProgramKey& key : recent_)
      if (!rebuilt.count(key))
        rebuilt.emplace(
            key, std::get<2>(key) ? build(ownLibrary(sources), key, ownParameters_) : build(sources, key));
    compiled_ = sources;
    programs_ = std::move(rebuilt);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

void Renderer::Impl::useEquation(const std::string& source) {
  if (source == ownSource_) return;
  for (auto it = programs_.begin(); it != programs_.end();)
    it = std::get<2>(it->first) ? programs_.erase(it) : std::next(it);
  recent_.erase(
      std::remove_if(recent_.begin(), recent_.end(), [](const ProgramKey& k) { return std::get<2>(k); }),
      recent_.end());
  ownSource_ = source;
  ownParameters_ = checkEquation(source).parameters;
  ownBroken_ = false;
}

std::vector<EquationProblem> Renderer::Impl::compileEquation(const std::string& source,
                                                             const LightingInputs& lighting) {
  const EquationCheck check = checkEquation(source);
  if (!check.problems.empty()) return check.problems;
  // Every lit shading at once, so that switching between them after a good compile never fails.
  const LightingVariant variant = lightingVariant(lighting);
  const ShaderLibrary library = compiled_.withFile(kEquationFile, source, kEquationFirstLine);
  ProgramCache built;
  try {
    for (Kind kind : {Kind::Phong, Kind::Gouraud, Kind::Flat, Kind::Analytic})
      built.emplace(ProgramKey{kind, variant, true}, build(library, {kind, variant, true}, check.parameters));
  } catch (const GlslCompileError& e) {
    return problemsFromLog(e);
  } catch (const std::exception& e) {
    return {{0, e.what()}};
  }
  useEquation(source);
  for (auto& [key, built_program] : built) programs_.insert_or_assign(key, std::move(built_program));
  return {};
}

const Renderer::Impl::SurfaceProgram& Renderer::Impl::program(const ProgramKey& wanted) {
  // A scene's own equation that did not compile draws as the shipped one (the viewer says so).
  const ProgramKey key = std::get<2>(wanted) && ownBroken_
                             ? ProgramKey{std::get<0>(wanted), std::get<1>(wanted), false}
                             : wanted;
  constexpr std::size_t kRecent = 4;  // a wipe draws two; a few more for switching back
  const auto seen = std::find(recent_.begin(), recent_.end(), key);
  if (seen != recent_.begin()) {
    if (seen != recent_.end()) recent_.erase(seen);
    recent_.push_front(key);
    if (recent_.size() > kRecent) recent_.pop_back();
  }
  auto found = programs_.find(key);
  if (found != programs_.end()) return found->second;
  if (std::get<2>(key)) {
    try {
      return programs_.emplace(key, build(ownLibrary(compiled_), key, ownParameters_)).first->second;
    } catch (const std::exception& e) {
      if (fallback_ == ShaderFallback::Fail) throw;
      ownBroken_ = true;
      fallbackLog_ = std::string(e.what()) + "\n(the shipped equation draws instead)";
      return program({std::get<0>(key), std::get<1>(key), false});
    }
  }
  try {
    return programs_.emplace(key, build(compiled_, key)).first->second;
  } catch (const std::exception& e) {
    // The embedded sources always compile (the tests say so): only a directory gets here.
    if (!compiled_.fromDisk() || fallback_ == ShaderFallback::Fail) throw;
    fallbackLog_ = std::string(e.what()) + "\n(the embedded shaders draw this combination instead)";
    return programs_.emplace(key, build(compiled_.embedded(), key)).first->second;
  }
}

}  // namespace eggshade
