#include "toml_shield.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace rfem {
namespace {

// Stand-ins: Supplementary Private Use Area-A. Above U+FEFF, toml++ classifies them at once
// (not whitespace), and TOML takes them in strings and comments like any other character.
constexpr char32_t kFirstStandIn = 0xF0000, kLastStandIn = 0xFFFFD;

// The code point of a well-formed UTF-8 sequence at text[i], with its length; {0, 0} if the
// bytes there are not one (toml++ reports those itself).
std::pair<char32_t, size_t> decode(std::string_view text, size_t i) {
    const auto byte = [&](size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
    const unsigned lead = byte(i);
    size_t length = 0;
    char32_t c = 0;
    if ((lead & 0xE0) == 0xC0) length = 2, c = lead & 0x1F;
    else if ((lead & 0xF0) == 0xE0) length = 3, c = lead & 0x0F;
    else if ((lead & 0xF8) == 0xF0) length = 4, c = lead & 0x07;
    else return {0, 0};
    for (size_t k = 1; k < length; ++k) {
        const unsigned b = byte(i + k);
        if ((b & 0xC0) != 0x80) return {0, 0};
        c = (c << 6) | (b & 0x3F);
    }
    const char32_t shortest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < shortest[length] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return {0, 0};
    return {c, length};
}

std::string encode(char32_t c) {
    std::string out;
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
    return out;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Code points the text holds as stand-in candidates, literally or as \UXXXXXXXX escapes (which
// the parser turns into characters): a stand-in must be none of them.
std::set<char32_t> standInsInUse(std::string_view text) {
    std::set<char32_t> used;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 9 < text.size() && text[i + 1] == 'U') {
            char32_t c = 0;
            bool hex = true;
            for (size_t k = 2; k < 10 && hex; ++k) {
                const int d = hexDigit(text[i + k]);
                hex = d >= 0;
                c = (c << 4) | static_cast<char32_t>(d < 0 ? 0 : d);
            }
            if (hex && c >= kFirstStandIn && c <= kLastStandIn) used.insert(c);
        }
        const auto [c, length] = decode(text, i);
        if (length == 4 && c >= kFirstStandIn && c <= kLastStandIn) used.insert(c);
    }
    return used;
}

}  // namespace

bool tomlCannotClassify(char32_t c) {
    // toml++ 3.3's table: code points in [U+00A0, U+FEFF] in blocks of 0x3FA from U+00A0; blocks
    // whose bit is set in its mask are "not whitespace", U+00A0, U+3000 and U+FEFF are, blocks
    // 5 and 7 have cases; the rest (blocks 0, 11, 12, 63) fall to the unreachable default
    if (c < 0xA0 || c > 0xFEFF || c == 0xA0 || c == 0x3000 || c == 0xFEFF) return false;
    const auto block = static_cast<unsigned>((c - 0xA0) / 0x3FA);
    constexpr unsigned long long kNotWhitespaceBlocks = 0x7FFFFFFFFFFFF75Eull;
    if ((kNotWhitespaceBlocks >> block) & 1u) return false;
    return block != 5 && block != 7;
}

TomlShield::TomlShield(std::string_view text) {
    bool any = false;
    for (size_t i = 0; i < text.size() && !any; ++i) any = static_cast<unsigned char>(text[i]) >= 0xC2;
    if (!any) {  // no code point at or above U+00A0: nothing to replace (the usual case)
        text_ = std::string(text);
        return;
    }
    const std::set<char32_t> used = standInsInUse(text);
    std::map<char32_t, std::string> standInOf;  // original → stand-in UTF-8
    char32_t next = kFirstStandIn;
    text_.reserve(text.size() + 16);
    for (size_t i = 0; i < text.size();) {
        const auto [c, length] = decode(text, i);
        if (length == 0 || !tomlCannotClassify(c)) {
            const size_t n = length == 0 ? 1 : length;
            text_.append(text.substr(i, n));
            i += n;
            continue;
        }
        auto it = standInOf.find(c);
        if (it == standInOf.end()) {
            while (used.count(next)) ++next;  // 65 534 candidates for at most 3019 originals
            it = standInOf.emplace(c, encode(next++)).first;
            standIns_.emplace_back(it->second, std::string(text.substr(i, length)));
        }
        text_ += it->second;
        i += length;
    }
}

std::string TomlShield::restore(std::string_view s) const {
    std::string out(s);
    if (standIns_.empty()) return out;
    for (const auto& [standIn, original] : standIns_) {
        for (size_t at = out.find(standIn); at != std::string::npos; at = out.find(standIn, at + original.size()))
            out.replace(at, standIn.size(), original);
    }
    return out;
}

}  // namespace rfem
