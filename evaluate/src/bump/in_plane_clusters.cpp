#include "in_plane_clusters.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <limits>

namespace palpate::evaluate::bump_detail {

std::vector<std::vector<int>> cluster_in_plane(const std::vector<Eigen::Vector2d>& points, double tolerance_m) {
  if (points.empty()) return {};
  auto pcl_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl_cloud->reserve(points.size());
  for (const auto& p : points) {
    pcl_cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f));
  }
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(pcl_cloud);

  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(tolerance_m);
  // Every point lands in some cluster; the caller judges which are bumps.
  extraction.setMinClusterSize(1);
  extraction.setMaxClusterSize(std::numeric_limits<pcl::uindex_t>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(pcl_cloud);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);

  std::vector<std::vector<int>> clusters;
  clusters.reserve(found.size());
  for (const auto& c : found) clusters.emplace_back(c.indices.begin(), c.indices.end());
  return clusters;
}

}  // namespace palpate::evaluate::bump_detail
