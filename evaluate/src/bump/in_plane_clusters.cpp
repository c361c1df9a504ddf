#include "in_plane_clusters.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace palpate::evaluate::bump_detail {

std::vector<std::vector<int>> cluster_in_plane(const std::vector<Eigen::Vector2d>& points, double tolerance_m) {
  if (points.empty()) return {};
  const double cell_m = tolerance_m / 20.0;
  std::map<std::pair<long long, long long>, int> cell_of_key;
  std::vector<std::vector<int>> cell_members;
  auto pcl_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    const std::pair key{static_cast<long long>(std::floor(p.x() / cell_m)),
                        static_cast<long long>(std::floor(p.y() / cell_m))};
    const auto [it, added] = cell_of_key.try_emplace(key, static_cast<int>(cell_members.size()));
    if (added) {
      cell_members.emplace_back();
      pcl_cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f));
    }
    cell_members[it->second].push_back(static_cast<int>(i));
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
  for (const auto& cells : found) {
    std::vector<int>& members = clusters.emplace_back();
    for (const auto cell : cells.indices)
      members.insert(members.end(), cell_members[cell].begin(), cell_members[cell].end());
    std::sort(members.begin(), members.end());
  }
  return clusters;
}

}  // namespace palpate::evaluate::bump_detail
