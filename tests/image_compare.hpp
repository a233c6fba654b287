// Comparing rendered images with golden ones under a tolerance, with a diff image to look at.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>

#include "render/png_image.hpp"

namespace rfem::test {

struct ImageDifference {
    bool sameSize = false;
    double differingFraction = 1.0;  ///< Share of pixels whose largest channel difference > threshold.
    int largest = 255;               ///< Largest channel difference anywhere.
    render::RgbaImage diff;          ///< Red where pixels differ, dimmed actual elsewhere.
};

inline ImageDifference compareImages(const render::RgbaImage& actual, const render::RgbaImage& expected, int threshold) {
    ImageDifference d;
    d.sameSize = actual.width == expected.width && actual.height == expected.height;
    if (!d.sameSize) return d;
    d.diff = actual;
    d.largest = 0;
    long differing = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            int worst = 0;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(actual.at(x, y)[c] - expected.at(x, y)[c]));
            d.largest = std::max(d.largest, worst);
            std::uint8_t* out = d.diff.at(x, y);
            if (worst > threshold) {
                ++differing;
                out[0] = 255, out[1] = 0, out[2] = 0;
            } else {
                for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(out[c] / 3);
            }
            out[3] = 255;
        }
    d.differingFraction = static_cast<double>(differing) / (static_cast<double>(actual.width) * actual.height);
    return d;
}

/// Exit status of a shell command.
inline int runCommand(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace rfem::test
