// The check that keeps non-ASCII text away from toml++ 3.3's unreachable branch: it finds the
// characters TOML forbids (outside strings and comments) at toml++'s line and column, and lets
// everything TOML allows through, which toml++ then parses.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <string>

#include "test_support.hpp"
#include "toml_guard.hpp"

namespace rfem {
namespace {

TEST(TomlGuard, FindsNonAsciiOutsideStringsWithLineColumnAndCodePoint) {
    struct Case {
        std::string text;
        int line, column;
        const char* codePoint;
    };
    for (const Case& c : {Case{"\u03b1 = 0.0\n", 1, 1, "U+03B1"},
                          Case{"[a]\nx = 1.0\u00e9\n", 2, 8, "U+00E9"},
                          Case{"# \u03c9 in a comment\n\"\u00e9\" = 1\n y = [1, \u00a7]\n", 3, 10, "U+00A7"},
                          Case{"s = \"\u00e9\" \u00e9\n", 1, 9, "U+00E9"},
                          Case{"x = 1 \U0001F600\n", 1, 7, "U+1F600"}}) {
        const auto f = findUnsafeNonAscii(c.text);
        ASSERT_TRUE(f.has_value()) << c.text;
        EXPECT_EQ(f->line, c.line) << c.text;
        EXPECT_EQ(f->column, c.column) << c.text;
        EXPECT_NE(f->message.find(c.codePoint), std::string::npos) << f->message;
        EXPECT_NE(f->message.find("outside a string or comment"), std::string::npos) << f->message;
    }
}

// Non-ASCII where TOML allows it: each document passes the guard and toml++ parses it to the
// value written.
TEST(TomlGuard, LetsStringsCommentsAndQuotedKeysThrough) {
    const std::string value = "\u00e9\u03c9\u00a7";
    for (const std::string& doc : {"s = \"" + value + "\"  # \u03c8 \u2014 comment\n",
                                   "s = '" + value + "'\n",
                                   "s = \"\"\"\n" + value + "\"\"\"\n",
                                   "s = '''" + value + "'''\n",
                                   "s = \"\\\"" + value + "\"\n",                  // an escaped quote first
                                   "s = \"\"\"a \\\\\n" + value + "\"\"\"\n",       // an escaped backslash, not a line end
                                   "s = \"\"\"" + value + "\"\"\"\"\"\n",         // ending in quotes of its own
                                   "\"" + value + "\" = \"" + value + "\"\n"}) {  // a quoted key
        EXPECT_FALSE(findUnsafeNonAscii(doc).has_value()) << doc;
        const toml::table t = toml::parse(doc);
        const auto* s = t.get("s") ? t.get("s") : t.get(value);
        ASSERT_NE(s, nullptr) << doc;
        EXPECT_NE(s->value_or(std::string()).find(value), std::string::npos) << doc;
    }
}

TEST(TomlGuard, RefusesNonAsciiRightAfterALineEndingBackslash) {
    const auto f = findUnsafeNonAscii("a = 1\ns = \"\"\"one \\  \n   \n  \u00a7 two\"\"\"\n");
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->line, 4);
    EXPECT_EQ(f->column, 3);
    EXPECT_NE(f->message.find("line-ending backslash"), std::string::npos) << f->message;
    // with an ASCII character first the trimmed line is fine
    EXPECT_FALSE(findUnsafeNonAscii("s = \"\"\"one \\\n  x\u00a7 two\"\"\"\n").has_value());
}

TEST(TomlGuard, TheScenesPass) {
    for (const char* name : {"deployment.toml", "spinup.toml", "uniform_spinup.toml", "roll_up.toml"}) {
        std::string text;
        {
            std::FILE* f = std::fopen(test::scenePath(name).c_str(), "rb");
            ASSERT_NE(f, nullptr) << name;
            char buffer[4096];
            for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
            std::fclose(f);
        }
        EXPECT_TRUE(std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; }))
            << name << ": its comments use symbols (ω, θ, …)";
        const auto finding = findUnsafeNonAscii(text);
        EXPECT_FALSE(finding.has_value()) << name << ":" << finding->line << ":" << finding->column << " " << finding->message;
    }
}

}  // namespace
}  // namespace rfem
