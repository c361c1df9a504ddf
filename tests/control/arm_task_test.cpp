// The arm task's early end on touch (Exp 2: descend until the fingers touch):
// it waits for every group, stops the commanded frame where it is, and
// shifts the later references by the descent not made. Its posture term
// moves only the redundant elbow: it puts no wrench on the palm. Its surface
// following backs the palm's target away from contacts pressing harder than
// the limit, and lets it return once they do not; a contact the hand cannot
// relieve (the palm) presses too hard from the lower held limit. A jam above
// the hard limit makes the hand retreat and abandon the reference; a strike
// does not; a reference that ends on a retreat ends where the hand backed
// off to, as a touch ends it. A
// descent until facing stops only on what lies under the hand's front; a
// reference the palm cannot settle into ends after the settle timeout; a
// stroke that runs off the surface ends its off-contact length on. Its
// torque driving an arm joint onto a near limit fades to zero at the limit.

#include "palpate/control/arm_task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

core::Contact contact_on(int link) {
  core::Contact contact;
  contact.link = link;
  contact.force_N = 0.5;
  return contact;
}

control::ArmReference reference_at(const Eigen::Isometry3d& T_world_palm, std::vector<std::vector<int>> until_touching = {}) {
  control::ArmReference reference;
  reference.T_world_palm = T_world_palm;
  reference.until_touching = std::move(until_touching);
  return reference;
}

/// A descent 10 cm down from `start` that the first retreat ends.
control::ArmReference descent_ending_on_retreat(const Eigen::Isometry3d& start) {
  control::ArmReference down = reference_at(start);
  down.T_world_palm.translation().z() -= 0.1;
  down.ends_on_retreat = true;
  return down;
}

/// The arm bent at its shoulder and elbow, the hand straight.
Eigen::VectorXd bent_arm(const sim::RobotModel& robot) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_dofs());
  q[1] = 0.5;
  q[3] = -1.0;
  return q;
}

/// The test arm and hand standing still in the bent-arm posture, which is
/// also the layout's rest posture.
class ArmTask : public ::testing::Test {
 protected:
  ArmTask() { dynamics.set_state(q, Eigen::VectorXd::Zero(n)); }

  sim::RobotModel robot = sim::test::arm_with_hand();
  int n = robot.num_dofs();
  Eigen::VectorXd q = bent_arm(robot);
  sim::MultibodyDynamics dynamics{robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
  control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);

  /// One 1 ms tick of `task` at t_s, with the torques into tau and B.
  void step(control::ArmTask& task, const std::vector<core::Contact>& contacts) {
    task.compute(dynamics, contacts, t_s, tau, B);
    t_s += 1e-3;
  }
  double t_s = 0.0;
  Eigen::VectorXd tau = Eigen::VectorXd(n);
  Eigen::MatrixXd B = Eigen::MatrixXd(n, n);
};

TEST_F(ArmTask, UntilTouchingStopsTheDescentAndShiftsLaterReferences) {
  const int finger_a = layout.tactile_surfaces[1].link, finger_b = layout.tactile_surfaces[2].link;

  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference above = reference_at(start);
  control::ArmReference down = reference_at(start, {{finger_a}, {finger_b}});
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmReference aside = down;
  aside.until_touching.clear();
  aside.T_world_palm.translation().x() += 0.05;
  control::ArmTaskOptions options;
  options.speed_m_s = 0.02;
  control::ArmTask task(options, {above, down, aside}, layout.palm_link, layout.first_hand_dof, q);

  auto tick = [&](const std::vector<core::Contact>& contacts) { step(task, contacts); };
  for (int i = 0; i < 500; ++i) tick({});
  ASSERT_EQ(task.reference_index(), 1);
  const double z_descending = task.commanded().translation().z();
  EXPECT_NEAR(z_descending, start.translation().z() - 0.01, 1e-4);

  // One finger touching is not enough.
  for (int i = 0; i < 10; ++i) tick({contact_on(finger_a)});
  EXPECT_EQ(task.reference_index(), 1);
  EXPECT_LT(task.commanded().translation().z(), z_descending);

  tick({contact_on(finger_b), contact_on(finger_a)});
  EXPECT_EQ(task.reference_index(), 2);
  const Eigen::Vector3d p_stop = task.commanded().translation();
  for (int i = 0; i < 1000; ++i) tick({});
  const Eigen::Vector3d p_after = task.commanded().translation();
  EXPECT_NEAR(p_after.z(), p_stop.z(), 1e-9);  // no further descent toward the unshifted 'aside'
  EXPECT_NEAR(p_after.x() - p_stop.x(), 0.02, 1e-6);
  EXPECT_NEAR(p_after.y(), p_stop.y(), 1e-9);
}

