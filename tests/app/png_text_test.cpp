// PNG text chunks (render/png_text.hpp): what withPngText writes is a valid PNG (stb decodes the
// same pixels), each chunk's CRC agrees with zlib's crc32 (an independent implementation), and
// readPngText gives the texts back; a corrupted chunk is refused.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <string>

#include "render/png_image.hpp"
#include "render/png_text.hpp"

namespace {

using rfem::render::PngText;

rfem::render::RgbaImage smallImage() {
    rfem::render::RgbaImage image;
    image.width = 5, image.height = 3;
    for (int k = 0; k < 5 * 3 * 4; ++k) image.pixels.push_back(static_cast<std::uint8_t>(17 * k));
    return image;
}

std::uint32_t u32(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
    return v;
}

struct Chunk {
    std::string type, data;
    std::uint32_t crc = 0;
};

// The chunks of a PNG file, parsed here without png_text.cpp.
std::vector<Chunk> chunksOf(const std::string& png) {
    std::vector<Chunk> out;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::uint32_t length = u32(png, at);
        out.push_back({png.substr(at + 4, 4), png.substr(at + 8, length), u32(png, at + 8 + length)});
        at += 12 + length;
    }
    return out;
}

TEST(PngText, ChunksAreValidAndReadBack) {
    const std::string plain = rfem::render::encodePng(smallImage());
    const PngText text = {{"Software", "rfem 0.1.0"},
                          {"rfem:settings", "beam.n = 12\nsolver.method = \"gauss6\""},
                          {"Title", "WII \xe2\x80\x94 spin-up"}};  // UTF-8: an iTXt chunk
    const std::string png = rfem::render::withPngText(plain, text);

    const std::vector<Chunk> chunks = chunksOf(png);
    ASSERT_GE(chunks.size(), 6u);
    EXPECT_EQ(chunks[0].type, "IHDR");  // IHDR stays first, the text follows it
    EXPECT_EQ(chunks[1].type, "tEXt");
    EXPECT_EQ(chunks[2].type, "tEXt");
    EXPECT_EQ(chunks[3].type, "iTXt");
    EXPECT_EQ(chunks.back().type, "IEND");
    for (const Chunk& c : chunks) {
        const std::string body = c.type + c.data;
        EXPECT_EQ(c.crc, crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))) << c.type;
        EXPECT_EQ(rfem::render::pngCrc32(body), c.crc) << c.type;
    }
    EXPECT_EQ(chunks[1].data, std::string("Software\0rfem 0.1.0", 19));
    EXPECT_EQ(chunks[3].data, std::string("Title\0\0\0\0\0WII \xe2\x80\x94 spin-up", 5 + 5 + 15));

    EXPECT_EQ(rfem::render::readPngText(png), text);
    EXPECT_TRUE(rfem::render::readPngText(plain).empty());
    const rfem::render::RgbaImage decoded = rfem::render::decodePng(png);  // still a PNG to stb
    EXPECT_EQ(decoded.pixels, smallImage().pixels);
}

TEST(PngText, BadInputIsRefused) {
    const std::string plain = rfem::render::encodePng(smallImage());
    EXPECT_THROW(rfem::render::withPngText(plain, {{"", "x"}}), std::invalid_argument);
    EXPECT_THROW(rfem::render::withPngText(plain, {{" lead", "x"}}), std::invalid_argument);
    EXPECT_THROW(rfem::render::withPngText(plain, {{std::string(80, 'k'), "x"}}), std::invalid_argument);
    EXPECT_THROW(rfem::render::withPngText("not a png", {{"k", "x"}}), std::runtime_error);
    std::string png = rfem::render::withPngText(plain, {{"Software", "rfem"}});
    png[8 + 25 + 8 + 3] ^= 1;  // a byte of the tEXt data: its CRC no longer matches
    EXPECT_THROW(rfem::render::readPngText(png), std::runtime_error);
    EXPECT_THROW(rfem::render::readPngText(png.substr(0, 40)), std::runtime_error);
}

}  // namespace
