// Every method on what touch gives (a sparse, uneven band inside cup1) and on
// degenerate clouds: a mesh or a core::InputError, never a crash.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/reconstruct/surface_reconstruction.hpp"
#include "palpate/objects/sphere_union.hpp"
#include "reconstruct_test_clouds.hpp"

namespace palpate::reconstruct {
namespace {

constexpr SurfaceMethod kMethods[] = {SurfaceMethod::poisson, SurfaceMethod::alpha_wrap,
                                      SurfaceMethod::advancing_front, SurfaceMethod::greedy_projection};

/// Runs `method`; true when it gave a mesh, false for a core::InputError (any
/// other exception fails the test).
bool mesh_or_input_error(const core::TactileCloud& cloud, SurfaceMethod method, const PreprocessOptions& preprocess,
                         std::string& message) {
  SurfaceReconstructionOptions options;
  options.method = method;
  options.preprocess = preprocess;
  try {
    const SurfaceReconstruction result = reconstruct_surface(cloud, options, "test.ply");
    EXPECT_GT(result.mesh.num_faces(), 0);
    EXPECT_EQ(core::find_mesh_defect(result.mesh), "");
    message = std::to_string(result.mesh.num_faces()) + " faces";
    return true;
  } catch (const core::InputError& e) {
    message = e.what();
    EXPECT_EQ(message.rfind("test.ply: ", 0), 0U) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return false;
  }
}

TEST(SparseCupBand, EveryMethodGivesAMesh) {
  // A band of touches over a curved wall spans a volume and has its thousands
  // of points: every method meshes it, with or without the skin's normals.
  const core::TactileCloud band = testing::cup_band_cloud();
  ASSERT_GT(band.size(), 1000U);
  ASSERT_LT(band.size(), 10000U);
  for (const bool with_normals : {true, false}) {
    core::TactileCloud cloud = band;
    cloud.has_normals = with_normals;
    for (const SurfaceMethod method : kMethods) {
      std::string message;
      EXPECT_TRUE(mesh_or_input_error(cloud, method, {}, message))
          << method_name(method) << (with_normals ? " with" : " without") << " normals: " << message;
    }
  }
}

TEST(SparseCupBand, EstimatedNormalsAreConsistent) {
  // A band alone does not tell inside from outside (the sign is a convention:
  // the highest point's normal points up); the orientation must agree across it.
  core::TactileCloud cloud = testing::cup_band_cloud();
  cloud.has_normals = false;
  const OrientedPoints points = preprocess(cloud, {}, /*need_normals=*/true, "band");
  ASSERT_TRUE(points.has_normals());
  EXPECT_TRUE(points.normals_estimated);
  Eigen::Index towards_axis = 0;
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d radial = points.points.row(i).head<2>().transpose();
    if (points.normals.row(i).head<2>().dot(radial) < 0.0) ++towards_axis;
  }
  const double fraction = static_cast<double>(towards_axis) / static_cast<double>(points.size());
  EXPECT_TRUE(fraction > 0.98 || fraction < 0.02) << fraction;
}

TEST(Preprocessing, EstimatedNormalsOfAClosedObjectPointOut) {
  const evaluate::SurfaceSamples samples =
      evaluate::sample_surface_uniformly(testing::load_object("spheres").mesh, 5000, 2);
  core::TactileCloud cloud = testing::cloud_from(samples, /*with_normals=*/false);
  PreprocessOptions keep_order;
  keep_order.voxel_size_m = 0.0;
  keep_order.outlier_neighbours = 0;
  const OrientedPoints points = preprocess(cloud, keep_order, /*need_normals=*/true, "spheres");
  ASSERT_EQ(points.size(), samples.size());
  Eigen::Index outward = 0;
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    if (points.normals.row(i).dot(samples.normals.row(i)) > 0.5) ++outward;
  }
  EXPECT_GT(outward, 0.98 * static_cast<double>(points.size()));
}

core::TactileCloud grid_cloud(int side, bool planar) {
  core::TactileCloud cloud;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      core::TactileSample sample;
      sample.position = Eigen::Vector3d(0.003 * i, 0.003 * j, planar ? 0.0 : 0.001 * ((i * 7 + j * 3) % 5));
      sample.normal = Eigen::Vector3d::UnitZ();
      cloud.samples.push_back(sample);
    }
  }
  return cloud;
}

