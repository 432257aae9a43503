#pragma once
// Minimal path through a cost table by dynamic programming: one sample per column (a ray),
// neighbouring columns at most `maxJump` rows apart, each row step costing `stepCost`. A
// closed path (a contour around a centre) is found on the table repeated twice and cut
// from the middle, so its start and end meet.
#include <vector>

namespace tagmesh {

/// `cost[k][n]`: cost of row n on column k (all columns the same length). Returns the row
/// per column. Throws Error for an empty or ragged table.
std::vector<int> minimalPolarPath(const std::vector<std::vector<double>>& cost, int maxJump, double stepCost, bool closed);

/// The same with each column's own limit: maxJumps[k] rows from column k - 1 to column k
/// (for a closed path, from the last column to column 0). Throws Error unless one per column.
std::vector<int> minimalPolarPath(const std::vector<std::vector<double>>& cost, const std::vector<int>& maxJumps,
                                  double stepCost, bool closed);

} // namespace tagmesh
