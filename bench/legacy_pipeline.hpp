// The report's own pipeline as a baseline: fixed-function glLight lighting with immediate-mode
// glBegin/glEnd over the N×N grid, on a compatibility context. Free of GL headers, because its
// implementation uses the system's GL/gl.h while the rest of the bench uses glad.
#pragma once

#include <memory>
#include <string>

#include "core/image.hpp"
#include "core/scene.hpp"

namespace eggshade::bench {

class LegacyPipeline {
 public:
  // Creates its own compatibility context (and leaves it current) and a W×H target with
  // `samples` samples, the same kind of target `eggshade bench` draws into.
  LegacyPipeline(int width, int height, int samples);
  ~LegacyPipeline();
  LegacyPipeline(const LegacyPipeline&) = delete;
  LegacyPipeline& operator=(const LegacyPipeline&) = delete;

  // The report's grid of (N+1)² points with their normals, computed once as the report does
  // before drawing; the per-frame cost is sending all of them through glBegin/glEnd.
  void setSubdivisions(int n);
  // One frame: clear, lights and material, the grid as triangles. Does not wait for completion.
  void drawFrame(const Scene& scene);
  void finish();
  Image read();  // resolves and reads back the last frame, top row first
  std::string renderer() const;
  std::size_t triangleCount() const;  // what glBegin(GL_TRIANGLES) is given per frame

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace eggshade::bench
