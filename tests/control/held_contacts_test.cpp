// Which contacts the hand cannot take off by itself (held_contacts.hpp), on
// the shipped arm and hand: a finger pressed sideways is held while its
// abduction joint is on the limit the wall drives it onto, and free off it;
// a finger pinched between two faces is held when its only way out of both,
// sideways, is on its limit, though either face alone would let it go; the
// palm, which no hand joint moves, is always held; two links of a finger on
// one wall do not hold each other, nor do contacts on different fingers.

#include "palpate/control/held_contacts.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

class HeldContacts : public ::testing::Test {
 protected:
  HeldContacts() {
    abduction = dof("index_joint_0");
    first_hand_dof = abduction;
    q[1] = 0.5;
    q[3] = -1.0;
    for (int d = first_hand_dof; d < n; ++d) q[d] = 0.5 * (dynamics.q_lower()[d] + dynamics.q_upper()[d]);
  }

  int dof(const std::string& joint) const {
    for (int d = 0; d < n; ++d)
      if (robot.dof_joint(d).name == joint) return d;
    return -1;
  }

  /// The motion of `link`'s point p per radian of joint d, world.
  Eigen::Vector3d column(int link, const Eigen::Vector3d& p, int d) const {
    Eigen::Matrix3Xd J(3, n);
    dynamics.point_jacobian(link, p, J);
    return J.col(d);
  }

  /// A contact at `link`'s origin moved along its x axis by `along_m`, with normal `normal`.
  core::Contact contact_on(const std::string& link_name, const Eigen::Vector3d& normal, double along_m = 0.0) const {
    core::Contact contact;
    contact.link = *robot.find_link(link_name);
    const Eigen::Isometry3d T = dynamics.link_pose(contact.link);
    contact.position = T * Eigen::Vector3d(along_m, 0.0, 0.0);
    contact.normal = normal.normalized();
    contact.force_N = 0.5;
    return contact;
  }

  std::vector<bool> judge(const std::vector<core::Contact>& contacts) {
    control::HeldContacts held(first_hand_dof, n, 8);
    held.update(dynamics, contacts);
    return {held.held().begin(), held.held().end()};
  }

  void set_abduction(double q_rad) {
    q[abduction] = q_rad;
    dynamics.set_state(q, Eigen::VectorXd::Zero(n));
  }

  sim::RobotModel robot = sim::test::arm_with_hand();
  int n = robot.num_dofs();
  int abduction = -1, first_hand_dof = -1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  sim::MultibodyDynamics dynamics{robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
};

TEST_F(HeldContacts, AFingerPressedSidewaysOntoItsAbductionLimitIsHeldAndFreeOffIt) {
  ASSERT_GE(abduction, 0);
  const int tip = *robot.find_link("index_tip");
  const double upper = dynamics.q_upper()[abduction];
  for (const auto& [q_rad, held] : {std::pair{upper, true}, std::pair{upper - 0.2, false}}) {
    set_abduction(q_rad);
    const Eigen::Vector3d p = dynamics.link_pose(tip).translation();
    // The wall's normal along the way abduction toward the upper limit moves the tip.
    const core::Contact side = contact_on("index_tip", column(tip, p, abduction));
    EXPECT_EQ(judge({side}).front(), held) << "abduction at " << q_rad;
  }
}

TEST_F(HeldContacts, AFingerPinchedBetweenTwoFacesIsHeldWhenItsWayOutSidewaysIsOnItsLimit) {
  ASSERT_GE(abduction, 0);
  const int tip = *robot.find_link("index_tip");
  const double upper = dynamics.q_upper()[abduction];
  const auto pinch = [&] {
    const Eigen::Vector3d p = dynamics.link_pose(tip).translation();
    const Eigen::Vector3d sideways = column(tip, p, abduction).normalized();
    const Eigen::Vector3d curl = column(tip, p, dof("index_joint_3")).normalized();
    // One face on the pad, one on the back, both sloping so that abducting
    // toward the upper limit leaves both.
    return std::vector<core::Contact>{contact_on("index_tip", sideways + curl),
                                      contact_on("index_tip", sideways - curl)};
  };
  set_abduction(upper);
  const std::vector<core::Contact> contacts = pinch();
  EXPECT_EQ(judge(contacts), (std::vector<bool>{true, true}));
  // Either face alone lets the finger go: it curls or straightens away.
  EXPECT_FALSE(judge({contacts[0]}).front());
  EXPECT_FALSE(judge({contacts[1]}).front());

  set_abduction(upper - 0.2);
  EXPECT_EQ(judge(pinch()), (std::vector<bool>{false, false}));
}

TEST_F(HeldContacts, TwoLinksOfAFingerOnOneWallAreFreeSinceEitherLeavesWithTheOther) {
  set_abduction(dynamics.q_upper()[abduction]);
  const int tip = *robot.find_link("index_tip");
  const Eigen::Vector3d wall = column(tip, dynamics.link_pose(tip).translation(), dof("index_joint_1"));
  // Held apart (neither may move the other), the two rows would be nearly one.
  EXPECT_EQ(judge({contact_on("index_link_3", wall), contact_on("index_tip", wall)}),
            (std::vector<bool>{false, false}));
}

TEST_F(HeldContacts, ThePalmIsHeldAndFingersDoNotHoldEachOther) {
  dynamics.set_state(q, Eigen::VectorXd::Zero(n));
  const int index_tip = *robot.find_link("index_tip"), middle_tip = *robot.find_link("middle_tip");
  const auto curl_of = [&](int link, const std::string& joint) {
    return column(link, dynamics.link_pose(link).translation(), dof(joint));
  };
  const core::Contact index = contact_on("index_tip", curl_of(index_tip, "index_joint_3"));
  const core::Contact middle = contact_on("middle_tip", -curl_of(middle_tip, "middle_joint_3"));
  const core::Contact palm = contact_on("palm", Eigen::Vector3d::UnitZ());
  EXPECT_EQ(judge({index, middle, palm}), (std::vector<bool>{false, false, true}));
}

}  // namespace
