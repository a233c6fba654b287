// An RGBA8 image in memory and its PNG encoding (stb_image_write / stb_image from libstb).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rfem::render {

/// 8-bit RGBA pixels, row 0 at the top (as in PNG files).
struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;  ///< width·height·4 bytes.

    const std::uint8_t* at(int x, int y) const { return &pixels[4 * (static_cast<size_t>(y) * width + x)]; }
    std::uint8_t* at(int x, int y) { return &pixels[4 * (static_cast<size_t>(y) * width + x)]; }
};

/// PNG file contents of `image`. Throws std::runtime_error if encoding fails.
std::string encodePng(const RgbaImage& image);

/// Decodes PNG file contents (any channel count, converted to RGBA). Throws std::runtime_error.
RgbaImage decodePng(const std::string& bytes);

/// Reads and decodes a PNG file. Throws std::runtime_error naming the path.
RgbaImage readPngFile(const std::string& path);

}  // namespace rfem::render
