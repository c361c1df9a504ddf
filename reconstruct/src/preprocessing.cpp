// Preprocessing with PCL: voxel grid, statistical outlier removal, moving least
// squares and normal estimation, on pcl::PointNormal (float: sub-micrometre at
// object scale).

#include "palpate/reconstruct/preprocessing.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {
namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

// Averaged normals shorter than this came from samples that disagree (both
// sides of a thin wall in one voxel): no direction is left to trust.
constexpr float kMinAveragedNormalLength = 0.1F;

Cloud::Ptr to_pcl(const core::TactileCloud& cloud, bool with_normals) {
  auto out = std::make_shared<Cloud>();
  out->reserve(cloud.size());
  for (const core::TactileSample& sample : cloud.samples) {
    pcl::PointNormal p;
    p.getVector3fMap() = sample.position.cast<float>();
    p.getNormalVector3fMap() =
        with_normals ? Eigen::Vector3f(sample.normal.normalized().cast<float>()) : Eigen::Vector3f::Zero();
    p.curvature = 0.0F;
    out->push_back(p);
  }
  return out;
}

Cloud::Ptr voxel_downsample(const Cloud::Ptr& cloud, double voxel_size_m, bool with_normals) {
  pcl::VoxelGrid<pcl::PointNormal> grid;
  grid.setInputCloud(cloud);
  const auto leaf = static_cast<float>(voxel_size_m);
  grid.setLeafSize(leaf, leaf, leaf);
  auto merged = std::make_shared<Cloud>();
  grid.filter(*merged);
  if (!with_normals) return merged;
  auto out = std::make_shared<Cloud>();
  out->reserve(merged->size());
  for (pcl::PointNormal p : merged->points) {
    const float length = p.getNormalVector3fMap().norm();
    if (length < kMinAveragedNormalLength) continue;
    p.getNormalVector3fMap() /= length;
    out->push_back(p);
  }
  return out;
}

Cloud::Ptr remove_outliers(const Cloud::Ptr& cloud, int neighbours, double std_ratio) {
  pcl::StatisticalOutlierRemoval<pcl::PointNormal> filter;
  filter.setInputCloud(cloud);
  filter.setMeanK(neighbours);
  filter.setStddevMulThresh(std_ratio);
  auto out = std::make_shared<Cloud>();
  filter.filter(*out);
  return out;
}

// MLS moves each point onto a local quadric; its normals have arbitrary sign,
// so each takes the sign of its source point's normal when there is one.
Cloud::Ptr smooth(const Cloud::Ptr& cloud, double radius_m, bool with_normals) {
  pcl::MovingLeastSquares<pcl::PointNormal, pcl::PointNormal> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  mls.setSearchRadius(radius_m);
  mls.setPolynomialOrder(2);
  mls.setComputeNormals(true);
  auto smoothed = std::make_shared<Cloud>();
  mls.process(*smoothed);
  const pcl::PointIndicesPtr sources = mls.getCorrespondingIndices();
  auto out = std::make_shared<Cloud>();
  out->reserve(smoothed->size());
  for (std::size_t i = 0; i < smoothed->size(); ++i) {
    pcl::PointNormal p = (*smoothed)[i];
    if (!p.getVector3fMap().allFinite()) continue;
    if (with_normals) {
      const Eigen::Vector3f source_normal = (*cloud)[sources->indices[i]].getNormalVector3fMap();
      const Eigen::Vector3f normal = p.getNormalVector3fMap();
      if (!normal.allFinite() || normal.norm() < kMinAveragedNormalLength) {
        p.getNormalVector3fMap() = source_normal;
      } else if (normal.dot(source_normal) < 0.0F) {
        p.getNormalVector3fMap() = -normal.normalized();
      } else {
        p.getNormalVector3fMap() = normal.normalized();
      }
    }
    out->push_back(p);
  }
  return out;
}

// PCA normals over k neighbours; points whose neighbourhood is degenerate
// (NaN normal) are dropped.
Cloud::Ptr estimate_normals(const Cloud::Ptr& cloud, int neighbours) {
  pcl::NormalEstimation<pcl::PointNormal, pcl::PointNormal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  estimation.setKSearch(std::min<int>(neighbours, static_cast<int>(cloud->size()) - 1));
  Cloud estimated = *cloud;
  estimation.compute(estimated);
  auto out = std::make_shared<Cloud>();
  out->reserve(estimated.size());
  for (const pcl::PointNormal& p : estimated.points) {
    if (p.getNormalVector3fMap().allFinite() && p.getNormalVector3fMap().norm() > kMinAveragedNormalLength) {
      out->push_back(p);
    }
  }
  return out;
}

