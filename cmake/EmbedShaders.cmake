# Embeds every file under shaders/ into the binary at build time, as a sorted table of
# {name, text} pairs, so the program needs no files at run time (--shaders DIR reads from disk).
function(eggshade_embed_shaders out_var shader_dir)
  file(GLOB shader_files CONFIGURE_DEPENDS ${shader_dir}/*.glsl ${shader_dir}/*.vert
       ${shader_dir}/*.frag)
  list(SORT shader_files)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DFILES=${shader_files}"
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedShadersScript.cmake
    DEPENDS ${shader_files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedShadersScript.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()
