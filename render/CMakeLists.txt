# Frames of a run. Three parts, so that neither the solver nor a run without frames pays for
# OpenGL:
#   hlpm_render         the renderer: OSMesa context, particle drawing, colour map, PNG (links GL)
#   hlpm_render_module  libhlpm_render.so, the renderer as a module the CLI loads with dlopen
#   hlpm_frames         what the CLI links: the run-to-frames adapter, the module loader and the
#                       video assembly; no GL, no libpng
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(hlpm_render STATIC
  colormap.cpp
  overlay.cpp
  png_io.cpp
  layout.cpp
  gl_context.cpp
  frame_renderer.cpp
)
target_include_directories(hlpm_render PUBLIC ${PROJECT_SOURCE_DIR})
# Linked into the module, a shared object.
set_target_properties(hlpm_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hlpm_render PUBLIC PkgConfig::OSMESA PNG::PNG PRIVATE hlpm_warnings)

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
target_link_libraries(hlpm_frames PUBLIC hlpm_core PRIVATE ${CMAKE_DL_LIBS} hlpm_warnings)
# libhlpm_png.so: PNG reading and writing alone, for `hlpm compare` (no GL).
add_library(hlpm_png_module MODULE png_module.cpp png_io.cpp)
target_include_directories(hlpm_png_module PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hlpm_png_module PRIVATE PNG::PNG hlpm_warnings)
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

# ms per frame: hlpm_render_bench [NX NY] [WxH] [frames] (scripts/bench_render.sh runs the report's cases)
if(HLPM_BENCH)
  add_executable(hlpm_render_bench bench_render.cpp)
  target_link_libraries(hlpm_render_bench PRIVATE hlpm_render hlpm_warnings)
endif()