TEST_F(ArmTask, ADescentUntilFacingGoesOnPastWallsAndRimsAndStopsOnWhatItsFrontMeets) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference down = reference_at(start, {{finger}});
  down.T_world_palm.translation().z() -= 0.1;
  down.until_facing = -Eigen::Vector3d::UnitZ();
  down.front_depth_m = 0.02;  // the front: the palm's origin (p_palm_front zero)
  control::ArmReference after = reference_at(start);
  control::ArmTask task(control::ArmTaskOptions{}, {down, after}, layout.palm_link, layout.first_hand_dof, q);

  auto tick = [&](const std::vector<core::Contact>& contacts) { step(task, contacts); };
  const auto touching = [&](const Eigen::Vector3d& normal, double above_front_m) {
    core::Contact contact = contact_on(finger);
    contact.normal = normal;
    contact.position = start.translation() + Eigen::Vector3d(0, 0, above_front_m);
    return contact;
  };
  for (int i = 0; i < 100; ++i) tick({});
  // A wall beside the finger and a rim's top well behind the front do not end it.
  for (int i = 0; i < 100; ++i) tick({touching(Eigen::Vector3d::UnitX(), 0.0)});
  EXPECT_EQ(task.reference_index(), 0);
  for (int i = 0; i < 100; ++i) tick({touching(Eigen::Vector3d::UnitZ(), 0.05)});
  EXPECT_EQ(task.reference_index(), 0);
  // A floor 40 degrees off level at the front does.
  tick({touching(Eigen::Vector3d(std::sin(0.7), 0, std::cos(0.7)), 0.01)});
  EXPECT_EQ(task.reference_index(), 1);
}

/// Gives `batches` references, one batch per call, then none; records what it hears.
class ScriptedSource : public control::ReferenceSource {
 public:
  explicit ScriptedSource(std::vector<std::vector<control::ArmReference>> batches) : batches_(std::move(batches)) {}
  void reference_ended(int index, control::ReferenceEnd end, double) override { ends.emplace_back(index, end); }
  std::vector<control::ArmReference> next_references(double, const Eigen::Isometry3d&) override {
    ++asked;
    if (batches_.empty()) return {};
    std::vector<control::ArmReference> batch = std::move(batches_.front());
    batches_.erase(batches_.begin());
    return batch;
  }
  std::vector<std::pair<int, control::ReferenceEnd>> ends;
  int asked = 0;

 private:
  std::vector<std::vector<control::ArmReference>> batches_;
};

TEST_F(ArmTask, AReferenceThePalmCannotSettleIntoEndsAfterTheSettleTimeout) {
  // No physics moves the palm here: the commanded frame arrives 5 cm off it
  // after 2.5 s, and the palm never gets there.
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference away = reference_at(start);
  away.T_world_palm.translation().x() += 0.05;
  control::ArmTaskOptions options;
  options.speed_m_s = 0.02;
  options.settle_timeout_s = 0.5;
  ScriptedSource source({{reference_at(start)}});
  control::ArmTask task(options, {away}, layout.palm_link, layout.first_hand_dof, q, &source);

  while (task.reference_index() == 0 && t_s < 5.0) step(task, {});
  ASSERT_EQ(source.ends.size(), 1u);
  EXPECT_EQ(source.ends[0], std::make_pair(0, control::ReferenceEnd::timed_out));
  EXPECT_NEAR(t_s, 3.0, 0.01) << "2.5 s to arrive, then 0.5 s to settle; the timeout is 15 s";
}

