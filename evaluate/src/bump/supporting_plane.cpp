#include "supporting_plane.hpp"

// PCL's templates are instantiated here rather than taken precompiled from
// libpcl: Eigen objects must be allocated and freed by code built with the
// same Eigen settings, which differ under AddressSanitizer.
#define PCL_NO_PRECOMPILE
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace palpate::evaluate::bump_detail {
namespace {

// RANSAC stops once a plane with more support is this unlikely to exist.
constexpr double kRansacConfidence = 0.999;
// The band has settled when a refit changes it by less than this fraction.
// From a band of a third of the noise, it takes about 6 refits.
constexpr double kBandSettled = 0.01;
constexpr int kMaxBandRefits = 30;
// MAD × this is the standard deviation of Gaussian values.
constexpr double kGaussianMadScale = 1.4826;

struct LeastSquaresPlane {
  Eigen::Vector3d normal;
  Eigen::Vector3d centroid;
};

// Total least squares: the normal is the direction of least variance.
LeastSquaresPlane fit_least_squares(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : indices) centroid += points[i];
  centroid /= static_cast<double>(indices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points[i] - centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  return {eigen.eigenvectors().col(0), centroid};
}

std::vector<int> select_inliers(const std::vector<Eigen::Vector3d>& points, const LeastSquaresPlane& plane,
                                double threshold_m) {
  std::vector<int> inliers;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (std::abs(plane.normal.dot(points[i] - plane.centroid)) <= threshold_m) inliers.push_back(i);
  }
  return inliers;
}

double residual_scale(const std::vector<Eigen::Vector3d>& points, const LeastSquaresPlane& plane,
                      const std::vector<int>& inliers) {
  std::vector<double> residuals_m;
  residuals_m.reserve(inliers.size());
  for (int i : inliers) residuals_m.push_back(plane.normal.dot(points[i] - plane.centroid));
  return robust_scale(std::move(residuals_m));
}

double median_in_place(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

}  // namespace

double robust_scale(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const double median = median_in_place(values);
  for (double& v : values) v = std::abs(v - median);
  return kGaussianMadScale * median_in_place(values);
}

std::optional<PlaneFrame> fit_supporting_plane(const core::TactileCloud& cloud, double min_band_m,
                                               double band_per_noise, int max_iterations) {
  // Centred before the conversion to PCL's float points, so that precision
  // does not depend on where the object sits in the world.
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : cloud.samples) mean += s.position;
  mean /= static_cast<double>(cloud.size());
  auto pcl_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl_cloud->reserve(cloud.size());
  for (const auto& s : cloud.samples) {
    points.push_back(s.position - mean);
    const Eigen::Vector3f p = points.back().cast<float>();
    pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }

  // Samples along one line (e.g. a single stroke of one finger) fit a pencil
  // of planes: there is no plane when they spread across the line by less than
  // the inlier band. Checked here, as RANSAC would only fail noisily.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += p * p.transpose();
  const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  if (spread[1] / static_cast<double>(points.size()) < min_band_m * min_band_m) {
    return std::nullopt;
  }

  auto model = std::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(pcl_cloud);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, min_band_m);
  ransac.setMaxIterations(max_iterations);
  ransac.setProbability(kRansacConfidence);
  // PCL reports every degenerate random sample (three nearly collinear
  // samples, common on stroke lines) on stderr; to RANSAC they are routine.
  const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const bool found = ransac.computeModel();
  pcl::console::setVerbosityLevel(verbosity);
  if (!found) return std::nullopt;
  pcl::Indices ransac_inliers;
  ransac.getInliers(ransac_inliers);
  if (ransac_inliers.size() < 3) return std::nullopt;

  // RANSAC's plane passes through three samples; least squares on its inliers
  // averages their noise, and re-selecting the inliers against that plane
  // removes the bias of the first selection. A band narrower than the noise
  // clips the residuals, so their scale underestimates it: each refit widens
  // the band toward band_per_noise times the scale, which converges (at 3,
  // to within 0.5 % of the noise) from any narrower start.
  std::vector<int> inliers(ransac_inliers.begin(), ransac_inliers.end());
  LeastSquaresPlane fitted = fit_least_squares(points, inliers);
  double band_m = min_band_m;
  inliers = select_inliers(points, fitted, band_m);
  if (inliers.size() < 3) return std::nullopt;
  for (int refit = 0; refit < kMaxBandRefits; ++refit) {
    fitted = fit_least_squares(points, inliers);
    const double next_band_m = std::max(min_band_m, band_per_noise * residual_scale(points, fitted, inliers));
    const bool settled = std::abs(next_band_m - band_m) <= kBandSettled * band_m;
    band_m = next_band_m;
    inliers = select_inliers(points, fitted, band_m);
    if (inliers.size() < 3) return std::nullopt;
    if (settled) break;
  }
  const double noise_sigma_m = residual_scale(points, fitted, inliers);

  Eigen::Vector3d normal = fitted.normal;
  Eigen::Vector3d sensed_normal_sum = Eigen::Vector3d::Zero();
  if (cloud.has_normals) {
    for (int i : inliers) sensed_normal_sum += cloud.samples[i].normal;
  }
  const double orientation = sensed_normal_sum.squaredNorm() > 0.0 ? normal.dot(sensed_normal_sum) : normal.z();
  if (orientation < 0.0) normal = -normal;

  PlaneFrame frame;
  frame.origin = fitted.centroid + mean;
  frame.plane.normal = normal;
  frame.plane.offset_m = -normal.dot(frame.origin);
  frame.plane.inliers = inliers.size();
  frame.plane.band_m = band_m;
  frame.plane.noise_sigma_m = noise_sigma_m;
  // Any in-plane axis will do; the one least aligned with the normal is stable.
  Eigen::Index least_aligned = 0;
  normal.cwiseAbs().minCoeff(&least_aligned);
  frame.u_axis = normal.cross(Eigen::Vector3d::Unit(least_aligned)).normalized();
  frame.v_axis = normal.cross(frame.u_axis);
  return frame;
}

}  // namespace palpate::evaluate::bump_detail
