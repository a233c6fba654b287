// The model panel's warnings wrap at spaces only, never inside a number or between a number
// and its unit (issue 19: "off by 2.5 / %").
#include <gtest/gtest.h>

#include "view/text_wrap.hpp"

namespace rfem::view {
namespace {

float characters(const std::string& text) { return static_cast<float>(text.size()); }

TEST(TextWrap, NeverSplitsANumberFromItsUnit) {
    const std::string warning =
        "element rotations reach 0.548 rad (31.4 deg) > 0.25 rad, the small-angle range of the model: sin(phi) ~ phi "
        "is off by 2.5 %, cos(phi) ~ 1 by 15 % there";
    for (float width = 8.0f; width <= 60.0f; width += 1.0f) {
        const std::vector<std::string> lines = wrapAtSpaces(warning, width, characters);
        std::string joined;
        for (const std::string& line : lines) {
            EXPECT_FALSE(line.empty());
            EXPECT_NE(line.front(), '%') << "width " << width;
            EXPECT_NE(line.substr(0, 4), "rad ") << "width " << width;  // "0.548 rad" stays whole
            EXPECT_NE(line.substr(0, 4), "deg)") << "width " << width;
            // a line no wider than asked unless it is one glued word
            if (line.find(' ') != std::string::npos && line.size() > width) {
                const bool glued = wrapAtSpaces(line, 1e9f, characters).size() == 1 &&
                                   line.find(' ', line.find(' ') + 1) == std::string::npos;
                EXPECT_TRUE(glued) << "'" << line << "' at width " << width;
            }
            joined += (joined.empty() ? "" : " ") + line;
        }
        EXPECT_EQ(joined, warning) << "width " << width;  // nothing lost or reordered
        for (const std::string& line : lines) EXPECT_EQ(line.find("2.5\n"), std::string::npos);
    }
    const std::vector<std::string> narrow = wrapAtSpaces("is off by 2.5 %, cos", 12.0f, characters);
    ASSERT_EQ(narrow.size(), 2u);
    EXPECT_EQ(narrow[0], "is off by");
    EXPECT_EQ(narrow[1], "2.5 %, cos");
}

TEST(TextWrap, ShortTextIsOneLine) {
    EXPECT_EQ(wrapAtSpaces("dt = 0.05 s", 100.0f, characters), std::vector<std::string>{"dt = 0.05 s"});
    EXPECT_TRUE(wrapAtSpaces("", 10.0f, characters).empty());
}

}  // namespace
}  // namespace rfem::view
