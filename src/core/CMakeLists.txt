# eggshade_core: geometry, the scene and its files, camera, lighting, frame plans, probe, images,
# and the guards every input and output goes through (atomic files removed on signals, regular-file
# inputs, terminal-safe text, checked stdout). Pure C++ (GLM, nlohmann/json, zlib and stb_image for
# PNG files in png.cpp, libimagequant and giflib for the animations' GIFs in gif.cpp): no GL.
add_library(eggshade_core STATIC
  animation.cpp
  animation_export.cpp
  apng.cpp
  atomic_file.cpp
  camera.cpp
  damage.cpp
  difference.cpp
  egg.cpp
  equation.cpp
  file_input.cpp
  font_check.cpp
  font_raster.cpp
  frame_plan.cpp
  gif.cpp
  image.cpp
  pixel_rect.cpp
  png.cpp
  png_chunks.cpp
  light_markers.cpp
  lighting.cpp
  lobe.cpp
  obj_export.cpp
  probe.cpp
  progressive.cpp
  raw_deflate.cpp
  raycast.cpp
  scene.cpp
  scene_json.cpp
  scene_json_syntax.cpp
  scene_rules.cpp
  signal_cleanup.cpp
  slice.cpp
  slice_plot.cpp
  standard_output.cpp
  terminal_text.cpp
  terms.cpp
)
eggshade_publish_headers(eggshade_core core)
target_link_libraries(eggshade_core PUBLIC glm::glm
                      PRIVATE eggshade_warnings nlohmann_json::nlohmann_json stb::stb ZLIB::ZLIB GIF::GIF
                      PkgConfig::IMAGEQUANT Threads::Threads)
target_compile_definitions(eggshade_core PUBLIC GLM_FORCE_XYZW_ONLY EGGSHADE_VERSION="${PROJECT_VERSION}")
