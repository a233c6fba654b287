# 3D rendering, shared by the viewer and the headless snapshots:
#   rfem_gl              glad2 OpenGL 3.3 core loader, generated into the build tree (never committed)
#   rfem_draw            draw lists, camera maths, the manipulator's draw list (pure, no GL)
#   rfem_renderer        draws a DrawList with a Camera into the current GL context
#   rfem_imgui_opengl3   Dear ImGui's OpenGL3 backend compiled against rfem_gl
#   rfem_headless        OSMesa offscreen context and PNG output (no X, no GLFW)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET GLOBAL imgui)
rfem_require_package(IMGUI libimgui-dev)

# --- rfem_draw: no GL
add_library(rfem_draw STATIC assets.cpp camera.cpp camera_framing.cpp camera_frames.cpp link_fields.cpp manipulator_draw_list.cpp)
target_include_directories(rfem_draw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rfem_draw PUBLIC rfem_solver Eigen3::Eigen PRIVATE rfem_warnings)

if(NOT RFEM_BUILD_GRAPHICS)
  return()  # the GL libraries below only for rfem-graphics and its tests
endif()

pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
rfem_require_package(OSMESA libosmesa6-dev)
find_program(RFEM_GLAD glad)
if(NOT RFEM_GLAD)
  message(FATAL_ERROR "rfem needs the glad2 generator: install the Debian package 'python3-glad'")
endif()

# --- rfem_gl: generated at build time from the Khronos XML shipped with glad (--reproducible)
set(_glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${_glad_dir}/src/gl.c ${_glad_dir}/include/glad/gl.h
  COMMAND ${RFEM_GLAD} --api gl:core=3.3 --out-path ${_glad_dir} --reproducible --quiet c
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
add_library(rfem_gl STATIC ${_glad_dir}/src/gl.c gl_loader.cpp)
target_include_directories(rfem_gl PUBLIC ${_glad_dir}/include ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rfem_gl PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(rfem_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- shaders: shaders/*.vert|*.frag baked into the binary at build time, so that the
#     executable never looks for them in the current directory
set(_shader_files
  ${PROJECT_SOURCE_DIR}/shaders/box.vert ${PROJECT_SOURCE_DIR}/shaders/box.frag
  ${PROJECT_SOURCE_DIR}/shaders/line.vert ${PROJECT_SOURCE_DIR}/shaders/line.frag)
set(_shader_cpp ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${_shader_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_shader_cpp} "-DINPUTS=${_shader_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${_shader_files} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(rfem_renderer STATIC renderer.cpp gl_program.cpp ${_shader_cpp})
target_include_directories(rfem_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rfem_renderer PUBLIC rfem_draw rfem_gl PRIVATE rfem_warnings)

# --- Dear ImGui's OpenGL3 backend on glad (its own loader dlopens libGL, which OSMesa lacks).
#     Third-party code: compiled without our warning flags.
add_library(rfem_imgui_opengl3 STATIC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
target_compile_definitions(rfem_imgui_opengl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(rfem_imgui_opengl3 PRIVATE -include glad/gl.h)
target_include_directories(rfem_imgui_opengl3 PUBLIC /usr/include/imgui/backends)
target_link_libraries(rfem_imgui_opengl3 PUBLIC PkgConfig::IMGUI rfem_gl)

# --- rfem_headless: OSMesa, offscreen
add_library(rfem_headless STATIC headless_context.cpp png_image.cpp png_text.cpp)
target_include_directories(rfem_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rfem_headless PUBLIC rfem_gl PRIVATE PkgConfig::OSMESA stb rfem_warnings)
