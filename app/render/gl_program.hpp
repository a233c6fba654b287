// A linked GLSL program, owned (RAII). Needs a current context with GL loaded.
#pragma once

#include <glad/gl.h>

#include <string>

namespace rfem::render {

class GlProgram {
public:
    /// Compiles and links; throws std::runtime_error with the GLSL log, naming the files.
    GlProgram(const std::string& vertexName, const std::string& vertexSource, const std::string& fragmentName,
              const std::string& fragmentSource);
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    GLuint id() const { return id_; }
    GLint uniform(const char* name) const;  ///< Location, −1 if unused.

private:
    GLuint id_ = 0;
};

}  // namespace rfem::render
