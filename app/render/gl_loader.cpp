#include "render/gl_loader.hpp"

#include <glad/gl.h>

#include <stdexcept>

namespace rfem::render {

void loadGl(GlProcLoader getProcAddress) {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(getProcAddress));
    if (version == 0) throw std::runtime_error("cannot load OpenGL: no current context or no GL library");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 3 || (major == 3 && minor < 3))
        throw std::runtime_error("OpenGL 3.3 core is needed, the context offers " + std::to_string(major) + "." +
                                 std::to_string(minor));
}

std::string glDescription() {
    const auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace rfem::render
