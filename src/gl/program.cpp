// Compile, link, and report failures with the files behind GLSL's source-string numbers.
#include "gl/program.hpp"

#include <stdexcept>
#include <type_traits>

#include "gl/debug.hpp"
#include "gl/gl.hpp"

namespace eggshade {

static_assert(std::is_same_v<GLint, int>, "gl/program.hpp returns uniform locations as int");

namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
            : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
            : glGetShaderInfoLog(object, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
  return log;
}

Shader compile(GLenum stage, const ShaderLibrary& library, const std::string& file,
               const std::string& defines) {
  const ResolvedSource source = library.resolve(file, defines);
  Shader shader(glCreateShader(stage));
  const char* text = source.text.c_str();
  glShaderSource(shader.get(), 1, &text, nullptr);
  glCompileShader(shader.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string files;
    for (std::size_t k = 0; k < source.files.size(); ++k)
      files += (k ? ", " : "") + std::to_string(k) + " = " + source.files[k];
    const std::string where = library.fromDisk() ? *library.directory() + "/" + file : file;
    const std::string log = infoLog(shader.get(), false);
    throw GlslCompileError(where + ": GLSL compile error (source numbers: " + files + "):\n" + log, log);
  }
  labelObject(GL_SHADER, shader.get(), file.c_str());
  return shader;
}

}  // namespace

std::string stageCompileError(const ShaderLibrary& library, const std::string& file, bool vertex,
                              const std::string& defines) {
  try {
    compile(vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER, library, file, defines);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

Program::Program(const ShaderLibrary& library, const std::string& vertexFile, const std::string& fragmentFile,
                 const std::string& label, const std::string& defines)
    : label_(label) {
  const Shader vertex = compile(GL_VERTEX_SHADER, library, vertexFile, defines);
  const Shader fragment = compile(GL_FRAGMENT_SHADER, library, fragmentFile, defines);
  name_ = ProgramName(glCreateProgram());
  glAttachShader(name_.get(), vertex.get());
  glAttachShader(name_.get(), fragment.get());
  // Attribute locations are fixed here so every program shares one vertex array layout.
  glBindAttribLocation(name_.get(), 0, "a_position");
  glBindAttribLocation(name_.get(), 1, "a_normal");
  glLinkProgram(name_.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(name_.get(), GL_LINK_STATUS, &ok);
  if (!ok)
    throw std::runtime_error(vertexFile + " + " + fragmentFile + ": GLSL link error:\n" +
                             infoLog(name_.get(), true));
  glDetachShader(name_.get(), vertex.get());
  glDetachShader(name_.get(), fragment.get());
  labelObject(GL_PROGRAM, name_.get(), label.c_str());

  GLint count = 0, longest = 0;
  glGetProgramiv(name_.get(), GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(name_.get(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  for (GLint k = 0; k < count; ++k) {
    std::string text(static_cast<std::size_t>(std::max(longest, 1)), '\0');
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(name_.get(), static_cast<GLuint>(k), longest, &length, &size, &type, text.data());
    text.resize(static_cast<std::size_t>(length));
    // A uniform array of basic types is named "u_x[0]"; every element is asked for by its own name.
    activeUniforms_.push_back(text);
  }
  claimed_.assign(activeUniforms_.size(), false);
}

void Program::use() const { glUseProgram(name_.get()); }

int Program::location(const char* uniform) {
  for (std::size_t k = 0; k < activeUniforms_.size(); ++k)
    if (activeUniforms_[k] == uniform) claimed_[k] = true;
  return glGetUniformLocation(name_.get(), uniform);
}

void Program::checkEveryUniformIsSet() const {
  if (!isDebugContext()) return;
  for (std::size_t k = 0; k < activeUniforms_.size(); ++k)
    if (!claimed_[k])
      throw std::runtime_error(label_ + ": the shaders declare uniform " + activeUniforms_[k] +
                               ", which nothing sets (a renamed uniform?)");
}

}  // namespace eggshade