TEST_F(ArmTask, ASourceExtendsTheReferencesWhenTheLastEndsAndHearsHowEachEnded) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference down = reference_at(start, {{finger}});
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmReference aside = reference_at(start);
  aside.T_world_palm.translation().x() += 0.002;
  ScriptedSource source({{aside}});
  control::ArmTaskOptions options;
  options.timeout_s = 0.5;
  control::ArmTask task(options, {down}, layout.palm_link, layout.first_hand_dof, q, &source);

  auto tick = [&](const std::vector<core::Contact>& contacts) { step(task, contacts); };
  for (int i = 0; i < 100; ++i) tick({});
  EXPECT_EQ(task.reference_index(), 0);
  EXPECT_EQ(source.asked, 0);
  // The only reference, touched, ends: without a source it would be held.
  tick({contact_on(finger)});
  ASSERT_EQ(task.reference_index(), 1);
  ASSERT_EQ(source.ends.size(), 1u);
  EXPECT_EQ(source.ends[0], std::make_pair(0, control::ReferenceEnd::touched));
  // The source's reference is where the source put it: not shifted by the descent not made.
  for (int i = 0; i < 400; ++i) tick({});
  EXPECT_NEAR(task.commanded().translation().z(), start.translation().z(), 1e-9);
  EXPECT_NEAR(task.commanded().translation().x(), start.translation().x() + 0.002, 1e-9);
  // The palm (which no physics moves here) is within tolerance of it: it
  // arrives; the source, asked again, has no more: the task holds and does
  // not ask again.
  for (int i = 0; i < 1000; ++i) tick({});
  EXPECT_EQ(task.reference_index(), 1);
  EXPECT_EQ(source.asked, 2);
  ASSERT_EQ(source.ends.size(), 2u);
  EXPECT_EQ(source.ends[1], std::make_pair(1, control::ReferenceEnd::arrived));
}

TEST_F(ArmTask, AStrokeEndsWhereItHasGoneItsOffContactLengthTouchingNothing) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference stroke = reference_at(start);
  stroke.T_world_palm.translation().x() += 0.1;
  stroke.ends_off_contact_m = 0.02;
  ScriptedSource source({{reference_at(start)}});
  control::ArmTaskOptions options;
  options.speed_m_s = 0.05;
  control::ArmTask task(options, {stroke}, layout.palm_link, layout.first_hand_dof, q, &source);

  const auto travelled_m = [&] { return task.commanded().translation().x() - start.translation().x(); };
  // Touching for 4 cm (the first tick puts the commanded frame on the
  // palm), a gap of 1.5 cm (a groove: the stroke goes on), touching again to 7 cm.
  step(task, {contact_on(finger)});
  while (travelled_m() < 0.04) step(task, {contact_on(finger)});
  while (travelled_m() < 0.055) step(task, {});
  while (travelled_m() < 0.07) step(task, {contact_on(finger)});
  ASSERT_EQ(task.reference_index(), 0);
  EXPECT_TRUE(source.ends.empty());
  // Off the surface: it ends 2 cm further on, not at its end 3 cm away.
  while (task.reference_index() == 0 && t_s < 5.0) step(task, {});
  ASSERT_EQ(source.ends.size(), 1u);
  EXPECT_EQ(source.ends[0], std::make_pair(0, control::ReferenceEnd::left_contact));
  EXPECT_NEAR(travelled_m(), 0.09, 0.002);
}

TEST_F(ArmTask, TheTorqueDrivingAJointOntoItsLimitFadesToZeroThere) {
  const int wrist = layout.first_hand_dof - 1;
  const double upper = dynamics.q_upper()[wrist];
  const control::ArmTaskOptions options;
  // The wrist `room_rad` short of its upper limit, the reference the palm
  // turned `turn_rad` further about the wrist, the posture where it is (so
  // that only the palm's rotation drives it): the task's torque on it.
  const auto wrist_torque = [&](double room_rad, double turn_rad) {
    Eigen::VectorXd at = q, turned = q;
    at[wrist] = turned[wrist] = upper - room_rad;
    turned[wrist] += turn_rad;
    dynamics.set_state(turned, Eigen::VectorXd::Zero(n));
    const Eigen::Isometry3d T_world_turned = dynamics.link_pose(layout.palm_link);
    dynamics.set_state(at, Eigen::VectorXd::Zero(n));
    control::ArmTask task(options, {reference_at(T_world_turned)}, layout.palm_link, layout.first_hand_dof, at);
    Eigen::VectorXd torque(n);
    Eigen::MatrixXd damping(n, n);
    // Half a second: the commanded frame gets to the reference (angular speed 1 rad/s by default).
    for (int k = 0; k < 500; ++k) task.compute(dynamics, {}, 1e-3 * k, torque, damping);
    return torque[wrist];
  };
  const double far = wrist_torque(0.3, 0.2);
  ASSERT_GT(far, 1.0) << "the task turns the wrist toward its limit";
  EXPECT_NEAR(wrist_torque(0.5 * options.limit_fade_rad, 0.2) / far, 0.5, 0.05);
  EXPECT_NEAR(wrist_torque(0.0, 0.2), 0.0, 1e-12);
  // Away from the limit it is not faded.
  EXPECT_NEAR(wrist_torque(0.0, -0.2) / -far, 1.0, 0.05);
}

