// Changing keys of a scene file's text in place, keeping everything else (the user's comments,
// order, spacing): what `rfem advise --write` writes.
#pragma once

#include <string>
#include <vector>

namespace rfem::studies {

/// One key to set: `table.key` (a plain table: "beam.n", "solver.dt"), its TOML value text
/// ("12", "\"exact\""), and why, for the comment line put above it.
struct KeyEdit {
    std::string dottedKey;
    std::string value;
    std::string why;
};

/// The text with each key set: an existing `key = …` line of its table gets the new value (its
/// trailing comment kept) and, above it, "# rfem advise: WHY (was OLD)"; a missing key is added
/// after its table's header, a missing table at the end. Throws std::invalid_argument for a key
/// that is not `table.key`.
std::string applyKeyEdits(const std::string& text, const std::vector<KeyEdit>& edits);

}  // namespace rfem::studies
