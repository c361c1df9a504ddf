#pragma once
// Stage 4 of bump localization: the bump's axis and apex from a fitted cap.
// Internal to palpate_evaluate.
//
// Why a fitted cap: a height-weighted centroid of the raised samples is pulled
// toward whichever side was touched most, by up to half the radius when only
// one side was; a paraboloid matches a smooth bump only near the apex, so a
// paraboloid fitted to one flank also tilts off axis. A radially symmetric
// profile fitted to the whole touched part (including its foot, where it meets
// the plane) recovers the axis from any arc of it. The raised cosine is the
// smooth bump profile: zero slope at the apex and at the foot, where it blends
// into the table, which is how bumps are modelled in palpate's objects.

#include <Eigen/Core>
#include <vector>

namespace palpate::evaluate::bump_detail {

/// height(r) = height_m · (1 + cos(π r / radius_m)) / 2 for r < radius_m, else 0,
/// with r the in-plane distance to `center`.
struct RaisedCosineCap {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< in-plane coordinates, m
  double height_m = 0.0;                             ///< apex above the plane, > 0
  double radius_m = 0.0;                             ///< footprint radius, > 0
};

[[nodiscard]] double cap_height(const RaisedCosineCap& cap, const Eigen::Vector2d& uv);

/// Least squares of the heights (Levenberg–Marquardt, from `initial`, which
/// must have positive height and radius). `uv` and `height_m` have one entry
/// per sample. Height and radius stay positive. Converges to the nearest local
/// minimum: start from a cap that overlaps the raised samples.
[[nodiscard]] RaisedCosineCap fit_raised_cosine_cap(const std::vector<Eigen::Vector2d>& uv,
                                                    const std::vector<double>& height_m,
                                                    const RaisedCosineCap& initial);

}  // namespace palpate::evaluate::bump_detail
