// Poisson and alpha wrapping against the truth on dense samples of the spheres
// object (a fused sphere union) and of cup1 (a thin-walled cylinder), and the
// other two methods on the same data.

#include "palpate/reconstruct/surface_reconstruction.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "palpate/core/input_error.hpp"
#include "palpate/geometry/mesh_validity.hpp"
#include "reconstruct_test_clouds.hpp"

namespace palpate::reconstruct {
namespace {

constexpr double kTau = 0.005;

SurfaceReconstruction run(const core::TactileCloud& cloud, SurfaceMethod method,
                          const PoissonOptions& poisson = {}) {
  SurfaceReconstructionOptions options;
  options.method = method;
  options.poisson = poisson;
  return reconstruct_surface(cloud, options, "dense samples");
}

class DenseSamples : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    truth_ = testing::load_object(GetParam()).mesh;
    cloud_ = testing::dense_cloud(truth_, 20000);
  }
  core::TriangleMesh truth_;
  core::TactileCloud cloud_;
};

TEST_P(DenseSamples, PoissonIsWithinFiveMillimetres) {
  const SurfaceReconstruction result = run(cloud_, SurfaceMethod::poisson);
  EXPECT_TRUE(result.had_normals);
  EXPECT_FALSE(result.estimated_normals);
  const double f = testing::fscore_at(result.mesh, truth_, kTau);
  std::printf("%s poisson: %lld faces, F@5mm %.4f\n", GetParam(), static_cast<long long>(result.mesh.num_faces()), f);
  EXPECT_GE(f, 0.95);
  // The closed option: the implicit function's level set is closed and its
  // winding follows the normals. (Trimmed, it mostly stays closed on samples
  // of a whole object, but not always: CGAL's surface varies run to run, and
  // now and then a face strays more than 3 spacings from every sample.)
  PoissonOptions closed;
  closed.trim_distance_spacings = 0.0;
  const geometry::MeshValidity validity =
      geometry::check_mesh_validity(run(cloud_, SurfaceMethod::poisson, closed).mesh);
  EXPECT_TRUE(validity.closed);
  EXPECT_GT(validity.volume_m3, 0.0);
}

TEST_P(DenseSamples, AlphaWrapIsWatertightAndWithinFiveMillimetres) {
  const SurfaceReconstruction result = run(cloud_, SurfaceMethod::alpha_wrap);
  const double f = testing::fscore_at(result.mesh, truth_, kTau);
  std::printf("%s alpha-wrap: %lld faces, F@5mm %.4f\n", GetParam(), static_cast<long long>(result.mesh.num_faces()),
              f);
  EXPECT_GE(f, 0.95);
  const geometry::MeshValidity validity = geometry::check_mesh_validity(result.mesh);
  EXPECT_TRUE(validity.watertight()) << validity.first_failure();
  EXPECT_TRUE(validity.oriented_manifold);
  EXPECT_EQ(validity.connected_components, 1U);
}

TEST_P(DenseSamples, AdvancingFrontKeepsTheSamplesAsVertices) {
  const SurfaceReconstruction result = run(cloud_, SurfaceMethod::advancing_front);
  EXPECT_LE(result.mesh.num_vertices(), result.points_used);
  const double f = testing::fscore_at(result.mesh, truth_, kTau);
  std::printf("%s afsr: %lld faces, F@5mm %.4f\n", GetParam(), static_cast<long long>(result.mesh.num_faces()), f);
  EXPECT_GE(f, 0.9);
}

TEST_P(DenseSamples, GreedyProjectionKeepsTheSamplesAsVertices) {
  const SurfaceReconstruction result = run(cloud_, SurfaceMethod::greedy_projection);
  EXPECT_LE(result.mesh.num_vertices(), result.points_used);
  const double f = testing::fscore_at(result.mesh, truth_, kTau);
  std::printf("%s gp3: %lld faces, F@5mm %.4f\n", GetParam(), static_cast<long long>(result.mesh.num_faces()), f);
  EXPECT_GE(f, 0.9);
}

INSTANTIATE_TEST_SUITE_P(Objects, DenseSamples, ::testing::Values("spheres", "cup1"));

TEST(SurfaceMethods, NamesRoundTrip) {
  for (const SurfaceMethod method : {SurfaceMethod::poisson, SurfaceMethod::alpha_wrap,
                                     SurfaceMethod::advancing_front, SurfaceMethod::greedy_projection}) {
    EXPECT_EQ(parse_method(std::string(method_name(method))), method);
  }
  EXPECT_THROW((void)parse_method("marching-cubes"), core::InputError);
}

}  // namespace
}  // namespace palpate::reconstruct
