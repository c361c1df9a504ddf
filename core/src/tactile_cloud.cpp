#include "palpate/core/tactile_cloud.hpp"

#include <cmath>

namespace palpate::core {

std::string find_cloud_defect(const TactileCloud& cloud) {
  for (std::size_t i = 0; i < cloud.samples.size(); ++i) {
    const TactileSample& s = cloud.samples[i];
    const char* field = nullptr;
    if (!s.position.allFinite()) {
      field = "position";
    } else if (!s.normal.allFinite()) {
      field = "normal";
    } else if (!std::isfinite(s.force_N)) {
      field = "force";
    } else if (!std::isfinite(s.t_s)) {
      field = "t";
    }
    if (field != nullptr) {
      return "sample " + std::to_string(i) + " has a non-finite " + field;
    }
  }
  return {};
}

TactileCloud samples_up_to(const TactileCloud& cloud, double t_max_s) {
  TactileCloud out = cloud;
  out.samples.clear();
  for (const TactileSample& s : cloud.samples) {
    if (s.t_s <= t_max_s) out.samples.push_back(s);
  }
  return out;
}

Eigen::MatrixX3d positions(const TactileCloud& cloud) {
  Eigen::MatrixX3d p(static_cast<Eigen::Index>(cloud.size()), 3);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    p.row(static_cast<Eigen::Index>(i)) = cloud.samples[i].position;
  }
  return p;
}

}  // namespace palpate::core
