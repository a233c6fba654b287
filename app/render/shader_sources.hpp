// The GLSL sources of shaders/, embedded at build time (cmake/embed_shaders.cmake).
#pragma once

#include <string>

namespace rfem::render {

/// Source of the shader file `name` (e.g. "box.vert"). Throws std::runtime_error if unknown.
const std::string& shaderSource(const std::string& name);

}  // namespace rfem::render