bool every_normal_nonzero(const core::TactileCloud& cloud) {
  if (!cloud.has_normals) return false;
  for (const core::TactileSample& sample : cloud.samples) {
    if (!(sample.normal.norm() > 0.5)) return false;
  }
  return true;
}

}  // namespace

void PreprocessOptions::validate() const {
  core::require_non_negative(voxel_size_m, "PreprocessOptions::voxel_size_m");
  core::require_at_least(outlier_neighbours, 0, "PreprocessOptions::outlier_neighbours");
  core::require_positive(outlier_std_ratio, "PreprocessOptions::outlier_std_ratio");
  core::require_non_negative(mls_radius_m, "PreprocessOptions::mls_radius_m");
  core::require_at_least(normal_neighbours, 3, "PreprocessOptions::normal_neighbours");
}

OrientedPoints preprocess(const core::TactileCloud& cloud, const PreprocessOptions& options, bool need_normals,
                          const std::string& source) {
  options.validate();
  if (cloud.empty()) throw core::InputError(source, "the cloud has no points");
  if (const std::string defect = core::find_cloud_defect(cloud); !defect.empty()) {
    throw core::InputError(source, defect);
  }
  const bool cloud_normals = every_normal_nonzero(cloud);
  if (need_normals && !cloud_normals && !options.estimate_normals) {
    throw core::InputError(source,
                           "the cloud has no normals (or some are zero) and normal estimation is off "
                           "(--no-estimate-normals)");
  }

  Cloud::Ptr points = to_pcl(cloud, cloud_normals);
  if (options.voxel_size_m > 0.0) points = voxel_downsample(points, options.voxel_size_m, cloud_normals);
  if (options.outlier_neighbours > 0 && points->size() > static_cast<std::size_t>(options.outlier_neighbours)) {
    points = remove_outliers(points, options.outlier_neighbours, options.outlier_std_ratio);
  }
  if (options.mls_radius_m > 0.0 && points->size() >= 3) points = smooth(points, options.mls_radius_m, cloud_normals);

  OrientedPoints out;
  out.source = source;
  const bool estimate = need_normals && !cloud_normals && points->size() >= 3;
  if (estimate) points = estimate_normals(points, options.normal_neighbours);
  const auto n = static_cast<Eigen::Index>(points->size());
  out.points.resize(n, 3);
  if (cloud_normals || estimate) out.normals.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const pcl::PointNormal& p = (*points)[static_cast<std::size_t>(i)];
    out.points.row(i) = p.getVector3fMap().cast<double>().transpose();
    if (cloud_normals || estimate) out.normals.row(i) = p.getNormalVector3fMap().cast<double>().normalized().transpose();
  }
  if (estimate && n > 0) {
    orient_normals_consistently(out.points, out.normals, options.normal_neighbours);
    out.normals_estimated = true;
  }
  return out;
}

double average_spacing_m(const Eigen::MatrixX3d& points, int neighbours) {
  if (neighbours < 1 || points.rows() <= neighbours) {
    throw std::invalid_argument("average_spacing_m: needs more points than neighbours");
  }
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    (*cloud)[static_cast<std::size_t>(i)].getVector3fMap() = points.row(i).transpose().cast<float>();
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> indices(static_cast<std::size_t>(neighbours) + 1);
  std::vector<float> squared(static_cast<std::size_t>(neighbours) + 1);
  double sum = 0.0;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const int found = tree.nearestKSearch((*cloud)[i], neighbours + 1, indices, squared);
    double mean = 0.0;
    // The first hit is the point itself (distance 0), as in CGAL's spacing.
    for (int k = 1; k < found; ++k) mean += std::sqrt(static_cast<double>(squared[static_cast<std::size_t>(k)]));
    sum += found > 1 ? mean / (found - 1) : 0.0;
  }
  return sum / static_cast<double>(cloud->size());
}

}  // namespace palpate::reconstruct
