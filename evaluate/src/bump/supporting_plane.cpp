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
#include <cmath>
#include <vector>

namespace palpate::evaluate::bump_detail {
namespace {

// RANSAC stops once a plane with more support is this unlikely to exist.
constexpr double kRansacConfidence = 0.999;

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

}  // namespace

std::optional<PlaneFrame> fit_supporting_plane(const core::TactileCloud& cloud, double distance_threshold_m,
                                               int max_iterations) {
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
  if (spread[1] / static_cast<double>(points.size()) < distance_threshold_m * distance_threshold_m) {
    return std::nullopt;
  }

  auto model = std::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(pcl_cloud);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, distance_threshold_m);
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
  // removes the bias of the first selection.
  std::vector<int> inliers(ransac_inliers.begin(), ransac_inliers.end());
  LeastSquaresPlane fitted = fit_least_squares(points, inliers);
  inliers = select_inliers(points, fitted, distance_threshold_m);
  if (inliers.size() < 3) return std::nullopt;
  fitted = fit_least_squares(points, inliers);
  inliers = select_inliers(points, fitted, distance_threshold_m);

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
  // Any in-plane axis will do; the one least aligned with the normal is stable.
  Eigen::Index least_aligned = 0;
  normal.cwiseAbs().minCoeff(&least_aligned);
  frame.u_axis = normal.cross(Eigen::Vector3d::Unit(least_aligned)).normalized();
  frame.v_axis = normal.cross(frame.u_axis);
  return frame;
}

}  // namespace palpate::evaluate::bump_detail
