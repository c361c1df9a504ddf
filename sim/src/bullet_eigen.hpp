#pragma once
// Conversions between Eigen and Bullet types, private to sim/. Bullet is
// built in double precision, so they are exact.

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

static_assert(sizeof(btScalar) == 8, "palpate needs Bullet in double precision (BT_USE_DOUBLE_PRECISION)");

namespace palpate::sim {

inline btVector3 to_bullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btQuaternion to_bullet(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

inline btTransform to_bullet(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.rotation());
  return btTransform(to_bullet(q), to_bullet(Eigen::Vector3d(T.translation())));
}

inline Eigen::Isometry3d to_eigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R[r][c];
  out.translation() = to_eigen(T.getOrigin());
  return out;
}

}  // namespace palpate::sim
