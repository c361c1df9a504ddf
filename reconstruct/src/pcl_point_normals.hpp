#pragma once
// Oriented points as the PCL cloud the PCL surface methods take (private to
// reconstruct/: PCL headers stay out of the public ones).

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>

#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

/// Positions and normals of `points` (which has normals), in single precision.
inline std::shared_ptr<pcl::PointCloud<pcl::PointNormal>> pcl_point_normals(const OrientedPoints& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  cloud->resize(static_cast<std::size_t>(points.size()));
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    pcl::PointNormal& p = (*cloud)[static_cast<std::size_t>(i)];
    p.getVector3fMap() = points.points.row(i).transpose().cast<float>();
    p.getNormalVector3fMap() = points.normals.row(i).transpose().cast<float>();
  }
  return cloud;
}

}  // namespace palpate::reconstruct
