// Interleaved position + normal, 32-bit indices (N = 2048 has 4 million vertices).
#include "gl/mesh_buffers.hpp"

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

void MeshBuffers::draw() const {
  glBindVertexArray(vertexArray_.get());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace eggshade
