#include "render/png_image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rfem::render {

std::string encodePng(const RgbaImage& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<size_t>(image.width) * image.height * 4)
        throw std::runtime_error("cannot encode an empty or inconsistent image as PNG");
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
    };
    if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.pixels.data(),
                               image.width * 4) == 0)
        throw std::runtime_error("PNG encoding failed");
    return bytes;
}

RgbaImage decodePng(const std::string& bytes) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                          static_cast<int>(bytes.size()), &width, &height, &channels, 4);
    if (!data) throw std::runtime_error(std::string("not a PNG image: ") + stbi_failure_reason());
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels.assign(data, data + static_cast<size_t>(width) * height * 4);
    stbi_image_free(data);
    return image;
}

RgbaImage readPngFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream contents;
    contents << in.rdbuf();
    try {
        return decodePng(contents.str());
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace rfem::render