TEST_F(ArmTask, PostureTermPutsNoWrenchOnThePalm) {
  const Eigen::VectorXd rest = q;
  Eigen::VectorXd turned = rest;
  turned.head(7) += Eigen::VectorXd::LinSpaced(7, 0.3, -0.3);  // the turned hand's arm, far from rest
  dynamics.set_state(turned, Eigen::VectorXd::Zero(n));
  const int a = layout.first_hand_dof;
  ASSERT_EQ(a, 7);

  // At the first tick the commanded frame is the palm's own: only the posture acts.
  control::ArmTaskOptions options;
  options.posture_stiffness_N_m_rad = 5.0;
  control::ArmTask task(options, {reference_at(dynamics.link_pose(layout.palm_link))}, layout.palm_link, a, rest);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd B(n, n);
  task.compute(dynamics, {}, 0.0, tau, B);

  Eigen::Matrix3Xd J_v(3, n), J_w(3, n), J_p(3, n), difference(3, n);
  dynamics.point_jacobian(layout.palm_link, dynamics.link_pose(layout.palm_link).translation(), J_v);
  control::angular_jacobian(dynamics, layout.palm_link, J_w, J_p, difference);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_palm(6, a);
  J_palm << J_v.leftCols(a), J_w.leftCols(a);
  // The palm wrench equivalent to τ is (J Jᵀ)⁻¹ J τ: zero iff J τ is.
  const Eigen::VectorXd tau_posture = tau.head(a);
  EXPECT_GT(tau_posture.norm(), 0.05);  // the elbow is still pulled toward rest
  EXPECT_LT((J_palm * tau_posture).norm(), 1e-6 * J_palm.norm() * tau_posture.norm());
  const Eigen::VectorXd unprojected = options.posture_stiffness_N_m_rad * (rest - turned).head(a);
  EXPECT_GT((J_palm * unprojected).norm(), 0.1 * J_palm.norm() * unprojected.norm());  // the test can fail
  // The posture damping is projected alike: it resists no palm motion.
  const Eigen::MatrixXd B_palm_free = B.topLeftCorner(a, a) -
                                      options.damping_N_s_m * J_v.leftCols(a).transpose() * J_v.leftCols(a) -
                                      options.rotational_damping_N_m_s_rad * J_w.leftCols(a).transpose() * J_w.leftCols(a);
  EXPECT_LT((B_palm_free * J_palm.transpose()).norm(), 1e-6 * options.posture_damping_N_m_s_rad * J_palm.norm());
}

