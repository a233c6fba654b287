// The text summary of `rfem bench`: per n and family the most accurate run and the cheapest one
// within the displacement target, then the fastest method to the target at each n.
#pragma once

#include <string>
#include <vector>

#include "rfem/studies/record.hpp"

namespace rfem::studies {

constexpr double kTargetDisplacementError = 1e-5;  ///< [m], the accuracy the summary asks for.

/// The cheapest ok record at `n` whose maxDisplacementError() ≤ target; null if none.
const BenchRecord* fastestToTarget(const std::vector<BenchRecord>& records, int n, double target);

/// The one-screen table (ASCII). floors[k] > 0: the smallest relative error the reference at
/// ns[k] resolves; a family whose best run is below it is "at the reference's floor" (its
/// accuracy is not measured), not "most accurate". Runs unstable as predicted are listed so.
std::string summaryTable(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                         const std::vector<double>& floors = {});

}  // namespace rfem::studies
