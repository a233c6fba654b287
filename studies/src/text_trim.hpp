// The text of a key, a value or a list item without the blanks (spaces, tabs) around it: for the
// overrides that provenance records and the --vary specs that sweep_plan reads.
#pragma once

#include <string>

namespace rfem::studies {

inline std::string trimmed(const std::string& s) {
    const size_t first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace rfem::studies
