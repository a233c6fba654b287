// Decimal formatting of doubles as printf's "%.*e" and "%.*g", digit for digit, at a fraction of
// the cost: a spin-up's CSV has 21 000 numbers, and printf (or std::to_chars with a precision)
// spent ~2 ms of a ~10 ms run on them.
#pragma once

namespace rfem::studies {

/// Writes x as printf("%.*e", significant − 1, x) would, from `out` on; returns the end (no
/// terminating zero). significant in 1..17; up to 25 characters.
char* formatScientific(char* out, double x, int significant);

/// Writes x as printf("%.*g", significant, x) would; significant in 1..17; up to 25 characters.
char* formatGeneral(char* out, double x, int significant);

}  // namespace rfem::studies
