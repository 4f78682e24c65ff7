# eggshade_gl: the renderer. GL only (the glad loader): programs and the shaders embedded from
# shaders/, RAII GL objects, pass state, mesh buffers, targets, overlays, and ImGui's GL side.
# glad is linked PRIVATE: a target using eggshade_gl does not get the GL headers, so the headers
# it may include (renderer, overlays, offscreen_target, framebuffer_read, imgui_renderer, debug,
# loader, lighting_variant, shader_library, program, objects, frame_target, slice_drawing, gpu_timer, gpu_fence) must be free of them, and code above gl/ that
# includes gl/gl.hpp (directly or through pass_state, lighting_uniforms) does not compile. The GL
# tests and benchmarks, which call GL themselves, link glad_gl on their own.
eggshade_embed_shaders(eggshade_shaders_embedded ${PROJECT_SOURCE_DIR}/shaders)
add_library(eggshade_gl STATIC
  debug.cpp
  framebuffer_read.cpp
  gpu_fence.cpp
  gpu_timer.cpp
  lighting_uniforms.cpp
  lighting_variant.cpp
  mesh_buffers.cpp
  objects.cpp
  offscreen_target.cpp
  overlays.cpp
  pass_state.cpp
  program.cpp
  renderer.cpp
  renderer_programs.cpp
  shader_library.cpp
  slice_drawing.cpp
  ${eggshade_shaders_embedded}
)
eggshade_publish_headers(eggshade_gl gl)
target_link_libraries(eggshade_gl PUBLIC eggshade_core PRIVATE glad_gl eggshade_warnings)
if(EGGSHADE_HAVE_VIEWER)
  target_sources(eggshade_gl PRIVATE imgui_renderer.cpp)
  target_link_libraries(eggshade_gl PRIVATE imgui_backends)
endif()
