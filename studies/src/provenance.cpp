#include "rfem/studies/provenance.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "rfem/studies/sha256.hpp"
#include "text_trim.hpp"

#ifndef RFEM_VERSION
#error "RFEM_VERSION must be defined (studies/CMakeLists.txt)"
#endif

namespace rfem::studies {
namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
    return out;
}

}  // namespace

std::string programVersion() { return std::string("rfem ") + RFEM_VERSION; }

std::string normalizedOverride(const std::string& assignment) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos) return trimmed(assignment);
    return trimmed(assignment.substr(0, eq)) + " = " + trimmed(assignment.substr(eq + 1));
}

std::vector<std::string> flattenedSettings(const Scene& scene) {
    // sceneToToml writes one `key = value` per line under [table] and [[array.of.tables]]
    // headers; the dotted path of a header is indexed where a prefix is an array of tables
    std::vector<std::string> settings;
    std::map<std::string, int> arrayIndex;  // array-of-tables name → its current element
    std::string prefix;
    std::istringstream in(sceneToToml(scene));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '[') {
            const bool array = line.rfind("[[", 0) == 0;
            const std::string name = line.substr(array ? 2 : 1, line.size() - (array ? 4 : 2));
            if (array) ++arrayIndex.emplace(name, -1).first->second;
            prefix.clear();
            std::string path;
            std::istringstream parts(name);
            std::string part;
            while (std::getline(parts, part, '.')) {
                path += (path.empty() ? "" : ".") + part;
                prefix += (prefix.empty() ? "" : ".") + part;
                if (const auto it = arrayIndex.find(path); it != arrayIndex.end())
                    prefix += "[" + std::to_string(it->second) + "]";
            }
            continue;
        }
        const size_t eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        settings.push_back((prefix.empty() ? "" : prefix + ".") + line.substr(0, eq) + line.substr(eq));
    }
    return settings;
}

Provenance provenanceOf(const std::string& scenePath, const std::vector<std::string>& overrides,
                        const Scene& effective) {
    Provenance p;
    p.program = programVersion();
    p.scenePath = scenePath;
    if (!scenePath.empty()) {
        std::ifstream in(scenePath, std::ios::binary);
        if (in) {
            std::ostringstream text;
            text << in.rdbuf();
            p.sceneSha256 = sha256Hex(text.str());
        }
    }
    for (const std::string& o : overrides) p.overrides.push_back(normalizedOverride(o));
    p.settings = flattenedSettings(effective);
    return p;
}

std::string csvComments(const Provenance& p) {
    std::string out = "# " + oneLine(p.program) + "\n";
    out += "# scene: " + (p.scenePath.empty() ? std::string("(made in memory, no file)") : oneLine(p.scenePath)) + "\n";
    out += "# scene sha256: " + (p.sceneSha256.empty() ? std::string("(no file read)") : p.sceneSha256) + "\n";
    out += "# overrides: " + (p.overrides.empty() ? std::string("none") : oneLine(joined(p.overrides, "; "))) + "\n";
    for (const std::string& s : p.settings) out += "# setting: " + oneLine(s) + "\n";
    return out;
}

std::vector<std::pair<std::string, std::string>> pngText(const Provenance& p) {
    return {{"Software", p.program},
            {"rfem:scene", p.scenePath},
            {"rfem:scene-sha256", p.sceneSha256},
            {"rfem:overrides", joined(p.overrides, "\n")},
            {"rfem:settings", joined(p.settings, "\n")}};
}

std::string caption(const Provenance& p) {
    std::string out = p.program;
    // ASCII: the charts' font has no other glyphs
    // the file's name: the caption must fit under a chart (the text chunks hold the whole path)
    if (!p.scenePath.empty()) out += " | " + p.scenePath.substr(p.scenePath.find_last_of('/') + 1);
    if (!p.sceneSha256.empty()) out += " (sha256 " + p.sceneSha256.substr(0, 12) + ")";
    out += " | " + (p.overrides.empty() ? std::string("no overrides") : joined(p.overrides, ", "));
    return out;
}

}  // namespace rfem::studies
