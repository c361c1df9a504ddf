#include "palpate/evaluate/evaluation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "support/test_meshes.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::evaluate {
namespace {

using ::testing::HasSubstr;

/// A 0.1 m square table whose region "left" is its half x ≤ 0.05, touched
/// densely on exactly that half.
struct TableCase {
  core::GroundTruthObject object;
  core::TactileCloud cloud;

  TableCase() {
    object.name = "table";
    object.source = "table.yaml";
    object.mesh = testing::plane_grid(0.1, 0.1, 10);
    Eigen::VectorXi left(100);
    int count = 0;
    for (int f = 0; f < object.mesh.num_faces(); ++f) {
      const double x = (object.mesh.vertices.row(object.mesh.faces(f, 0)) + object.mesh.vertices.row(object.mesh.faces(f, 1)) +
                        object.mesh.vertices.row(object.mesh.faces(f, 2)))(0) / 3.0;
      if (x < 0.05) left[count++] = f;
    }
    object.regions["left"] = core::submesh(object.mesh, left.head(count));
    const SurfaceSamples touched = sample_surface_uniformly(object.regions["left"], 20000, 5);
    std::vector<double> times(static_cast<std::size_t>(touched.size()));
    for (std::size_t i = 0; i < times.size(); ++i) times[i] = 3.0 * static_cast<double>(i) / times.size();
    cloud = testing::cloud_at(touched.points, times);
  }
};

EvaluationOptions small_options(const std::string& region) {
  EvaluationOptions options;
  options.region = region;
  options.samples = 20000;
  return options;
}

TEST(Evaluation, RegionCoverageAndWholeObjectAccuracy) {
  const TableCase table;
  const MetricsReport on_left = evaluate_metrics(table.object, table.cloud, nullptr, small_options("left"));
  const MetricsReport on_all = evaluate_metrics(table.object, table.cloud, nullptr, small_options("all"));
  // The touched half is the whole region, half of the object.
  EXPECT_GT(on_left.coverage.at(0.005), 0.99);
  EXPECT_NEAR(on_all.coverage.at(0.002), 0.52, 0.015);
  EXPECT_NEAR(on_left.inputs.region_area_m2, 0.005, 1e-12);
  EXPECT_LT(on_left.accuracy.max_m, 1e-15);
  EXPECT_FALSE(on_left.mesh_comparison.has_value());
}

TEST(Evaluation, JsonHasTheDocumentedKeys) {
  const TableCase table;
  const core::TriangleMesh reconstruction = table.object.regions.at("left");
  EvaluationOptions options = small_options("left");
  options.delta_m = 0.0035;
  options.tau_m = 0.0035;
  const MetricsReport report = evaluate_metrics(table.object, table.cloud, &reconstruction, options);
  const nlohmann::json json = nlohmann::json::parse(report.to_json());
  for (const char* key : {"0.002", "0.005", "0.010", "0.0035"}) EXPECT_TRUE(json["coverage"].contains(key)) << key;
  for (const char* key : {"0.001", "0.002", "0.005", "0.010", "0.020", "0.0035"}) {
    ASSERT_TRUE(json["fscore"].contains(key)) << key;
    EXPECT_EQ(json["fscore"][key]["f"].get<double>(), 1.0);
  }
  for (const char* key : {"mean", "median", "p95", "max"}) EXPECT_TRUE(json["accuracy"].contains(key)) << key;
  for (const char* key : {"chamfer", "hausdorff", "normal_consistency", "coverage_over_time", "region", "inputs"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  const nlohmann::json& curve = json["coverage_over_time"];
  ASSERT_EQ(curve.size(), 4U);  // t = 0, 1, 2, 3 s
  EXPECT_EQ(curve.back()["t"].get<double>(), 3.0);
  EXPECT_EQ(curve.back()["coverage"].get<double>(), json["coverage"]["0.0035"].get<double>());
  EXPECT_EQ(json["inputs"]["region"], "left");
  EXPECT_EQ(json["inputs"]["samples"], 20000);
  EXPECT_NEAR(json["inputs"]["region_area_m2"].get<double>(), 0.005, 1e-12);
  EXPECT_EQ(json["region"]["measured_against_whole_object"][0], "accuracy");
  EXPECT_LT(json["chamfer"].get<double>(), 1e-15);
  EXPECT_THAT(report.brief(), HasSubstr("coverage"));
}

TEST(Evaluation, BadInputIsAnInputErrorNamingIt) {
  const TableCase table;
  auto message = [&](const core::TactileCloud& cloud, const EvaluationOptions& options) -> std::string {
    try {
      static_cast<void>(evaluate_metrics(table.object, cloud, nullptr, options));
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(message(table.cloud, small_options("inside")), HasSubstr("'inside'"));
  EXPECT_THAT(message(core::TactileCloud{}, small_options("all")), HasSubstr("no samples"));
  core::TactileCloud with_nan = table.cloud;
  with_nan.samples[7].position.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(message(with_nan, small_options("all")), HasSubstr("sample 7"));

  EvaluationOptions options = small_options("all");
  options.delta_m = 0.0;
  EXPECT_THAT(message(table.cloud, options), HasSubstr("EvaluationOptions::delta_m: must be > 0"));
  options = small_options("all");
  options.tau_m = -0.001;
  EXPECT_THAT(message(table.cloud, options), HasSubstr("EvaluationOptions::tau_m: must be > 0"));
  options = small_options("all");
  options.samples = 0;
  EXPECT_THAT(message(table.cloud, options), HasSubstr("EvaluationOptions::samples: must be in [1, 10000000], got 0"));
}

TEST(Evaluation, MissingFilesAreNamed) {
  EvaluationFiles files;
  files.ground_truth = "/nonexistent/table.yaml";
  files.cloud = "/nonexistent/cloud.pcd";
  try {
    static_cast<void>(evaluate_files(files, EvaluationOptions{}));
    FAIL() << "no InputError";
  } catch (const core::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("/nonexistent/table.yaml"));
  }
}

}  // namespace
}  // namespace palpate::evaluate
