#pragma once
// Tactile cloud → triangle mesh: preprocessing, then one of the surface
// methods, with the figures the CLI reports.

#include <string>
#include <string_view>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/advancing_front.hpp"
#include "palpate/reconstruct/alpha_wrap.hpp"
#include "palpate/reconstruct/greedy_projection.hpp"
#include "palpate/reconstruct/poisson.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

enum class SurfaceMethod { poisson, alpha_wrap, advancing_front, greedy_projection };

/// The CLI name: "poisson", "alpha-wrap", "afsr", "gp3".
[[nodiscard]] std::string_view method_name(SurfaceMethod method);
/// Inverse of method_name; throws core::InputError("--method", ...) listing the names.
[[nodiscard]] SurfaceMethod parse_method(const std::string& name);
/// Poisson and greedy projection use normals; alpha wrapping and advancing front do not.
[[nodiscard]] bool method_needs_normals(SurfaceMethod method);

struct SurfaceReconstructionOptions {
  SurfaceMethod method = SurfaceMethod::alpha_wrap;
  PreprocessOptions preprocess;
  /// Only the options of `method` are used (and validated).
  PoissonOptions poisson;
  AlphaWrapOptions alpha_wrap;
  AdvancingFrontOptions advancing_front;
  GreedyProjectionOptions greedy_projection;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

struct SurfaceReconstruction {
  core::TriangleMesh mesh;
  /// Samples in the cloud, and points left after preprocessing.
  Eigen::Index input_points = 0;
  Eigen::Index points_used = 0;
  /// Whether the points carried normals (alpha-wrap ignores them), and whether they were estimated.
  bool had_normals = false;
  bool estimated_normals = false;
  /// Wall time of preprocessing and of the surface method, s.
  double preprocess_s = 0.0;
  double method_s = 0.0;
};

/// Throws core::InputError naming `source` (the cloud's file) for bad options,
/// an empty or non-finite cloud, too few points for the method after
/// preprocessing, missing normals the method needs, or a method that finds no surface.
[[nodiscard]] SurfaceReconstruction reconstruct_surface(const core::TactileCloud& cloud,
                                                        const SurfaceReconstructionOptions& options,
                                                        const std::string& source);

}  // namespace palpate::reconstruct
