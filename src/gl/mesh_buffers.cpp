// Interleaved position + normal, 32-bit indices (N = 2048 has 4 million vertices).
#include "gl/mesh_buffers.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

#include "gl/gl.hpp"

namespace eggshade {

MeshBuffers::MeshBuffers()
    : vertexArray_(makeVertexArray()), vertices_(makeBuffer()), indices_(makeBuffer()) {
  glBindVertexArray(vertexArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());  // recorded in the vertex array
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(EggVertex),
                        reinterpret_cast<const void*>(offsetof(EggVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(EggVertex),
                        reinterpret_cast<const void*>(offsetof(EggVertex, normal)));
  glBindVertexArray(0);
  labelObject(GL_VERTEX_ARRAY, vertexArray_.get(), "egg vertex array");
  labelObject(GL_BUFFER, vertices_.get(), "egg vertices");
  labelObject(GL_BUFFER, indices_.get(), "egg indices");
}

void MeshBuffers::upload(const EggMesh& mesh) {
  glBindVertexArray(vertexArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(EggVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  indexCount_ = mesh.indices.size();
  subdivisions_ = mesh.subdivisions;
}

void MeshBuffers::draw(std::size_t chunkTriangles) const {
  glBindVertexArray(vertexArray_.get());
  const std::size_t chunk = chunkTriangles > 0 ? 3 * chunkTriangles : indexCount_;
  for (std::size_t first = 0; first < indexCount_; first += chunk) {
    const std::size_t count = std::min(chunk, indexCount_ - first);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
    if (first + count < indexCount_) glFlush();
  }
  glBindVertexArray(0);
}

std::size_t trianglesPerFlush() {
  const GLubyte* renderer = glGetString(GL_RENDERER);
  const std::string name = renderer ? reinterpret_cast<const char*>(renderer) : "";
  const bool software =
      name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos;
  return software ? 256 * 1024 : 0;
}

}  // namespace eggshade
