#include "render/headless_context.hpp"

#include <glad/gl.h>
// glad's header stops <GL/gl.h> (which osmesa.h includes), and with it the two macros
// osmesa.h declares its functions with.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_loader.hpp"

namespace rfem::render {

struct HeadlessContext::State {
    int width = 0, height = 0, samples = 0;
    OSMesaContext context = nullptr;
    std::vector<std::uint8_t> osmesaBuffer;  // OSMesa's own framebuffer; we draw into FBOs
    GLuint resolveFbo = 0, resolveColor = 0, resolveDepth = 0;
    GLuint msaaFbo = 0, msaaColor = 0, msaaDepth = 0;

    GLuint drawFbo() const { return msaaFbo ? msaaFbo : resolveFbo; }
};

namespace {

void createTarget(int width, int height, int samples, GLuint& fbo, GLuint& color, GLuint& depth) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("offscreen framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
                                 " with " + std::to_string(samples) + " samples is not supported");
}

}  // namespace

HeadlessContext::HeadlessContext(int width, int height, int samples) : state_(std::make_unique<State>()) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                 " is outside 1..16384");
    State& s = *state_;
    s.width = width;
    s.height = height;
    const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA,         OSMESA_DEPTH_BITS, 24,
                              OSMESA_PROFILE,      OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,          0};
    s.context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!s.context) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
    s.osmesaBuffer.resize(static_cast<size_t>(width) * height * 4);
    if (!OSMesaMakeCurrent(s.context, s.osmesaBuffer.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(s.context);
        throw std::runtime_error("OSMesa cannot make its context current");
    }
    try {
        loadGl(reinterpret_cast<GlProcLoader>(OSMesaGetProcAddress));
        GLint maxSamples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        s.samples = std::clamp(samples, 0, static_cast<int>(maxSamples));
        createTarget(width, height, 0, s.resolveFbo, s.resolveColor, s.resolveDepth);
        if (s.samples > 0) createTarget(width, height, s.samples, s.msaaFbo, s.msaaColor, s.msaaDepth);
    } catch (...) {
        OSMesaDestroyContext(s.context);
        throw;
    }
    bindRenderTarget();
}

HeadlessContext::~HeadlessContext() {
    State& s = *state_;
    const GLuint fbos[] = {s.resolveFbo, s.msaaFbo};
    const GLuint renderbuffers[] = {s.resolveColor, s.resolveDepth, s.msaaColor, s.msaaDepth};
    glDeleteFramebuffers(2, fbos);
    glDeleteRenderbuffers(4, renderbuffers);
    OSMesaDestroyContext(s.context);
}

int HeadlessContext::width() const { return state_->width; }
int HeadlessContext::height() const { return state_->height; }

void HeadlessContext::bindRenderTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, state_->drawFbo());
    glViewport(0, 0, state_->width, state_->height);
}

RgbaImage HeadlessContext::readImage() {
    State& s = *state_;
    if (s.msaaFbo) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s.msaaFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolveFbo);
        glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.resolveFbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    RgbaImage image;
    image.width = s.width;
    image.height = s.height;
    image.pixels.resize(static_cast<size_t>(s.width) * s.height * 4);
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    const GLenum error = glGetError();
    bindRenderTarget();
    if (error != GL_NO_ERROR) throw std::runtime_error("reading the rendered image failed (GL error " +
                                                       std::to_string(error) + ")");
    // GL rows run bottom-up, PNG rows top-down
    const size_t rowBytes = static_cast<size_t>(s.width) * 4;
    for (int y = 0; y < s.height / 2; ++y)
        std::swap_ranges(image.pixels.begin() + y * rowBytes, image.pixels.begin() + (y + 1) * rowBytes,
                         image.pixels.begin() + (s.height - 1 - y) * rowBytes);
    return image;
}

}  // namespace rfem::render
