// Seed eq. 4.4.1 and the desired contact points, on hand-made geometry.

#include "palpate/control/approach_velocity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "palpate/control/link_surface.hpp"

namespace {

using namespace palpate;

core::Contact contact_at(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  core::Contact c;
  c.position = p;
  c.normal = n.normalized();
  c.force_N = 0.5;
  return c;
}

TEST(ApproachVelocity, AveragesTheInwardNormalAndTheDirectionToTheContact) {
  // A floor contact at the origin (normal +z); p_j 0.1 m up and 0.1 m aside:
  // −n = (0, 0, −1), unit(p_i − p_j) = (−1, 0, −1)/√2.
  const core::Contact floor = contact_at(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d v = control::approach_velocity(floor, Eigen::Vector3d(0.1, 0, 0.1), 0.04);
  const Eigen::Vector3d expected =
      0.04 * (Eigen::Vector3d(0, 0, -1) + Eigen::Vector3d(-1, 0, -1) / std::sqrt(2.0)).normalized();
  EXPECT_LT((v - expected).norm(), 1e-15);
  EXPECT_NEAR(v.norm(), 0.04, 1e-15);
  // Toward the surface, and toward the contact's side.
  EXPECT_LT(v.z(), 0.0);
  EXPECT_LT(v.x(), 0.0);
}

TEST(ApproachVelocity, StraightAboveTheContactGoesStraightDown) {
  const core::Contact wall = contact_at(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d v = control::approach_velocity(wall, Eigen::Vector3d(1.05, 2, 3), 0.03);
  EXPECT_LT((v - Eigen::Vector3d(-0.03, 0, 0)).norm(), 1e-15);
  // On the contact point itself: along −n.
  const Eigen::Vector3d on = control::approach_velocity(wall, wall.position, 0.03);
  EXPECT_LT((on - Eigen::Vector3d(-0.03, 0, 0)).norm(), 1e-15);
}

TEST(ApproachVelocity, ChoosesTheClosestContact) {
  const std::vector<core::Contact> contacts = {contact_at({0, 0, 0}, {0, 0, 1}), contact_at({1, 0, 0}, {0, 0, 1}),
                                               contact_at({0.4, 0, 0}, {0, 0, 1})};
  EXPECT_EQ(control::closest_contact(contacts, {0.9, 0, 0.1}), 1);
  EXPECT_EQ(control::closest_contact(contacts, {0.3, 0, 0.5}), 2);
  EXPECT_FALSE(control::closest_contact({}, {0, 0, 0}).has_value());
}

TEST(DesiredContactPoint, PicksTheFacingFaceTowardTheDistalEnd) {
  geometry::LinkPrimitive box;
  box.link = 1;
  box.T_link_shape.translation() = Eigen::Vector3d(0, 0, 0.02);
  box.shape = geometry::Box{Eigen::Vector3d(0.02, 0.028, 0.04)};
  Eigen::Isometry3d T_world_link = Eigen::Isometry3d::Identity();
  T_world_link.translation() = Eigen::Vector3d(1, 0, 0);
  // Facing −x: the −x face, 70 % of the way to the distal (+z) end.
  const Eigen::Vector3d p = control::desired_contact_point(box, T_world_link, Eigen::Vector3d(-1, 0.2, 0), 0.7);
  EXPECT_LT((p - Eigen::Vector3d(1 - 0.01, 0, 0.02 + 0.7 * 0.02)).norm(), 1e-15);
  // Facing the distal end: the end face's centre.
  const Eigen::Vector3d end = control::desired_contact_point(box, T_world_link, Eigen::Vector3d(0, 0, 1), 0.7);
  EXPECT_LT((end - Eigen::Vector3d(1, 0, 0.04)).norm(), 1e-15);

  geometry::LinkPrimitive sphere;
  sphere.shape = geometry::Sphere{0.012};
  const Eigen::Vector3d s = control::desired_contact_point(sphere, T_world_link, Eigen::Vector3d(0, 3, 4), 0.7);
  EXPECT_LT((s - Eigen::Vector3d(1, 0.012 * 0.6, 0.012 * 0.8)).norm(), 1e-15);
}

}  // namespace
