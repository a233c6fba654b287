// A check of TOML text before toml++ 3.3 (Debian 12's) parses it. That version classifies some
// non-ASCII code points (e.g. U+00A7…U+0499: é, α, ω) by a generated switch whose default is
// __builtin_unreachable, undefined behaviour the sanitizers report (tomlplusplus issues #190,
// #295; fixed upstream after 3.3). It asks only where whitespace may stand: outside strings
// and comments, and after a line-ending backslash in a multi-line basic string. TOML allows
// non-ASCII nowhere else than in strings and comments, so refusing it there loses nothing
// valid, except that one backslash case, which is refused with its own message.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rfem {

struct TomlGuardFinding {
    int line = 0, column = 0;  ///< 1-based; the column counts code points, as toml++'s do.
    std::string message;       ///< Naming the code point, e.g. "U+00E9".
};

/// The first place where `text` has a non-ASCII character toml++ would classify as whitespace
/// or not, or nothing if there is none.
std::optional<TomlGuardFinding> findUnsafeNonAscii(std::string_view text);

}  // namespace rfem
