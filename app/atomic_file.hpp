// Output files appear whole or not at all: written to a temporary beside the target, then renamed.
#pragma once

#include <string>

namespace rfem::app {

/// Writes `contents` to `path` atomically. Throws std::runtime_error naming the path on failure;
/// an existing file at `path` is then left untouched.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace rfem::app
