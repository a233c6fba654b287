// Text chunks in PNG files (stb_image_write writes none): the provenance of every image the
// tools write (studies/provenance.hpp), put after IHDR and read back.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rfem::render {

/// (keyword, text) pairs. Keywords: 1–79 printable Latin-1 characters, no leading, trailing or
/// double spaces (PNG 1.2, 11.3.4); texts: UTF-8.
using PngText = std::vector<std::pair<std::string, std::string>>;

/// `png` (a complete PNG file) with one chunk per entry inserted after IHDR: tEXt when the text
/// is 7-bit ASCII, else iTXt (uncompressed UTF-8). Throws std::invalid_argument for a bad
/// keyword, std::runtime_error when `png` does not start with a signature and IHDR.
std::string withPngText(const std::string& png, const PngText& text);

/// The tEXt and uncompressed iTXt chunks of a PNG file, in file order. Throws
/// std::runtime_error for a truncated file or a chunk whose CRC is wrong.
PngText readPngText(const std::string& png);

/// CRC-32 as PNG computes it (ISO 3309, polynomial 0xEDB88320, over type and data).
unsigned long pngCrc32(const std::string& bytes);

}  // namespace rfem::render
