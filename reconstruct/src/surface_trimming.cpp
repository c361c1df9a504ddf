// Trimming a surface to its points: a PCL k-d tree of the points, CGAL's edge
// splitting and repair of the cut.

#include "surface_trimming.hpp"

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace palpate::reconstruct {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Vertex = SurfaceMesh::Vertex_index;
using Face = SurfaceMesh::Face_index;
using Edge = SurfaceMesh::Edge_index;

// Each round splits the long edges the cut crosses; the fans that makes are
// crossed in turn along shorter edges, so a few rounds bring a face of tens
// of spacings down to edge_m.
constexpr int kSplitRounds = 6;

class PointProximity {
 public:
  PointProximity(const Eigen::MatrixX3d& points, double max_distance_m)
      : points_(points), bound_m2_(max_distance_m * max_distance_m) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->resize(static_cast<std::size_t>(points.rows()));
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      (*cloud)[static_cast<std::size_t>(i)].getVector3fMap() = points.row(i).transpose().cast<float>();
    }
    tree_.setInputCloud(cloud);
  }

  /// Whether a point lies within the bound of `p`. The tree searches in float;
  /// the distance to the point it finds is measured in double.
  bool near(const Kernel::Point_3& p) {
    pcl::PointXYZ query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    if (tree_.nearestKSearch(query, 1, index_, squared_m2_) < 1) return false;
    const Eigen::Vector3d found = points_.row(index_[0]).transpose();
    return (found - Eigen::Vector3d(p.x(), p.y(), p.z())).squaredNorm() <= bound_m2_;
  }

 private:
  const Eigen::MatrixX3d& points_;
  double bound_m2_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  std::vector<int> index_ = std::vector<int>(1);
  std::vector<float> squared_m2_ = std::vector<float>(1);
};

}  // namespace

void trim_to_points(SurfaceMesh& mesh, const Eigen::MatrixX3d& points, double max_distance_m, double edge_m) {
  PointProximity proximity(points, max_distance_m);
  // -1: not measured yet (vertices the splits add start so).
  auto vertex_near = mesh.add_property_map<Vertex, signed char>("v:palpate_near", -1).first;
  const auto near = [&](Vertex v) {
    if (vertex_near[v] < 0) vertex_near[v] = proximity.near(mesh.point(v)) ? 1 : 0;
    return vertex_near[v] == 1;
  };
  const auto near_corners = [&](Face f) {
    int count = 0;
    for (const Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) count += near(v) ? 1 : 0;
    return count;
  };

  // The cut crosses the edges with a near and a far end: split those of the
  // faces with one or two near corners. (A face whose corners are all near but
  // whose centroid is not spans a gap between the points, and goes whole.)
  for (int round = 0; round < kSplitRounds; ++round) {
    std::vector<Edge> long_edges;
    for (const Face f : mesh.faces()) {
      const int corners = near_corners(f);
      if (corners == 0 || corners == 3) continue;
      for (const auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        if (near(mesh.source(h)) == near(mesh.target(h))) continue;
        if (CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))) > edge_m * edge_m) {
          long_edges.push_back(mesh.edge(h));
        }
      }
    }
    if (long_edges.empty()) break;
    std::sort(long_edges.begin(), long_edges.end());
    long_edges.erase(std::unique(long_edges.begin(), long_edges.end()), long_edges.end());
    PMP::split_long_edges(long_edges, edge_m, mesh);
  }

  std::vector<Face> cut;
  for (const Face f : mesh.faces()) {
    bool kept = near_corners(f) == 3;
    if (kept) {
      const auto h = mesh.halfedge(f);
      kept = proximity.near(CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                           mesh.point(mesh.target(mesh.next(h)))));
    }
    if (!kept) cut.push_back(f);
  }
  for (const Face f : cut) CGAL::Euler::remove_face(mesh.halfedge(f), mesh);
  PMP::duplicate_non_manifold_vertices(mesh);
  mesh.remove_property_map(vertex_near);
  mesh.collect_garbage();
}

}  // namespace palpate::reconstruct
