# Frames of a run. Three parts, so that neither the solver nor a run without frames pays for
# drawing or libpng:
#   hlpm_render         the renderer: colour model, disc rasteriser, overlay, layout, PNG
#   hlpm_render_module  libhlpm_render.so, the renderer as a module the CLI loads with dlopen
#   hlpm_frames         what the CLI links: the run-to-frames adapter, the module loader and the
#                       video assembly; no libpng
find_package(PNG REQUIRED)

# Files written whole or not at all: for the renderer's PNGs and the frame recorder's.
add_library(hlpm_atomic_file STATIC atomic_file.cpp)
target_include_directories(hlpm_atomic_file PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(hlpm_atomic_file PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hlpm_atomic_file PRIVATE hlpm_warnings)

add_library(hlpm_render STATIC
  colormap.cpp
  palette.cpp
  disc_raster.cpp
  overlay.cpp
  png_io.cpp
  frame_png.cpp
  layout.cpp
  frame_renderer.cpp
)
target_include_directories(hlpm_render PUBLIC ${PROJECT_SOURCE_DIR})
# Linked into the module, a shared object.
set_target_properties(hlpm_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
# hlpm_fp: no contraction into FMA, so a disc's pixels are the same whichever vector width the
# compiler picks for its loops.
target_link_libraries(hlpm_render PUBLIC PNG::PNG hlpm_atomic_file PRIVATE hlpm_warnings hlpm_fp)

add_library(hlpm_render_module MODULE module.cpp)
target_link_libraries(hlpm_render_module PRIVATE hlpm_render hlpm_warnings)
# Beside the hlpm executable, where the loader looks first.
set_target_properties(hlpm_render_module PROPERTIES
  OUTPUT_NAME hlpm_render
  PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(hlpm_frames STATIC
  module_loader.cpp
  frame_recorder.cpp
  video.cpp
)
target_include_directories(hlpm_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hlpm_frames PUBLIC hlpm_core PRIVATE hlpm_atomic_file ${CMAKE_DL_LIBS} hlpm_warnings)
# libhlpm_png.so: PNG reading and writing alone, for `hlpm compare`.
add_library(hlpm_png_module MODULE png_module.cpp)
target_link_libraries(hlpm_png_module PRIVATE hlpm_render hlpm_warnings)
set_target_properties(hlpm_png_module PROPERTIES
  OUTPUT_NAME hlpm_png
  PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# Building hlpm builds the modules it loads.
if(TARGET hlpm)
  add_dependencies(hlpm hlpm_render_module hlpm_png_module)
endif()
