#include "toml_guard.hpp"

#include <cstdio>

namespace rfem {
namespace {

// The code point of the UTF-8 sequence at text[i] (a lead byte ≥ 0x80), or 0xFFFD if malformed.
char32_t codePointAt(std::string_view text, size_t i) {
    const auto byte = [&](size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
    const unsigned lead = byte(i);
    int extra = 0;
    char32_t c = 0;
    if ((lead & 0xE0) == 0xC0) extra = 1, c = lead & 0x1F;
    else if ((lead & 0xF0) == 0xE0) extra = 2, c = lead & 0x0F;
    else if ((lead & 0xF8) == 0xF0) extra = 3, c = lead & 0x07;
    else return 0xFFFD;
    for (int k = 1; k <= extra; ++k) {
        const unsigned b = byte(i + static_cast<size_t>(k));
        if ((b & 0xC0) != 0x80) return 0xFFFD;
        c = (c << 6) | (b & 0x3F);
    }
    return c;
}

class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    std::optional<TomlGuardFinding> run() {
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == '#') {
                skipComment();
            } else if (c == '"' || c == '\'') {
                if (const auto f = skipString(c)) return f;
            } else if (static_cast<unsigned char>(c) >= 0x80) {
                return finding("outside a string or comment (TOML allows non-ASCII characters only there)");
            } else {
                advance();
            }
        }
        return std::nullopt;
    }

private:
    bool at(std::string_view s) const { return text_.substr(i_, s.size()) == s; }
    bool atNonAscii() const { return i_ < text_.size() && static_cast<unsigned char>(text_[i_]) >= 0x80; }

    void advance() {
        const auto c = static_cast<unsigned char>(text_[i_++]);
        if (c == '\n') {
            ++line_, column_ = 1;
        } else if ((c & 0xC0) != 0x80) {  // not a continuation byte: one code point more
            ++column_;
        }
    }

    TomlGuardFinding finding(const char* where) const {
        char code[16];
        std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(codePointAt(text_, i_)));
        return {line_, column_, std::string("a non-ASCII character (") + code + ") " + where};
    }

    void skipComment() {
        while (i_ < text_.size() && text_[i_] != '\n') advance();
    }

    // From an opening quote to past the closing one (or the end of the line of a one-line
    // string left open: the parser reports that).
    std::optional<TomlGuardFinding> skipString(char quote) {
        const std::string_view triple = quote == '"' ? "\"\"\"" : "'''";
        const bool multiLine = at(triple);
        for (size_t k = 0; k < (multiLine ? 3u : 1u); ++k) advance();
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (multiLine && at(triple)) {
                for (int k = 0; k < 3; ++k) advance();
                for (int k = 0; k < 2 && i_ < text_.size() && text_[i_] == quote; ++k) advance();  // """"" ends with quotes
                return std::nullopt;
            }
            if (!multiLine && (c == quote || c == '\n')) {
                if (c == quote) advance();
                return std::nullopt;
            }
            if (quote == '"' && c == '\\') {
                advance();
                if (multiLine && i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\r' || text_[i_] == '\n')) {
                    // a line-ending backslash: the parser skips the whitespace after it, asking
                    // of each character whether it is whitespace
                    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\r' || text_[i_] == '\n'))
                        advance();
                    if (atNonAscii())
                        return finding("right after a line-ending backslash in a multi-line string (toml++ 3.3 cannot "
                                       "trim the whitespace before it; start that line with an ASCII character)");
                    continue;
                }
                if (i_ < text_.size()) advance();  // the escaped character
                continue;
            }
            advance();
        }
        return std::nullopt;
    }

    std::string_view text_;
    size_t i_ = 0;
    int line_ = 1, column_ = 1;
};

}  // namespace

std::optional<TomlGuardFinding> findUnsafeNonAscii(std::string_view text) { return Scanner(text).run(); }

}  // namespace rfem
