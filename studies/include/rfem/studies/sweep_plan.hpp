// The points of `rfem sweep`: each `--vary KEY=SPEC` is an axis of values for one scene key (any
// key `--set` takes, [*] included), and the axes span their product (or, zipped, are paired).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "rfem/scene.hpp"

namespace rfem::studies {

/// A --vary that cannot be used; what() names it ("--vary beam.n=1:0:3: ...") and what is valid.
struct SweepSpecError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// One varied key and its values.
struct SweepAxis {
    std::string key;                  ///< Dotted scene key, e.g. base.joints[*].profile.duration.
    std::string option;               ///< The --vary as given, for messages.
    std::vector<std::string> values;  ///< Each value as --set takes it and the CSV shows it.
    std::vector<double> numbers;      ///< The values as numbers (NaN for a word), for charts.
    bool logarithmic = false;         ///< From log:a:b:count (a chart's axis is then logarithmic).
};

/// Reads "KEY=SPEC", SPEC one of
///   [a, b, c]      a list of values, each as --set takes it (numbers, words, TOML values);
///   a:b:count      count ≥ 1 values evenly spaced from a to b (both included);
///   log:a:b:count  count values evenly spaced in log from a > 0 to b > 0.
/// Range values are written in the shortest decimal that reads back to the same double (whole
/// numbers without a point, so 2:12:6 suits an integer key); the values between the ends are
/// rounded to 15 significant digits (0.1:0.7:7 gives 0.3, not 0.30000000000000004). Throws SweepSpecError.
SweepAxis parseSweepAxis(const std::string& vary);

/// The whole study: the product of the axes (the first varies slowest), or with `zip` their
/// pairing (all axes of one length).
struct SweepPlan {
    std::vector<SweepAxis> axes;
    bool zip = false;

    size_t size() const;
    /// The index into each axis' values of point `point` (< size()).
    std::vector<size_t> coordinates(size_t point) const;
    std::vector<std::string> values(size_t point) const;
    /// "key=value" per axis: the --set overrides of the point.
    std::vector<std::string> overrides(size_t point) const;
};

/// Parses every --vary and checks they make a study: at least one, no key twice, at most 10⁹
/// points, equal lengths when zipped. Throws SweepSpecError.
SweepPlan makeSweepPlan(const std::vector<std::string>& varies, bool zip);

/// Sets each value of each axis alone on `scene` as --set would, so that an unknown key or a
/// value of the wrong type or out of its range is refused before any run (combinations of
/// values that clash are left to the runs: their rows say why). Throws SweepSpecError naming
/// the --vary, with the scene's message.
void checkSweepAxes(const Scene& scene, const std::string& sceneName, const SweepPlan& plan);

/// The shortest "%.*g" text of x that reads back to x.
std::string shortestDecimal(double x);

}  // namespace rfem::studies
