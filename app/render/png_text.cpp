#include "render/png_text.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>

namespace rfem::render {
namespace {

const std::string kSignature = "\x89PNG\r\n\x1a\n";

std::uint32_t readU32(const std::string& s, std::size_t at) {
    return (std::uint32_t{static_cast<unsigned char>(s[at])} << 24) | (std::uint32_t{static_cast<unsigned char>(s[at + 1])} << 16) |
           (std::uint32_t{static_cast<unsigned char>(s[at + 2])} << 8) | std::uint32_t{static_cast<unsigned char>(s[at + 3])};
}

void appendU32(std::string& s, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xff));
}

std::string chunk(const std::string& type, const std::string& data) {
    std::string out;
    appendU32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = type + data;
    out += body;
    appendU32(out, static_cast<std::uint32_t>(pngCrc32(body)));
    return out;
}

void checkKeyword(const std::string& k) {
    bool ok = !k.empty() && k.size() <= 79 && k.front() != ' ' && k.back() != ' ' && k.find("  ") == std::string::npos;
    for (char c : k) {
        const auto u = static_cast<unsigned char>(c);
        ok = ok && ((u >= 32 && u <= 126) || u >= 161);
    }
    if (!ok) throw std::invalid_argument("not a PNG text keyword: '" + k + "'");
}

bool ascii(const std::string& s) {
    for (char c : s)
        if (static_cast<unsigned char>(c) >= 128) return false;
    return true;
}

}  // namespace

unsigned long pngCrc32(const std::string& bytes) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xffffffffu;
    for (char b : bytes) c = table[(c ^ static_cast<unsigned char>(b)) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

std::string withPngText(const std::string& png, const PngText& text) {
    // signature (8), IHDR: length (4), type (4), 13 bytes, CRC (4)
    constexpr std::size_t kAfterIhdr = 8 + 4 + 4 + 13 + 4;
    if (png.size() < kAfterIhdr || png.compare(0, 8, kSignature) != 0 || png.compare(12, 4, "IHDR") != 0)
        throw std::runtime_error("not a PNG file with an IHDR chunk first");
    std::string chunks;
    for (const auto& [keyword, value] : text) {
        checkKeyword(keyword);
        if (ascii(value)) chunks += chunk("tEXt", keyword + '\0' + value);
        else  // keyword, compression flag and method 0, empty language and translated keyword
            chunks += chunk("iTXt", keyword + std::string("\0\0\0\0\0", 5) + value);
    }
    return png.substr(0, kAfterIhdr) + chunks + png.substr(kAfterIhdr);
}

PngText readPngText(const std::string& png) {
    if (png.size() < 8 || png.compare(0, 8, kSignature) != 0) throw std::runtime_error("not a PNG file");
    PngText out;
    std::size_t at = 8;
    while (at < png.size()) {
        if (png.size() - at < 12) throw std::runtime_error("truncated PNG chunk");
        const std::uint32_t length = readU32(png, at);
        if (png.size() - at - 12 < length) throw std::runtime_error("truncated PNG chunk");
        const std::string type = png.substr(at + 4, 4);
        const std::string body = png.substr(at + 4, 4 + std::size_t{length});
        if (readU32(png, at + 8 + length) != pngCrc32(body)) throw std::runtime_error("bad CRC in PNG chunk " + type);
        const std::string data = body.substr(4);
        const std::size_t zero = data.find('\0');
        if (type == "tEXt" && zero != std::string::npos) {
            out.emplace_back(data.substr(0, zero), data.substr(zero + 1));
        } else if (type == "iTXt" && zero != std::string::npos && zero + 2 < data.size() && data[zero + 1] == '\0') {
            // skip the language tag and the translated keyword, each ended by a zero
            const std::size_t language = data.find('\0', zero + 3);
            const std::size_t translated = language == std::string::npos ? language : data.find('\0', language + 1);
            if (translated != std::string::npos) out.emplace_back(data.substr(0, zero), data.substr(translated + 1));
        }
        if (type == "IEND") break;
        at += 12 + std::size_t{length};
    }
    return out;
}

}  // namespace rfem::render
