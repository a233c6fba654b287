// libFuzzer target of the scene loader: parseScene on arbitrary bytes.
//
// Bad input must be refused with a SceneError; anything else is a bug: a crash or a sanitizer
// report, any other exception (it escapes and aborts), or an accepted scene that the writer
// cannot round-trip (sceneToToml promises text that parseScene reads back identically).
//
// Lines "#set key=value" of the input are also applied as --set overrides (to the parser they
// are comments), so the same inputs reach the override code.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "rfem/scene.hpp"

namespace {

std::vector<std::string> overridesIn(const std::string& text) {
    std::vector<std::string> overrides;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line) && overrides.size() < 8)
        if (line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
    return overrides;
}

[[noreturn]] void bug(const char* what, const std::string& detail) {
    std::fprintf(stderr, "scene_loader_fuzz: %s\n%s\n", what, detail.c_str());
    std::abort();
}

// A refusal must point into the input: a line the text has (0 for errors without a line).
void checkRefusal(const rfem::SceneError& e, const std::string& text) {
    long lines = 1;
    for (char c : text) lines += c == '\n';
    if (e.line() < 0 || e.line() > lines) bug("SceneError names a line outside the input", e.what());
    if (std::string(e.what()).empty()) bug("SceneError without a message", "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    rfem::Scene scene;
    try {
        scene = rfem::parseScene(text, "fuzz.toml", overridesIn(text));
    } catch (const rfem::SceneError& e) {
        checkRefusal(e, text);
        return 0;
    }
    const std::string written = rfem::sceneToToml(scene);
    rfem::Scene again;
    try {
        again = rfem::parseScene(written, "written.toml");
    } catch (const rfem::SceneError& e) {
        bug("an accepted scene, written by sceneToToml, is refused", std::string(e.what()) + "\n" + written);
    }
    if (rfem::sceneToToml(again) != written) bug("sceneToToml does not round-trip", written);
    return 0;
}
