#include "raised_samples.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace palpate::evaluate::bump_detail {
namespace {

using CellKey = std::pair<long long, long long>;

CellKey cell_of(const Eigen::Vector2d& uv, double cell_m) {
  return {static_cast<long long>(std::floor(uv.x() / cell_m)), static_cast<long long>(std::floor(uv.y() / cell_m))};
}

struct CellHeights {
  double sum_m = 0.0;
  int count = 0;
};

}  // namespace

std::vector<char> find_raised(const std::vector<Eigen::Vector2d>& uv, const std::vector<double>& height_m,
                              const RiseTest& test) {
  std::map<CellKey, CellHeights> cells;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    if (height_m[i] < -test.below_plane_m) continue;
    CellHeights& cell = cells[cell_of(uv[i], test.cell_m)];
    cell.sum_m += height_m[i];
    ++cell.count;
  }
  std::vector<char> raised(uv.size(), 0);
  for (std::size_t i = 0; i < uv.size(); ++i) {
    if (height_m[i] <= test.min_rise_m) continue;
    // A raised sample is never below the plane, so its cell holds it.
    const CellHeights& cell = cells.at(cell_of(uv[i], test.cell_m));
    const double mean_m = cell.sum_m / cell.count;
    raised[i] = mean_m > test.per_noise * test.noise_sigma_m / std::sqrt(static_cast<double>(cell.count)) ? 1 : 0;
  }
  return raised;
}

}  // namespace palpate::evaluate::bump_detail
