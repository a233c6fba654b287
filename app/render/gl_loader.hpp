// The OpenGL loader of rfem (glad2, GL 3.3 core, generated at build time into the build tree).
// GL code includes <glad/gl.h> and links rfem_gl; once per context, after making it current:
//   rfem::render::loadGl(glfwGetProcAddress);   // GLFWglproc (*)(const char*) is GlProcLoader
// (or OSMesaGetProcAddress headless). No other GL header may be included before glad's.
#pragma once

#include <string>

namespace rfem::render {

using GlProcLoader = void (*(*)(const char* name))();

/// Loads the GL 3.3 core entry points through `getProcAddress`. Throws std::runtime_error
/// if the context is not at least OpenGL 3.3.
void loadGl(GlProcLoader getProcAddress);

/// "3.3 (Core Profile) Mesa 22.3.6, llvmpipe (...)": for diagnostics. Needs a loaded context.
std::string glDescription();

}  // namespace rfem::render