TEST(DegenerateClouds, FewCoincidentOrPlanarPointsGiveAMeshOrAnInputError) {
  PreprocessOptions keep_all;
  keep_all.voxel_size_m = 0.0;
  keep_all.outlier_neighbours = 0;
  core::TactileCloud three = grid_cloud(2, false);
  three.samples.pop_back();
  core::TactileCloud coincident = grid_cloud(1, false);
  for (int i = 0; i < 20; ++i) coincident.samples.push_back(coincident.samples.front());
  const core::TactileCloud planar = grid_cloud(20, true);
  const core::TactileCloud rough = grid_cloud(20, false);

  /// What each method must do: a mesh (empty text), or an error containing the text.
  struct Expected {
    const core::TactileCloud* cloud;
    const char* name;
    const char* poisson;
    const char* alpha_wrap;
    const char* advancing_front;
    const char* greedy_projection;
  };
  const Expected cases[] = {
      // Three points: alpha wrapping still wraps them; the others need more.
      {&three, "three", "needs at least 7 points", "", "needs at least 4 points", "needs at least 7 points"},
      // One point 21 times: nothing to mesh, and each method says why.
      {&coincident, "coincident", "span a volume", "coincide", "span a volume", "coincide"},
      // A flat patch: a surface for wrapping and greedy projection, no volume
      // for Poisson's implicit function nor for the advancing front's Delaunay.
      {&planar, "planar", "span a volume", "", "span a volume", ""},
      // The same patch 4 mm thick: every method meshes it.
      {&rough, "rough", "", "", "", ""},
  };
  for (const Expected& expected : cases) {
    for (const SurfaceMethod method : kMethods) {
      const char* wanted = method == SurfaceMethod::poisson            ? expected.poisson
                           : method == SurfaceMethod::alpha_wrap       ? expected.alpha_wrap
                           : method == SurfaceMethod::advancing_front ? expected.advancing_front
                                                                       : expected.greedy_projection;
      std::string message;
      const bool meshed = mesh_or_input_error(*expected.cloud, method, keep_all, message);
      const std::string label = std::string(expected.name) + ", " + std::string(method_name(method));
      if (*wanted == '\0') {
        EXPECT_TRUE(meshed) << label << ": " << message;
      } else {
        EXPECT_FALSE(meshed) << label << ": " << message;
        EXPECT_NE(message.find(wanted), std::string::npos) << label << ": " << message;
      }
    }
  }
}

TEST(DegenerateClouds, TooFewPointsNameTheMethodAndTheMinimum) {
  PreprocessOptions keep_all;
  keep_all.voxel_size_m = 0.0;
  keep_all.outlier_neighbours = 0;
  core::TactileCloud cloud = grid_cloud(2, false);
  cloud.samples.pop_back();
  std::string message;
  EXPECT_FALSE(mesh_or_input_error(cloud, SurfaceMethod::poisson, keep_all, message));
  EXPECT_NE(message.find("poisson needs at least 7 points after preprocessing, got 3"), std::string::npos) << message;
  EXPECT_FALSE(mesh_or_input_error(cloud, SurfaceMethod::advancing_front, keep_all, message));
  EXPECT_NE(message.find("afsr needs at least 4 points"), std::string::npos) << message;
}

TEST(DegenerateClouds, PoissonWithoutNormalsNeedsEstimation) {
  core::TactileCloud cloud = testing::cup_band_cloud();
  cloud.has_normals = false;
  PreprocessOptions no_estimation;
  no_estimation.estimate_normals = false;
  std::string message;
  EXPECT_FALSE(mesh_or_input_error(cloud, SurfaceMethod::poisson, no_estimation, message));
  EXPECT_NE(message.find("no normals"), std::string::npos) << message;
  // Alpha wrapping does not need them.
  EXPECT_TRUE(mesh_or_input_error(cloud, SurfaceMethod::alpha_wrap, no_estimation, message)) << message;
}

