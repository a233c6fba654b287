#include "view/text_wrap.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace rfem::view {
namespace {

bool isNumber(const std::string& token) {
    const size_t first = token.find_first_not_of("([");  // "(31.4" is a number in brackets
    if (first == std::string::npos) return false;
    const char* begin = token.c_str() + first;
    char* end = nullptr;
    std::strtod(begin, &end);
    // a trailing punctuation mark still makes a number ("2.5," or "(3")
    const std::string rest(end);
    return end != begin && rest.find_first_not_of(",;:)]") == std::string::npos;
}

bool isUnit(const std::string& token) {
    if (token.empty() || token.size() > 6) return false;
    if (token[0] == '%') return true;
    for (char c : token)
        if (!std::isalpha(static_cast<unsigned char>(c)) && c != '/' && c != ',' && c != ')' && c != '.' && c != '^' &&
            !std::isdigit(static_cast<unsigned char>(c)))
            return false;
    return std::isalpha(static_cast<unsigned char>(token[0])) && token.size() <= 5;
}

}  // namespace

std::vector<std::string> wrapAtSpaces(const std::string& text, float width,
                                      const std::function<float(const std::string&)>& textWidth) {
    // the words, with a number and its unit glued into one
    std::vector<std::string> words;
    size_t start = 0;
    while (start < text.size()) {
        const size_t end = std::min(text.find(' ', start), text.size());
        if (end > start) {
            const std::string token = text.substr(start, end - start);
            if (!words.empty() && isNumber(words.back()) && isUnit(token)) words.back() += " " + token;
            else words.push_back(token);
        }
        start = end + 1;
    }
    std::vector<std::string> lines;
    std::string line;
    for (const std::string& word : words) {
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && textWidth(candidate) > width) {
            lines.push_back(line);
            line = word;
        } else {
            line = candidate;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

}  // namespace rfem::view
