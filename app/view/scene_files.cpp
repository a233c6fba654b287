#include "view/scene_files.hpp"

#include <glad/gl.h>

#include <cstring>

#include "rfem/studies/atomic_file.hpp"
#include "render/png_image.hpp"

namespace rfem::view {

void writeSceneFile(const std::string& path, const Scene& scene) {
    studies::writeFileAtomically(path, sceneToToml(scene));
}

RunResult toRunResult(const ResultsView& results) {
    RunResult out;
    out.method = results.scene.solver.method;
    out.stats = results.stats;
    out.status = results.phase == RunPhase::Finished ? results.status : RunStatus::Cancelled;
    out.message = results.phase == RunPhase::Finished ? results.message : "the solver is still running";
    if (results.phase == RunPhase::Finished && results.status == RunStatus::Ok) out.message.clear();
    out.samples.reserve(results.samples.size());
    for (const SharedSample& s : results.samples) {
        Sample sample;
        sample.t = s->t;
        sample.tip = s->tip;
        sample.energy = s->energy;
        out.samples.push_back(std::move(sample));
    }
    return out;
}

studies::Provenance viewerProvenance(const std::string& scenePath, const ResultsView& results) {
    return studies::provenanceOf(scenePath, {}, results.scene);
}

void writeFramebufferPng(const std::string& path, int width, int height, const render::PngText& text) {
    if (width <= 0 || height <= 0) throw std::runtime_error("cannot capture an empty window to " + path);
    render::RgbaImage image;
    image.width = width, image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
    std::vector<std::uint8_t> glRows(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);  // the frame just drawn, before the swap
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, glRows.data());
    // GL's row 0 is the bottom one, PNG's the top one
    const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(&image.pixels[static_cast<std::size_t>(y) * rowBytes],
                    &glRows[static_cast<std::size_t>(height - 1 - y) * rowBytes], rowBytes);
    for (std::size_t k = 3; k < image.pixels.size(); k += 4) image.pixels[k] = 255;  // opaque window
    studies::writeFileAtomically(path, render::withPngText(render::encodePng(image), text));
}

}  // namespace rfem::view