TEST_F(ArmTask, SurfaceFollowingBacksAwayFromContactsThatPressTooHardAndThenReturns) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);

  control::ArmTaskOptions options;
  options.guard.soft_limit_N = 1.0;
  options.guard.admittance_m_s_N = 0.1;
  options.guard.relax_time_s = 0.5;
  options.guard.hard_limit_N = 0.0;  // no retreat: this test is the soft limit's
  options.guard.held_soft_limit_N = 0.0;  // every contact at the soft limit (the next test is the held one's)
  control::ArmTask task(options, {reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  control::ArmTaskOptions off = options;
  off.guard.soft_limit_N = 0.0;
  control::ArmTask fixed(off, {reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  Eigen::VectorXd tau(n), tau_fixed(n);
  Eigen::MatrixXd B(n, n);

  // Two contacts: one at 3 N (2 N over the limit) on a surface facing +z
  // and -y, one at 0.5 N that adds nothing.
  core::Contact hard = contact_on(finger), light = contact_on(finger);
  hard.force_N = 3.0;
  hard.normal = Eigen::Vector3d(0.0, -1.0, 1.0).normalized();
  light.normal = Eigen::Vector3d::UnitX();
  const std::vector<core::Contact> pressing{hard, light};
  double t_s = 0.0;
  for (int i = 0; i <= 100; ++i, t_s += 1e-3) {
    task.compute(dynamics, pressing, t_s, tau, B);
    fixed.compute(dynamics, pressing, t_s, tau_fixed, B);
  }
  // 100 ticks of 1 ms at 0.1 m/s per newton of the 2 N excess: 20 mm along the hard contact's normal.
  EXPECT_NEAR((task.surface_offset() - 0.02 * hard.normal).norm(), 0.0, 1e-12);
  EXPECT_EQ(fixed.surface_offset().norm(), 0.0);
  // The palm is pulled along the offset: the difference of the torques is Jᵀ K offset.
  Eigen::Matrix3Xd J_v(3, n);
  dynamics.point_jacobian(layout.palm_link, start.translation(), J_v);
  J_v.rightCols(n - layout.first_hand_dof).setZero();
  const Eigen::VectorXd expected = J_v.transpose() * (options.stiffness_N_m * task.surface_offset());
  EXPECT_NEAR((tau - tau_fixed - expected).norm(), 0.0, 1e-9 * expected.norm());

  // Without excess the offset relaxes with its time constant.
  const Eigen::Vector3d offset = task.surface_offset();
  const std::vector<core::Contact> gentle{light};
  for (int i = 0; i < 500; ++i, t_s += 1e-3) task.compute(dynamics, gentle, t_s, tau, B);
  EXPECT_NEAR((task.surface_offset() - std::exp(-1.0) * offset).norm(), 0.0, 1e-12);
}

TEST_F(ArmTask, AContactTheHandCannotRelieveYieldsFromTheHeldLimit) {
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmTaskOptions options;
  options.guard.soft_limit_N = 1.0;
  options.guard.held_soft_limit_N = 0.6;
  options.guard.admittance_m_s_N = 0.1;
  options.guard.hard_limit_N = 0.0;
  // 0.8 N: above the held limit, under the soft one. On the palm, which no
  // hand joint moves; on a fingertip pressed where its own joints push it out.
  const auto pressed = [&](const std::string& link_name, const std::string& joint) {
    core::Contact contact = contact_on(*robot.find_link(link_name));
    contact.position = dynamics.link_pose(contact.link).translation();
    contact.normal = Eigen::Vector3d::UnitX();
    if (!joint.empty()) {
      Eigen::Matrix3Xd J(3, n);
      dynamics.point_jacobian(contact.link, contact.position, J);
      for (int d = 0; d < n; ++d)
        if (robot.dof_joint(d).name == joint) contact.normal = J.col(d).normalized();
    }
    contact.force_N = 0.8;
    return contact;
  };
  for (const auto& [contact, held] : {std::pair{pressed("palm", ""), true},
                                      std::pair{pressed("index_tip", "index_joint_2"), false}}) {
    control::ArmTask task(options, {reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
    t_s = 0.0;
    for (int i = 0; i <= 100; ++i) step(task, {contact});
    // 100 ticks of 1 ms at 0.1 m/s per newton of the 0.2 N over the held limit: 2 mm.
    const Eigen::Vector3d expected = held ? Eigen::Vector3d(0.002 * contact.normal) : Eigen::Vector3d::Zero();
    EXPECT_NEAR((task.surface_offset() - expected).norm(), 0.0, 1e-12) << robot.links[contact.link].name;
  }
}

TEST_F(ArmTask, AJamAboveTheHardLimitRetreatsAlongTheNormalAndMovesOnAStrikeDoesNot) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference down = reference_at(start);  // 5 s away at the default speed
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmReference away = reference_at(start);
  away.T_world_palm.translation().x() += 0.05;
  control::ArmTaskOptions options;
  options.guard.soft_limit_N = 0.0;  // this test is the hard limit's
  options.guard.retreats_to_abandon = 1;
  const control::ForceGuardOptions& guard = options.guard;
  control::ArmTask task(options, {down, away}, layout.palm_link, layout.first_hand_dof, q);
  const auto tick = [&](const std::vector<core::Contact>& contacts) { step(task, contacts); };
  core::Contact pressing = contact_on(finger);
  pressing.normal = Eigen::Vector3d(0.0, 1.0, 1.0).normalized();

  // A strike: one step far above the limit, then the contact settles.
  tick({});
  pressing.force_N = 10.0;
  tick({pressing});
  pressing.force_N = 0.5;
  for (int i = 0; i < 20; ++i) tick({pressing});
  EXPECT_TRUE(task.events().empty());
  EXPECT_EQ(task.reference_index(), 0);

  // A contact hammering a step in three (a jam, the spheres' fingertip): the
  // hand retreats once it has been above the limit for hold_s within the window.
  int blows = 0;
  for (int i = 0; i < 30 && task.events().empty(); ++i) {
    pressing.force_N = i % 3 == 0 ? 5.0 : 0.6;
    blows += i % 3 == 0;
    tick({pressing});
  }
  const Eigen::Vector3d before = task.commanded().translation();
  ASSERT_EQ(task.events().size(), 1U);
  EXPECT_EQ(blows, static_cast<int>(std::round(guard.hold_s / 1e-3)));
  const control::ArmEvent& event = task.events().front();
  EXPECT_EQ(event.kind, control::ArmEvent::Kind::retreat);
  EXPECT_EQ(event.link, finger);
  EXPECT_DOUBLE_EQ(event.force_N, 5.0);

  // It backs away along the contact's normal at the retreat speed while the
  // contact still presses, and stays on the reference...
  pressing.force_N = 1.0;
  for (int i = 0; i < 100; ++i) tick({pressing});
  const Eigen::Vector3d retreat = task.commanded().translation() - before;
  EXPECT_NEAR(retreat.normalized().dot(pressing.normal), 1.0, 1e-12);
  EXPECT_NEAR(retreat.norm(), guard.retreat_speed_m_s * 0.1, 1e-12);
  EXPECT_EQ(task.reference_index(), 0);
  // ... until nothing has pressed above release_N for a whole window: then it
  // abandons the reference for the next, which stays where the scene put it.
  pressing.force_N = 0.3;
  for (int i = 0; i < 20; ++i) tick({pressing});
  EXPECT_EQ(task.reference_index(), 1);
  for (int i = 0; i < 10000; ++i) tick({});
  EXPECT_NEAR((task.commanded().translation() - away.T_world_palm.translation()).norm(), 0.0, 1e-9);
  EXPECT_EQ(task.events().size(), 1U);
}

TEST_F(ArmTask, APinchRetreatsAlongThePinchedWallTowardThePalm) {
  // A finger hooked over a thin rim below the palm: its distal link presses
  // the wall's inside, its tip the outside, with opposite normals; a third
  // link presses lightly beside. Backing along what is left of the normals
  // (the light contact's −x) would drag the hook along the rim.
  const int distal = layout.tactile_surfaces[1].link, tip = layout.tactile_surfaces[2].link,
            other = layout.tactile_surfaces[3].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference down = reference_at(start);
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmTaskOptions options;
  options.guard.soft_limit_N = 0.0;  // this test is the hard limit's
  control::ArmTask task(options, {down}, layout.palm_link, layout.first_hand_dof, q);
  core::Contact inside = contact_on(distal), outside = contact_on(tip), beside = contact_on(other);
  const Eigen::Vector3d rim = start.translation() - Eigen::Vector3d(0.0, 0.0, 0.1);
  inside.position = rim;
  outside.position = rim + Eigen::Vector3d(0.0, 0.005, 0.0);
  beside.position = rim + Eigen::Vector3d(0.03, 0.0, 0.0);
  inside.normal = Eigen::Vector3d(0.0, -1.0, 0.0);
  outside.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
  beside.normal = Eigen::Vector3d(-1.0, 0.0, 0.0);
  inside.force_N = 5.0;
  outside.force_N = 4.5;
  beside.force_N = 0.6;
  for (int i = 0; i < 10 && task.events().empty(); ++i) step(task, {inside, outside, beside});
  ASSERT_EQ(task.events().size(), 1U);
  ASSERT_EQ(task.events().front().kind, control::ArmEvent::Kind::retreat);
  const Eigen::Vector3d before = task.commanded().translation();
  for (int i = 0; i < 100; ++i) step(task, {inside, outside, beside});
  const Eigen::Vector3d retreat = task.commanded().translation() - before;
  // Up the wall, toward the palm above the rim.
  EXPECT_NEAR(retreat.normalized().dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-9);
  EXPECT_NEAR(retreat.norm(), options.guard.retreat_speed_m_s * 0.1, 1e-9);
}

TEST_F(ArmTask, ARetreatEndsAfterItsLongestDistanceEvenWhenThePressingGoesOn) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmTaskOptions options;
  options.guard.retreats_to_abandon = 1;
  control::ArmReference down = reference_at(start);
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmTask task(options, {down, reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd B(n, n);
  core::Contact pressing = contact_on(finger);
  pressing.normal = Eigen::Vector3d::UnitZ();
  pressing.force_N = 5.0;
  double t_s = 0.0;
  for (int i = 0; i < 2000 && task.reference_index() == 0; ++i, t_s += 1e-3)
    task.compute(dynamics, {&pressing, 1}, t_s, tau, B);
  ASSERT_EQ(task.events().size(), 2U);
  // The first event is the soft limit's yield, then the retreat.
  EXPECT_EQ(task.events().front().kind, control::ArmEvent::Kind::yield);
  EXPECT_EQ(task.events()[1].kind, control::ArmEvent::Kind::retreat);
  EXPECT_EQ(task.reference_index(), 1);
  // Up along the normal by the longest retreat, from where the descent had got
  // to (and one tick toward the next reference, on the tick the retreat ended).
  const double descended_m = options.speed_m_s * (task.events()[1].t_s - 1e-3);
  EXPECT_NEAR(task.commanded().translation().z() - start.translation().z(),
              options.guard.max_retreat_m - descended_m - options.speed_m_s * 1e-3, 1e-9);
}

TEST_F(ArmTask, ByDefaultARetreatResumesTheReferenceFromWhereTheHandBackedOff) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference down = reference_at(start);
  down.T_world_palm.translation().z() -= 0.1;
  control::ArmTaskOptions options;
  ASSERT_EQ(options.guard.retreats_to_abandon, 0);
  options.guard.resume_speed_fraction = 0.25;
  control::ArmTask task(options, {down, reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd B(n, n);
  core::Contact pressing = contact_on(finger);
  pressing.normal = Eigen::Vector3d::UnitZ();
  pressing.force_N = 5.0;
  double t_s = 0.0;
  for (int i = 0; i < 200; ++i, t_s += 1e-3) task.compute(dynamics, {&pressing, 1}, t_s, tau, B);
  const double backed_off_z = task.commanded().translation().z();
  EXPECT_GT(backed_off_z, start.translation().z());
  // Released: the descent goes on toward the same reference, slower for
  // twice the distance backed off, then at full speed. (For the hold window
  // it takes to release, the first 10 ms, it still backs off.)
  for (int i = 0; i < 10; ++i, t_s += 1e-3) task.compute(dynamics, {}, t_s, tau, B);
  const double released_z = task.commanded().translation().z();
  const double slow_speed_m_s = options.guard.resume_speed_fraction * options.speed_m_s;
  for (int i = 0; i < 100; ++i, t_s += 1e-3) task.compute(dynamics, {}, t_s, tau, B);
  EXPECT_NEAR(released_z - task.commanded().translation().z(), slow_speed_m_s * 0.1, 1e-9);
  EXPECT_EQ(task.reference_index(), 0);
  // Past twice the distance backed off (about 2 × 10 mm here, 4 s slowly), full speed again.
  for (int i = 0; i < 6000; ++i, t_s += 1e-3) task.compute(dynamics, {}, t_s, tau, B);
  EXPECT_GT(released_z - task.commanded().translation().z(), slow_speed_m_s * 6.1 + 0.01);
}

TEST_F(ArmTask, AReferenceThatEndsOnRetreatEndsWhereTheHandBackedOffAndShiftsTheRest) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  // A descent that a retreat ends, and a press 3 cm beyond it (held there).
  const control::ArmReference down = descent_ending_on_retreat(start);
  control::ArmReference press = reference_at(start);
  press.T_world_palm.translation().z() -= 0.13;
  press.wait_s = 100.0;
  control::ArmTaskOptions options;
  ASSERT_EQ(options.guard.retreats_to_abandon, 0) << "by default a retreat would resume the descent";
  control::ArmTask task(options, {down, press, reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  core::Contact pressing = contact_on(finger);
  pressing.normal = Eigen::Vector3d::UnitZ();
  pressing.force_N = 5.0;
  for (int i = 0; i < 200; ++i) step(task, {pressing});
  ASSERT_FALSE(task.events().empty());
  EXPECT_EQ(task.events().back().kind, control::ArmEvent::Kind::retreat);
  EXPECT_EQ(task.reference_index(), 0);
  // Released, the retreat ends, and with it the descent: on to the press,
  // which has moved with what the descent did not make.
  int ticks = 0;
  while (task.reference_index() == 0 && ticks++ < 100) step(task, {});
  ASSERT_EQ(task.reference_index(), 1);
  const double ended_z = task.commanded().translation().z();
  EXPECT_GT(ended_z, down.T_world_palm.translation().z() + 0.05);
  for (int i = 0; i < 3000; ++i) step(task, {});
  EXPECT_EQ(task.reference_index(), 1);
  // (The tick the descent ended on already moved one tick toward the press.)
  EXPECT_NEAR(task.commanded().translation().z(), ended_z - 0.03 + options.speed_m_s * 1e-3, 1e-9);
}

TEST_F(ArmTask, AReferenceThatEndsOnRetreatKeepsWhatTheSoftLimitYielded) {
  const int finger = layout.tactile_surfaces[1].link;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  // A descent that a retreat ends, then a wait where it ended.
  const control::ArmReference down = descent_ending_on_retreat(start);
  control::ArmReference hold = reference_at(start);
  hold.T_world_palm = down.T_world_palm;
  hold.wait_s = 100.0;
  control::ArmTaskOptions options;
  ASSERT_GT(options.guard.soft_limit_N, 0.0);
  control::ArmTask task(options, {down, hold, reference_at(start)}, layout.palm_link, layout.first_hand_dof, q);
  core::Contact pressing = contact_on(finger);
  pressing.normal = Eigen::Vector3d::UnitZ();
  pressing.force_N = 1.5;  // above the soft limit, under the hard one: the target yields
  for (int i = 0; i < 100; ++i) step(task, {pressing});
  ASSERT_GT(task.surface_offset().z(), 0.005);
  pressing.force_N = 5.0;  // then a jam: the retreat
  for (int i = 0; i < 100; ++i) step(task, {pressing});
  ASSERT_FALSE(task.events().empty());
  EXPECT_EQ(task.events().back().kind, control::ArmEvent::Kind::retreat);
  int ticks = 0;
  while (task.reference_index() == 0 && ticks++ < 100) step(task, {});
  ASSERT_EQ(task.reference_index(), 1);
  const Eigen::Vector3d target = task.commanded().translation() + task.surface_offset();
  // Nothing presses any more; the palm's target does not come back down.
  for (int i = 0; i < 2000; ++i) step(task, {});
  EXPECT_EQ(task.reference_index(), 1);
  EXPECT_NEAR((task.commanded().translation() + task.surface_offset() - target).norm(), 0.0, 1e-9);
}

}  // namespace

TEST_F(ArmTask, AReferencePostureIsApproachedAtItsSpeedAndAWaitEndsOnTouch) {
  const int finger = layout.tactile_surfaces[1].link;
  const int d = layout.first_hand_dof + 1;
  const Eigen::Isometry3d start = dynamics.link_pose(layout.palm_link);
  control::ArmReference closed = reference_at(start);
  closed.rest_posture = q;
  closed.rest_posture[d] += 0.2;
  closed.wait_s = 0.5;
  control::ArmReference open = reference_at(start, {{finger}});
  open.wait_s = 5.0;
  control::ArmReference last = reference_at(start);
  control::ArmTaskOptions options;
  options.hand_posture_speed_rad_s = 0.5;
  control::ArmTask task(options, {closed, open, last}, layout.palm_link, layout.first_hand_dof, q);

  auto tick = [&](const std::vector<core::Contact>& contacts) { step(task, contacts); };
  // 0.2 rad at 0.5 rad/s: 0.4 s; the other joints stay.
  for (int i = 0; i < 201; ++i) tick({});
  EXPECT_NEAR(task.rest_posture()[d] - q[d], 0.1, 1e-3);
  EXPECT_TRUE(task.rest_posture_moved(d));
  EXPECT_FALSE(task.rest_posture_moved(d + 1));
  EXPECT_EQ(task.rest_posture()[d + 1], q[d + 1]);
  // The palm is already there: the task waits 0.5 s, not less.
  EXPECT_EQ(task.reference_index(), 0);
  while (t_s < 0.45) tick({});
  EXPECT_EQ(task.reference_index(), 0);
  EXPECT_NEAR(task.rest_posture()[d] - q[d], 0.2, 1e-12);
  while (t_s < 0.6) tick({});
  ASSERT_EQ(task.reference_index(), 1);
  // Back toward the task's own rest posture, at the same speed.
  const double moved_rad = task.rest_posture()[d] - q[d];
  ASSERT_GT(moved_rad, 0.12);
  for (int i = 0; i < 100; ++i) tick({});
  EXPECT_NEAR(task.rest_posture()[d] - q[d], moved_rad - 0.05, 1e-9);
  // The 5 s wait ends at the first touch of its group.
  tick({contact_on(finger)});
  EXPECT_EQ(task.reference_index(), 2);
}
