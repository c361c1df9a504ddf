#pragma once
// A tactile cloud without a simulator: fingertips sweeping a lawn-mower path
// above a mesh and touching it straight below. The stand-in for a run until
// the simulator lands, and the generator of the shipped demo cloud.

#include <Eigen/Core>
#include <cstdint>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"

namespace palpate::objects {

struct RasterScanOptions {
  /// The rectangle (world xy, m) that the centre of the hand sweeps; the
  /// fingertips reach ±(num_fingers − 1)·finger_spacing_m / 2 beyond it in y.
  Eigen::Vector2d rectangle_min_m{-0.15, -0.15};
  Eigen::Vector2d rectangle_max_m{0.15, 0.15};
  /// Strokes run along x (first toward +x, then back), one every
  /// stroke_spacing_m in y from rectangle_min_m.y() while inside the rectangle;
  /// the hand moves along the rectangle's side from one stroke to the next.
  /// The default, num_fingers × finger_spacing_m, lays the fingertips' lines
  /// evenly 0.02 m apart over the rectangle in about 29 s (the thesis' table
  /// runs take 35 s). A bump narrower than two lines may then be crossed by
  /// one line only; halve the spacing to interleave the lines.
  double stroke_spacing_m = 0.08;
  /// Hand speed along the path, m/s.
  double speed_m_per_s = 0.05;
  /// Sampling rate (the simulator's 1 kHz step), Hz.
  double rate_Hz = 1000.0;
  /// Fingertips side by side along y, centred on the hand, like a hand's fingers.
  int num_fingers = 4;
  double finger_spacing_m = 0.02;
  /// Contact force: force_N plus Gaussian noise of this standard deviation,
  /// clamped at 0, N.
  double force_N = 0.5;
  double force_noise_N = 0.02;
  /// Isotropic Gaussian noise added to each contact point, standard deviation, m.
  double position_noise_m = 0.0;
  std::uint64_t seed = 1;

  /// Throws core::OptionError naming the first bad field (e.g. "RasterScanOptions::speed_m_per_s").
  void validate() const;
};

/// Samples the path at rate_Hz (sample k of every finger at t_s = k / rate_Hz,
/// from 0, in the order time then finger). Each fingertip sample is the first
/// hit of a vertical ray (−z, from above the mesh) on `mesh` (CGAL AABB tree),
/// with the hit face's outward normal (from the winding) and link = finger
/// index 0…num_fingers−1; a ray that misses gives no sample. Noise is seeded
/// (std::mt19937_64 with `seed`). Throws core::InputError ("mesh: ...") for an
/// empty or defective mesh and for bad options.
[[nodiscard]] core::TactileCloud synthesize_raster_scan(const core::TriangleMesh& mesh,
                                                        const RasterScanOptions& options = {});

}  // namespace palpate::objects
