#include "rfem/studies/scene_edit.hpp"

#include <sstream>
#include <stdexcept>

namespace rfem::studies {
namespace {

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// The table a header line opens ("[solver]" → "solver", "[[beam.segments]]" → "beam.segments"),
// or "" if the line is no header.
bool headerOf(const std::string& line, std::string& table) {
    const std::string t = trim(line);
    if (t.empty() || t[0] != '[') return false;
    const bool array = t.size() > 1 && t[1] == '[';
    const size_t open = array ? 2 : 1;
    const size_t close = t.find(']', open);
    if (close == std::string::npos) return false;
    table = trim(t.substr(open, close - open));
    if (array) table += "[]";  // an array of tables is not the plain table of the same name
    return true;
}

// Where the value of `key = value  # comment` starts and ends in the line, if the line sets key.
bool valueSpan(const std::string& line, const std::string& key, size_t& begin, size_t& end) {
    const size_t k = line.find_first_not_of(" \t");
    if (k == std::string::npos || line.compare(k, key.size(), key) != 0) return false;
    size_t p = line.find_first_not_of(" \t", k + key.size());
    if (p == std::string::npos || line[p] != '=') return false;
    begin = line.find_first_not_of(" \t", p + 1);
    if (begin == std::string::npos) return false;
    if (line[begin] == '"') {
        end = line.find('"', begin + 1);
        end = end == std::string::npos ? line.size() : end + 1;
    } else {
        end = line.find('#', begin);
        if (end == std::string::npos) end = line.size();
        while (end > begin && (line[end - 1] == ' ' || line[end - 1] == '\t' || line[end - 1] == '\r')) --end;
    }
    return true;
}

}  // namespace

std::string applyKeyEdits(const std::string& text, const std::vector<KeyEdit>& edits) {
    std::vector<std::string> lines;
    {
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    for (const KeyEdit& edit : edits) {
        const size_t dot = edit.dottedKey.rfind('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == edit.dottedKey.size())
            throw std::invalid_argument("scene edit: '" + edit.dottedKey + "' is not table.key");
        const std::string table = edit.dottedKey.substr(0, dot), key = edit.dottedKey.substr(dot + 1);
        const std::string comment = "# rfem advise: " + edit.why;
        std::string current;
        long header = -1;
        bool done = false;
        for (size_t i = 0; i < lines.size() && !done; ++i) {
            std::string opened;
            if (headerOf(lines[i], opened)) {
                current = opened;
                if (current == table && header < 0) header = static_cast<long>(i);
                continue;
            }
            size_t begin = 0, end = 0;
            if (current == table && valueSpan(lines[i], key, begin, end)) {
                const std::string old = lines[i].substr(begin, end - begin);
                lines[i] = lines[i].substr(0, begin) + edit.value + lines[i].substr(end);
                lines.insert(lines.begin() + static_cast<long>(i), comment + " (was " + old + ")");
                done = true;
            }
        }
        if (done) continue;
        if (header >= 0) {
            lines.insert(lines.begin() + header + 1, key + " = " + edit.value + "   " + comment);
        } else {
            lines.push_back("");
            lines.push_back("[" + table + "]");
            lines.push_back(key + " = " + edit.value + "   " + comment);
        }
    }
    std::string out;
    for (const std::string& line : lines) out += line + "\n";
    return out;
}

}  // namespace rfem::studies
