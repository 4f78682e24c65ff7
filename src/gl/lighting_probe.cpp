// One GL_POINTS draw into an RGBA32F framebuffer, one pixel per sample.
#include "gl/lighting_probe.hpp"

#include <cassert>

#include "gl/renderer.hpp"

namespace eggshade {

GpuLightingProbe::GpuLightingProbe(const ShaderLibrary& library) : library_(library) {}

std::vector<glm::vec3> GpuLightingProbe::evaluate(const Scene& scene,
                                                  const std::vector<SurfaceSample>& samples,
                                                  const glm::dvec3& eye, int termMask) {
  assert(!samples.empty());
  const int width = 256, height = static_cast<int>((samples.size() + width - 1) / width);
  Texture colour = makeTexture();
  glBindTexture(GL_TEXTURE_2D, colour.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  labelObject(GL_TEXTURE, colour.get(), "lighting probe results");
  Framebuffer framebuffer = makeFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour.get(), 0);
  labelObject(GL_FRAMEBUFFER, framebuffer.get(), "lighting probe");

  Buffer vertices = makeBuffer();
  VertexArray vertexArray = makeVertexArray();
  glBindVertexArray(vertexArray.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(samples.size() * sizeof(SurfaceSample)),
               samples.data(), GL_STREAM_DRAW);
  labelObject(GL_BUFFER, vertices.get(), "lighting probe samples");
  labelObject(GL_VERTEX_ARRAY, vertexArray.get(), "lighting probe vertex array");
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(SurfaceSample), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(SurfaceSample),
                        reinterpret_cast<const void*>(sizeof(glm::vec3)));

  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  LightingVariant variant = lightingVariant(scene, termMask);
  variant.srgbOutput = false;  // lightingUnclamped is before the output encoding
  auto found = programs_.find(variant);
  if (found == programs_.end())
    found = programs_
                .emplace(variant, Program(library_, "lighting_probe.vert", "lighting_probe.frag",
                                          "lighting probe program", variant.defines()))
                .first;
  const Program& program = found->second;
  program.use();
  setLightingUniforms(program, scene, eye, termMask);
  program.set("u_targetWidth", width);
  program.set("u_targetHeight", height);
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

}  // namespace eggshade
