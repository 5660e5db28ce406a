# render/: draw lists (plain C++), images (libjpeg-turbo, libpng, stb_image) and the OpenGL 3.3
# renderer; no Qt.
# glissade_offscreen adds the OSMesa context for the headless commands.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(meshoptimizer REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
add_library(glissade_render camera.cpp draw_list.cpp gizmo.cpp gl_renderer.cpp image.cpp
  image_codecs.cpp mesh_batch.cpp picking.cpp planar_simplify.cpp png_file.cpp scene_draw.cpp)
target_include_directories(glissade_render PUBLIC ${GLISSADE_SOURCE_DIR})
# Its Impl holds types of its own anonymous namespace: included in a unity file, GCC would take
# it for a header's class (-Wsubobject-linkage).
set_source_files_properties(gl_renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(glissade_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(glissade_render PUBLIC glissade_walk Eigen3::Eigen PRIVATE PNG::PNG JPEG::JPEG
  meshoptimizer::meshoptimizer glissade_warnings)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(glissade_offscreen osmesa_context.cpp offscreen_view.cpp video_writer.cpp)
target_link_libraries(glissade_offscreen PUBLIC glissade_render PRIVATE PkgConfig::OSMESA
  glissade_warnings)
