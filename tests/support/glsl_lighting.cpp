// One GL_POINTS draw into an RGBA32F framebuffer, one pixel per sample: the lighting equation's
// and the egg's GLSL.
#include "glsl_lighting.hpp"

#include <cassert>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "gl/lighting_uniforms.hpp"
#include "gl/objects.hpp"

namespace eggshade::testing {
namespace {

std::string readHarnessShader(const std::string& name) {
  const std::string path = std::string(EGGSHADE_TEST_SUPPORT_SHADERS) + "/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the harness shader");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ShaderLibrary withHarness(const ShaderLibrary& library) {
  // The lighting.glsl under test comes from `library`; a directory library is read into memory.
  std::map<std::string, std::string> files = {
      {"glsl_lighting.vert", readHarnessShader("glsl_lighting.vert")},
      {"glsl_lighting.frag", readHarnessShader("glsl_lighting.frag")}};
  if (library.fromDisk()) files["lighting.glsl"] = library.resolve("lighting.glsl").text;
  return ShaderLibrary::embeddedWith(std::move(files));
}

}  // namespace

GlslLightingEvaluator::GlslLightingEvaluator(const ShaderLibrary& library) : library_(withHarness(library)) {}

std::vector<glm::vec3> GlslLightingEvaluator::evaluate(const LightingInputs& inputs,
                                                       const std::vector<SurfaceSample>& samples,
                                                       const glm::dvec3& eye) {
  LightingVariant variant = lightingVariant(inputs);
  variant.srgbOutput = false;  // lightingUnclamped is before the output encoding
  auto found = programs_.find(variant);
  if (found == programs_.end())
    found = programs_
                .emplace(variant, Program(library_, "glsl_lighting.vert", "glsl_lighting.frag",
                                          "GLSL lighting harness program", variant.defines()))
                .first;
  Program& program = found->second;
  program.use();
  const LightingUniforms lighting(program);
  lighting.set(inputs, eye);
  return drawSamplePoints(program, samples);
}

GlslEggEvaluator::GlslEggEvaluator()
    : program_(ShaderLibrary::embeddedWith({{"glsl_egg.vert", readHarnessShader("glsl_egg.vert")},
                                            {"glsl_lighting.frag", readHarnessShader("glsl_lighting.frag")}}),
               "glsl_egg.vert", "glsl_lighting.frag", "GLSL egg harness program",
               LightingVariant{}.defines()) {}

std::vector<glm::vec3> GlslEggEvaluator::evaluate(EggFunction function,
                                                  const std::vector<glm::vec3>& inputs) {
  std::vector<SurfaceSample> samples(inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) samples[k].position = inputs[k];
  program_.use();
  setUniform(program_.location("u_function"), static_cast<int>(function));
  return drawSamplePoints(program_, samples);
}

std::vector<glm::vec3> drawSamplePoints(Program& program, const std::vector<SurfaceSample>& samples) {
  assert(!samples.empty());
  const int width = 256, height = static_cast<int>((samples.size() + width - 1) / width);
  Texture colour = makeTexture();
  glBindTexture(GL_TEXTURE_2D, colour.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  labelObject(GL_TEXTURE, colour.get(), "GLSL harness results");
  Framebuffer framebuffer = makeFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour.get(), 0);
  labelObject(GL_FRAMEBUFFER, framebuffer.get(), "GLSL harness target");

  Buffer vertices = makeBuffer();
  VertexArray vertexArray = makeVertexArray();
  glBindVertexArray(vertexArray.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(samples.size() * sizeof(SurfaceSample)),
               samples.data(), GL_STREAM_DRAW);
  labelObject(GL_BUFFER, vertices.get(), "GLSL harness samples");
  labelObject(GL_VERTEX_ARRAY, vertexArray.get(), "GLSL harness vertex array");
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(SurfaceSample), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(SurfaceSample),
                        reinterpret_cast<const void*>(sizeof(glm::vec3)));

  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  program.use();
  setUniform(program.location("u_targetWidth"), width);
  setUniform(program.location("u_targetHeight"), height);
  program.checkEveryUniformIsSet();
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(samples.size()));
  glUseProgram(0);
  glBindVertexArray(0);

  std::vector<float> pixels(static_cast<std::size_t>(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<glm::vec3> out(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k)
    out[k] = {pixels[4 * k], pixels[4 * k + 1], pixels[4 * k + 2]};
  return out;
}

}  // namespace eggshade::testing
