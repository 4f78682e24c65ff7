# The page's fonts: DejaVu Sans and DejaVu Sans Mono (fonts-dejavu-core) cut down at build time
# to the characters of assets/fonts/page-glyphs.txt by fontTools' pyftsubset (python3-fonttools),
# which makes the page about 1 MB lighter (docs/browser.md "Weight and loading"). Hinting and
# OpenType layout go too: Dear ImGui's rasteriser (stb_truetype) reads neither.
set(EGGSHADE_PAGE_GLYPHS ${CMAKE_CURRENT_LIST_DIR}/../assets/fonts/page-glyphs.txt)
get_filename_component(EGGSHADE_PAGE_GLYPHS ${EGGSHADE_PAGE_GLYPHS} ABSOLUTE)
set(EGGSHADE_DEJAVU_DIR /usr/share/fonts/truetype/dejavu)

# Writes DejaVuSans.ttf and DejaVuSansMono.ttf (the subsets) into `dir` when `target` is built;
# `outputs_var` receives their paths.
function(eggshade_page_fonts target dir outputs_var)
  execute_process(COMMAND /usr/bin/python3 -c "import fontTools.subset" RESULT_VARIABLE no_fonttools
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_fonttools)
    message(FATAL_ERROR "eggshade: fontTools is missing for the page's fonts (run make deps: python3-fonttools)")
  endif()
  set(outputs)
  foreach(font DejaVuSans DejaVuSansMono)
    set(source ${EGGSHADE_DEJAVU_DIR}/${font}.ttf)
    if(NOT EXISTS ${source})
      message(FATAL_ERROR "eggshade: ${source} is missing (run make deps: fonts-dejavu-core)")
    endif()
    # FFTM (FontForge's timestamps) is not subsettable and is dropped with a warning: dropped here.
    add_custom_command(
      OUTPUT ${dir}/${font}.ttf
      COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
      COMMAND /usr/bin/python3 -m fontTools.subset ${source} --unicodes-file=${EGGSHADE_PAGE_GLYPHS}
              --no-hinting --layout-features= --drop-tables+=FFTM --name-IDs=* --notdef-outline
              --output-file=${dir}/${font}.ttf
      DEPENDS ${source} ${EGGSHADE_PAGE_GLYPHS}
      COMMENT "The page's font subset ${font}.ttf"
      VERBATIM)
    list(APPEND outputs ${dir}/${font}.ttf)
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
  set(${outputs_var} ${outputs} PARENT_SCOPE)
endfunction()
