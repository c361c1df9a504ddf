// Trimming a surface to its points with a PCL k-d tree of the points.

#include "surface_trimming.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <memory>
#include <vector>

namespace palpate::reconstruct {

core::TriangleMesh keep_faces_near_points(const core::TriangleMesh& mesh, const Eigen::MatrixX3d& points,
                                          double max_distance_m) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    (*cloud)[static_cast<std::size_t>(i)].getVector3fMap() = points.row(i).transpose().cast<float>();
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> index(1);
  std::vector<float> squared_m2(1);
  // The tree searches in float; the distance to the point it finds is measured in double.
  const double bound_m2 = max_distance_m * max_distance_m;
  const auto near = [&](const Eigen::Vector3d& p) {
    pcl::PointXYZ query;
    query.getVector3fMap() = p.cast<float>();
    if (tree.nearestKSearch(query, 1, index, squared_m2) < 1) return false;
    return (points.row(index[0]).transpose() - p).squaredNorm() <= bound_m2;
  };

  std::vector<char> vertex_near(static_cast<std::size_t>(mesh.vertices.rows()));
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    vertex_near[static_cast<std::size_t>(v)] = near(mesh.vertices.row(v).transpose());
  }
  std::vector<Eigen::Index> kept_faces;
  kept_faces.reserve(static_cast<std::size_t>(mesh.faces.rows()));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3i corners = mesh.faces.row(f).transpose();
    if (!vertex_near[corners(0)] || !vertex_near[corners(1)] || !vertex_near[corners(2)]) continue;
    const Eigen::Vector3d centroid =
        (mesh.vertices.row(corners(0)) + mesh.vertices.row(corners(1)) + mesh.vertices.row(corners(2))).transpose() /
        3.0;
    if (near(centroid)) kept_faces.push_back(f);
  }

  core::TriangleMesh trimmed;
  std::vector<int> new_index(static_cast<std::size_t>(mesh.vertices.rows()), -1);
  int vertices = 0;
  trimmed.faces.resize(static_cast<Eigen::Index>(kept_faces.size()), 3);
  for (std::size_t k = 0; k < kept_faces.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      int& renumbered = new_index[static_cast<std::size_t>(mesh.faces(kept_faces[k], c))];
      if (renumbered < 0) renumbered = vertices++;
      trimmed.faces(static_cast<Eigen::Index>(k), c) = renumbered;
    }
  }
  trimmed.vertices.resize(vertices, 3);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const int renumbered = new_index[static_cast<std::size_t>(v)];
    if (renumbered >= 0) trimmed.vertices.row(renumbered) = mesh.vertices.row(v);
  }
  return trimmed;
}

}  // namespace palpate::reconstruct
