#include "reports/sweep/contour.hpp"

#include <cmath>

namespace dctsync::reports {

void LevelLine(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::vector<double>>& z,
               double level, std::vector<double>* line_x, std::vector<double>* line_y) {
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
      // Corners counter-clockwise; edge k joins corner k and k + 1.
      const double cx[4] = {x[i], x[i + 1], x[i + 1], x[i]}, cy[4] = {y[j], y[j], y[j + 1], y[j + 1]};
      const double cz[4] = {z[i][j], z[i + 1][j], z[i + 1][j + 1], z[i][j + 1]};
      bool finite = true;
      for (const double v : cz) finite = finite && std::isfinite(v);
      if (!finite) continue;
      std::vector<std::pair<double, double>> points;  // crossings, in edge order
      for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4;
        const bool a = cz[k] >= level, b = cz[n] >= level;
        if (a == b) continue;
        const double t = (level - cz[k]) / (cz[n] - cz[k]);
        points.emplace_back(cx[k] + t * (cx[n] - cx[k]), cy[k] + t * (cy[n] - cy[k]));
      }
      if (points.size() == 4) {  // saddle: join so that the mean's side stays connected
        const double mean = 0.25 * (cz[0] + cz[1] + cz[2] + cz[3]);
        if ((mean >= level) != (cz[0] >= level)) points = {points[1], points[2], points[3], points[0]};
      }
      for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
        line_x->insert(line_x->end(), {points[k].first, points[k + 1].first, NAN});
        line_y->insert(line_y->end(), {points[k].second, points[k + 1].second, NAN});
      }
    }
}

}  // namespace dctsync::reports
