#include "render/assets.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rfem::render {
namespace {

bool isDirectory(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string executableDirectory() {
    char buffer[4096];
    const ssize_t length = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
    if (length <= 0) return ".";
    std::string path(buffer, static_cast<size_t>(length));
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
}

ColorMap& colorMapInUse() {
    // the same stops as assets/colormap.csv, for what runs without the file (GL-free tests)
    static ColorMap map{{{0.00f, 0.27f, 0.51f, 0.95f},
                         {0.25f, 0.25f, 0.80f, 0.85f},
                         {0.50f, 0.70f, 0.88f, 0.35f},
                         {0.75f, 0.98f, 0.65f, 0.20f},
                         {1.00f, 0.92f, 0.25f, 0.20f}}};
    return map;
}

}  // namespace

std::string assetsDirectory() {
    if (const char* chosen = std::getenv("RFEM_ASSETS"); chosen && *chosen) {
        if (!isDirectory(chosen)) throw std::runtime_error(std::string("RFEM_ASSETS names no folder: ") + chosen);
        return chosen;
    }
    const std::string beside = executableDirectory() + "/../share/rfem/assets";
    if (!isDirectory(beside))
        throw std::runtime_error("the assets folder is missing: looked for " + beside +
                                 " (it is installed beside the binaries as share/rfem/assets; or set RFEM_ASSETS)");
    return beside;
}

void ColorMap::colorAt(double s, float rgb[3]) const {
    s = std::clamp(std::isfinite(s) ? s : 0.5, 0.0, 1.0);
    size_t k = 1;
    while (k + 1 < stops.size() && stops[k][0] < s) ++k;
    const auto& a = stops[k - 1];
    const auto& b = stops[k];
    const float f = b[0] > a[0] ? static_cast<float>((s - a[0]) / (b[0] - a[0])) : 0.0f;
    for (int c = 0; c < 3; ++c) rgb[c] = (1.0f - f) * a[c + 1] + f * b[c + 1];
}

ColorMap loadColorMap(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read the colour map " + path + " (the assets folder is incomplete)");
    ColorMap map;
    std::string line;
    int number = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            header = true;
            continue;
        }
        std::array<float, 4> stop{};
        std::stringstream row(line);
        std::string item;
        int column = 0;
        for (; column < 4 && std::getline(row, item, ','); ++column) {
            size_t used = 0;
            try {
                stop[static_cast<size_t>(column)] = std::stof(item, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || !(stop[static_cast<size_t>(column)] >= 0.0f && stop[static_cast<size_t>(column)] <= 1.0f))
                throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + item +
                                         "' is not a number in [0, 1]");
        }
        if (column != 4) throw std::runtime_error(path + ":" + std::to_string(number) + ": expected position,red,green,blue");
        if (!map.stops.empty() && !(stop[0] > map.stops.back()[0]))
            throw std::runtime_error(path + ":" + std::to_string(number) + ": positions must increase");
        map.stops.push_back(stop);
    }
    if (map.stops.size() < 2 || map.stops.front()[0] != 0.0f || map.stops.back()[0] != 1.0f)
        throw std::runtime_error(path + ": needs at least two stops, from position 0 to 1");
    return map;
}

const ColorMap& activeColorMap() { return colorMapInUse(); }
void useColorMap(const ColorMap& map) { colorMapInUse() = map; }

void loadAssetsColorMap() { useColorMap(loadColorMap(assetsDirectory() + "/colormap.csv")); }

}  // namespace rfem::render
