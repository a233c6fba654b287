// Keeps toml++ 3.3 (Debian 12's, compiled into rfem) from the code points it mishandles. Its
// generated whitespace table ends in __builtin_unreachable for 3019 non-ASCII code points
// (U+00A1…U+0499: é, α, ω, …; U+2C5E…U+2FFF; U+3001…U+3057; U+FB26…U+FEFE), undefined
// behaviour wherever the parser asks whether one is whitespace: outside strings, after a
// line-ending backslash in a multi-line string, or reading ahead over a bad value (tomlplusplus
// issues #190 and #295, fixed upstream after 3.3). So before parsing, each such code point is
// replaced by a private-use one the text does not contain (one code point for one: lines and
// columns stay), whose classification is defined, and afterwards the parsed strings, keys and
// messages get the original back. The parser then behaves as the fixed version does.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rfem {

/// True for the code points toml++ 3.3's is_non_ascii_horizontal_whitespace cannot classify.
bool tomlCannotClassify(char32_t c);

class TomlShield {
public:
    /// `text` with every code point toml++ 3.3 cannot classify replaced by a stand-in.
    explicit TomlShield(std::string_view text);
    const std::string& text() const { return text_; }
    bool replacedAny() const { return !standIns_.empty(); }
    /// `s` (from the shielded text: a parsed string, key or message) with the originals back.
    std::string restore(std::string_view s) const;

private:
    std::string text_;
    std::vector<std::pair<std::string, std::string>> standIns_;  // UTF-8 of stand-in, original
};

}  // namespace rfem