TEST(PreprocessOptions, RejectBadFieldsByName) {
  PreprocessOptions options;
  options.voxel_size_m = -1.0;
  try {
    options.validate();
    FAIL();
  } catch (const core::OptionError& e) {
    EXPECT_EQ(e.name(), "PreprocessOptions::voxel_size_m");
    EXPECT_EQ(std::string(e.what()), "PreprocessOptions::voxel_size_m: must be >= 0, got -1");
  }
  AlphaWrapOptions wrap;
  wrap.relative_alpha = 0.0;
  EXPECT_THROW(wrap.validate(), core::InputError);
  PoissonOptions poisson;
  poisson.min_triangle_angle_deg = 45.0;
  EXPECT_THROW(poisson.validate(), core::InputError);
}

TEST(Preprocessing, VoxelGridMergesRepeatedContacts) {
  // The skin senses one spot for many steps: 50 copies of 100 points.
  const core::TactileCloud dense = testing::dense_cloud(testing::load_object("spheres").mesh, 100);
  core::TactileCloud repeated;
  for (int copy = 0; copy < 50; ++copy) {
    repeated.samples.insert(repeated.samples.end(), dense.samples.begin(), dense.samples.end());
  }
  const OrientedPoints points = preprocess(repeated, {}, /*need_normals=*/false, "repeated");
  EXPECT_EQ(points.size(), 100);
  ASSERT_TRUE(points.has_normals());
  EXPECT_FALSE(points.normals_estimated);
}

/// Distance to the surface of the spheres object: the union's signed distance
/// is the smallest of the spheres' (exact outside, a bound inside).
double distance_to_spheres(const Eigen::Vector3d& p) {
  double distance = std::numeric_limits<double>::infinity();
  for (const objects::Sphere& sphere : objects::SphereUnionParams{}.spheres) {
    distance = std::min(distance, (p - sphere.center_m).norm() - sphere.radius_m);
  }
  return std::abs(distance);
}

TEST(Preprocessing, MovingLeastSquaresPullsNoisySamplesToTheSurfaceKeepingNormalsOut) {
  const evaluate::SurfaceSamples samples =
      evaluate::sample_surface_uniformly(testing::load_object("spheres").mesh, 20000, 8);
  core::TactileCloud cloud = testing::cloud_from(samples);
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.001);
  double noisy_mean_m = 0.0;
  for (core::TactileSample& sample : cloud.samples) {
    sample.position += noise(random) * sample.normal;
    noisy_mean_m += distance_to_spheres(sample.position) / static_cast<double>(cloud.size());
  }
  PreprocessOptions options;
  options.voxel_size_m = 0.0;
  options.outlier_neighbours = 0;
  options.mls_radius_m = 0.008;
  const OrientedPoints points = preprocess(cloud, options, /*need_normals=*/true, "noisy");
  ASSERT_GT(points.size(), 19000);
  ASSERT_TRUE(points.has_normals());
  const std::vector<objects::Sphere> spheres = objects::SphereUnionParams{}.spheres;
  double smoothed_mean_m = 0.0;
  Eigen::Index outward = 0;
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = points.points.row(i).transpose();
    smoothed_mean_m += distance_to_spheres(p) / static_cast<double>(points.size());
    // Out of the union: away from the centre of the sphere whose surface is nearest.
    const objects::Sphere* nearest = nullptr;
    for (const objects::Sphere& sphere : spheres) {
      if (nearest == nullptr || std::abs((p - sphere.center_m).norm() - sphere.radius_m) <
                                    std::abs((p - nearest->center_m).norm() - nearest->radius_m)) {
        nearest = &sphere;
      }
    }
    if (points.normals.row(i).dot((p - nearest->center_m).normalized()) > 0.5) ++outward;
  }
  std::printf("mean distance to the surface: noisy %.3f mm, after MLS %.3f mm\n", 1e3 * noisy_mean_m,
              1e3 * smoothed_mean_m);
  EXPECT_LT(smoothed_mean_m, 0.6 * noisy_mean_m);
  EXPECT_GT(outward, 0.97 * static_cast<double>(points.size()));
}

}  // namespace
}  // namespace palpate::reconstruct
