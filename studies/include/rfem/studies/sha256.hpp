// SHA-256 (FIPS 180-4) of a byte string: the scene hash of every output's provenance, the one
// `sha256sum FILE` prints, so that a user can check which scene file an output came from.
#pragma once

#include <string>

namespace rfem::studies {

/// The 64 lowercase hex digits of the SHA-256 of `bytes`.
std::string sha256Hex(const std::string& bytes);

}  // namespace rfem::studies
