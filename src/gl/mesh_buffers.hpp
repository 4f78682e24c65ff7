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
  void draw() const;  // the triangles, with whatever program is in use
  std::size_t indexCount() const { return indexCount_; }
  int subdivisions() const { return subdivisions_; }

 private:
  VertexArray vertexArray_;
  Buffer vertices_, indices_;
  std::size_t indexCount_ = 0;
  int subdivisions_ = 0;
};

}  // namespace eggshade
