#pragma once
// A tactile cloud made ready for surface reconstruction (PCL inside the .cpp):
// voxel downsampling, statistical outlier removal, optional moving least
// squares smoothing, and outward normals where the method needs them: the
// skin's contact normals when the cloud has them, else estimated ones.

#include <Eigen/Core>
#include <string>

#include "palpate/core/tactile_cloud.hpp"

namespace palpate::reconstruct {

struct PreprocessOptions {
  /// Edge of the voxel grid whose cells are merged into their centroid, m;
  /// 0 keeps every sample. The skin senses the same spot over many 1 ms steps,
  /// so raw clouds hold long runs of near-duplicates; 1 mm is below the 5 mm
  /// at which reconstructions are scored.
  double voxel_size_m = 0.001;
  /// Neighbours of the statistical outlier filter; 0 turns it off.
  int outlier_neighbours = 16;
  /// A point is an outlier when its mean distance to its neighbours exceeds the
  /// mean over the cloud by this many standard deviations; > 0.
  double outlier_std_ratio = 3.0;
  /// Search radius of moving least squares smoothing (2nd order), m; 0 (the
  /// default) turns it off: contact points are exact, smoothing only helps noisy clouds.
  double mls_radius_m = 0.0;
  /// For a cloud without normals (or with some zero normals), estimate them
  /// (PCL, k nearest neighbours) and orient them consistently (CGAL minimum
  /// spanning tree, seeded so that the highest point's normal points up). When
  /// false, methods that need normals reject such a cloud.
  bool estimate_normals = true;
  /// Neighbours of normal estimation and orientation; ≥ 3.
  int normal_neighbours = 16;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// Points ready for a surface method.
struct OrientedPoints {
  /// N×3, metres, the cloud's frame.
  Eigen::MatrixX3d points;
  /// N×3 unit normals pointing out of the object, or 0×3 when unknown.
  Eigen::MatrixX3d normals;
  /// True when `normals` were estimated rather than taken from the cloud.
  bool normals_estimated = false;
  /// Where the points came from (a file path), for error messages.
  std::string source = "cloud";

  [[nodiscard]] Eigen::Index size() const { return points.rows(); }
  [[nodiscard]] bool has_normals() const { return normals.rows() == points.rows() && points.rows() > 0; }
};

/// Runs the steps of `options` in order: voxel grid, outlier removal, MLS, then
/// normals: the cloud's own are kept whenever every one is non-zero; otherwise
/// they are estimated only when `need_normals`. Throws core::InputError naming `source` for an empty
/// cloud or one with non-finite samples, and when normals are needed but the
/// cloud has none and estimation is off. The result may hold fewer points than
/// a method needs: the methods check that.
[[nodiscard]] OrientedPoints preprocess(const core::TactileCloud& cloud, const PreprocessOptions& options,
                                        bool need_normals, const std::string& source);

/// Mean over the points of the mean distance to their `neighbours` nearest
/// other points, m (CGAL's compute_average_spacing, on a PCL k-d tree).
/// Requires size() > neighbours ≥ 1.
[[nodiscard]] double average_spacing_m(const Eigen::MatrixX3d& points, int neighbours);

/// Orients `normals` (N×3, unit, sign arbitrary) consistently along a minimum
/// spanning tree of the `neighbours`-nearest-neighbour graph (CGAL
/// mst_orient_normals), the highest point's normal pointing to +z. Points the
/// tree does not reach (other components) get the normal pointing away from
/// the centroid of all points.
void orient_normals_consistently(const Eigen::MatrixX3d& points, Eigen::MatrixX3d& normals, int neighbours);

}  // namespace palpate::reconstruct
