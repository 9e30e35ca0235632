#pragma once
// Level lines of a value sampled on a rectangular grid (marching squares).

#include <vector>

namespace dctsync::reports {

/// Returns the line segments where the field z (z[i][j] at (x[i], y[j])) crosses `level`, as
/// one polyline with NaN between segments (linear interpolation along the grid edges; squares
/// with a non-finite corner are skipped; a saddle is resolved by the square's mean).
void LevelLine(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::vector<double>>& z,
               double level, std::vector<double>* line_x, std::vector<double>* line_y);

}  // namespace dctsync::reports
