// The egg mesh on the GPU: one vertex array with its vertex and index buffers.
#pragma once

#include <cstddef>

#include "core/egg.hpp"
#include "gl/objects.hpp"

namespace eggshade {

class MeshBuffers {
 public:
  MeshBuffers();
  // Replaces the contents (buffer storage is respecified, so the driver can orphan the old one).
  void upload(const EggMesh& mesh);
  // The triangles, with whatever program is in use; with chunkTriangles > 0 in draws of that
  // many triangles with a glFlush after each (see trianglesPerFlush()).
  void draw(std::size_t chunkTriangles = 0) const;
  std::size_t indexCount() const { return indexCount_; }
  int subdivisions() const { return subdivisions_; }

 private:
  VertexArray vertexArray_;
  Buffer vertices_, indices_;
  std::size_t indexCount_ = 0;
  int subdivisions_ = 0;
};

// How many triangles a large draw should send between glFlush calls on the current context: 0
// (one draw) on a GPU. On Mesa's software rasterisers a flush hands the triangles binned so far
// to the rasteriser threads while the main thread goes on transforming and binning the rest, so
// the two overlap instead of taking turns (docs/performance.md has what that bought). Smaller
// chunks cost more per-scene overhead than they overlap.
std::size_t trianglesPerFlush();

}  // namespace eggshade
