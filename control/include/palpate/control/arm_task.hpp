#pragma once
// The arm's task: a Cartesian impedance of the palm frame toward a commanded
// frame that travels through the scene's reference frames in sequence, plus
// a weak joint posture term on the arm.
//
// The commanded frame starts at the palm's pose at the first tick and moves
// toward the current reference at bounded linear and angular speeds, so a
// stiff impedance behaves as a position controller following a trajectory
// (Exp 2) and a soft one as impedance tracking of frames (Exp 1 and 3). The
// task moves on to the next reference when the commanded frame has arrived
// and the palm is within tolerance of it, or when the reference's timeout has
// passed; after the last it holds there. A reference may also end early on
// touch (Exp 2: the hand descends into the cup until the fingers touch: the
// later references are shifted by the part of this one's translation not
// made), or be abandoned after the force guard's retreats (the later
// references stay as they are). A ReferenceSource, when given, hears how
// each reference ended and is asked for more when the last one is done, so
// that a planner can choose the next touch from what the last one felt.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "palpate/control/dynamics.hpp"
#include "palpate/control/force_guard.hpp"
#include "palpate/control/held_contacts.hpp"
#include "palpate/control/rest_posture_ramp.hpp"
#include "palpate/core/contact.hpp"

namespace palpate::control {

struct ArmTaskOptions {
  /// Palm impedance: translational (N/m, N·s/m) and rotational (N·m/rad,
  /// N·m·s/rad) stiffness and damping; all > 0.
  double stiffness_N_m = 2000.0;
  double damping_N_s_m = 150.0;
  double rotational_stiffness_N_m_rad = 100.0;
  double rotational_damping_N_m_s_rad = 8.0;
  /// How fast the commanded frame travels, m/s and rad/s; > 0.
  double speed_m_s = 0.02;
  double angular_speed_rad_s = 0.2;
  /// A reference is reached when the palm is this close, m and rad; > 0.
  double tolerance_m = 0.005;
  double tolerance_rad = 0.05;
  /// Time allowed per reference, s; > 0.
  double timeout_s = 15.0;
  /// Time allowed, once the commanded frame has arrived, for the palm to
  /// come within tolerance of it, s; > 0 (infinity: until timeout_s). A
  /// planner's touch gives up on a pose the arm cannot settle into (a wrist
  /// on its limit, the hand held up by what it touches) rather than waiting
  /// out the timeout.
  double settle_timeout_s = std::numeric_limits<double>::infinity();
  /// Joint posture term on the arm toward its rest posture (N·m/rad,
  /// N·m·s/rad); ≥ 0. It keeps the redundant elbow where it started, and is
  /// projected into the null space of the palm's six rows so that it never
  /// pulls the palm off its commanded frame.
  double posture_stiffness_N_m_rad = 5.0;
  double posture_damping_N_m_s_rad = 1.0;
  /// How fast the hand's rest posture moves to a reference's own, rad/s; > 0.
  double hand_posture_speed_rad_s = 0.5;
  /// Within this of a limit, rad, the task's torque driving an arm joint
  /// onto it fades linearly to zero at the limit; > 0. A pose the wrist
  /// cannot turn to keeps the task pressing it on its limit, and at a step
  /// cut-off that torque reached the light wrist all at once (docs/NOTES.md,
  /// "A finger on its limits").
  double limit_fade_rad = 0.1;
  /// The force guard (force_guard.hpp): surface following above its soft
  /// limit (the thesis adapts the tracked frame from the tactile contacts),
  /// a retreat above its hard limit.
  ForceGuardOptions guard;

  /// Throws core::OptionError naming the bad field ("ArmTaskOptions::stiffness_N_m";
  /// make_controller renames it to the scene's parameter).
  void validate() const;
};

/// One frame the palm is to reach.
struct ArmReference {
  ArmReference() = default;
  ArmReference(const Eigen::Isometry3d& T_world_palm_in, std::vector<std::vector<int>> until_touching_in = {})
      : T_world_palm(T_world_palm_in), until_touching(std::move(until_touching_in)) {}

  Eigen::Isometry3d T_world_palm = Eigen::Isometry3d::Identity();
  /// Groups of model links (the tactile links of one finger each, say). When
  /// not empty, the reference also ends once every group has a link in
  /// contact: the commanded frame stops where it is, and every later
  /// reference is shifted by the part of this one's translation not made.
  /// The last reference never ends without a ReferenceSource, so there it
  /// has no effect.
  std::vector<std::vector<int>> until_touching;
  /// When not zero (unit, world): a contact counts toward until_touching
  /// only where the surface faces against it, its normal (out of the object)
  /// within 45° of −until_facing, and where it lies no more than
  /// front_depth_m behind the hand's front (the plane across until_facing
  /// through the palm-frame point p_palm_front). A descent along it goes on
  /// down the walls and past the rims its sides meet, and stops on what its
  /// front meets (a cup's bottom).
  Eigen::Vector3d until_facing = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_palm_front = Eigen::Vector3d::Zero();
  double front_depth_m = std::numeric_limits<double>::infinity();
  /// After arriving, how long the task waits here before it moves on, s
  /// (≥ 0); a wait ends early once every group of until_touching touches
  /// (the fingers opening against a wall, say).
  double wait_s = 0.0;
  /// The robot's rest posture while this reference is tracked (size n; the
  /// hand's joints are read, the rest is ignored); empty: the layout's.
  /// The hand closes its finger row to enter an opening, say, and opens it
  /// inside.
  Eigen::VectorXd rest_posture;
  /// The commanded frame travels to this reference at this fraction of the
  /// task's speeds, in (0, 1]: a touch comes onto a surface slower than the
  /// arm moves through free space.
  double speed_fraction = 1.0;
  /// A retreat of the force guard ends this reference where the hand backed
  /// off to (and its soft limit yielded to), as touching ends it (the later
  /// references shifted by what was not made), instead of resuming it: a
  /// planned descent, press or opening that resumed would drive the hand
  /// back into what it backed off from.
  bool ends_on_retreat = false;
  /// When finite (> 0): the reference also ends (ReferenceEnd::left_contact)
  /// once the commanded frame has travelled this far on it with nothing
  /// sensed, m: a stroke that has run off the object's surface (past a
  /// sphere's side, over a box's edge) ends there, rather than going on
  /// through the air.
  double ends_off_contact_m = std::numeric_limits<double>::infinity();
};

/// How a reference ended: its commanded frame arrived (and waited), the
/// until_touching groups touched, its timeout passed, the force guard's
/// retreats abandoned it, or the hand went ends_off_contact_m touching nothing.
enum class ReferenceEnd { arrived, touched, timed_out, abandoned, left_contact };

/// References supplied while the task runs (a touch planner). The task does
/// not own it; it must outlive the task.
class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  /// Reference `index` (counting every reference the task has had) ended at t_s.
  virtual void reference_ended(int index, ReferenceEnd end, double t_s) = 0;
  /// The last reference is done (it ended, as just reported) at t_s with the
  /// palm at T_world_palm: the references that follow. Empty: none ever
  /// again; the task holds at the last one and asks no more.
  virtual std::vector<ArmReference> next_references(double t_s, const Eigen::Isometry3d& T_world_palm) = 0;
};

class ArmTask {
 public:
  /// `palm_link` is the model link whose frame tracks the references (world
  /// frame T_world_palm each); the arm is joints [0, num_arm_dofs) and
  /// `rest_posture` (size n) holds their rest positions. With a `source`,
  /// the last reference ends like the others and the source's references
  /// follow it (see ReferenceSource).
  ArmTask(const ArmTaskOptions& options, std::vector<ArmReference> references, int palm_link,
          int num_arm_dofs, const Eigen::VectorXd& rest_posture, ReferenceSource* source = nullptr);

  /// Advances the commanded frame to time t_s (s; non-decreasing), given the
  /// contacts sensed at this tick, and writes
  /// the task's torques split as τ = tau_task − B q̇: tau_task (size n) holds
  /// the stiffness terms and the damping of the commanded velocity, B (n × n,
  /// symmetric positive semidefinite) the damping of the robot's own velocity
  /// (Cartesian J_vᵀ D J_v + J_wᵀ D_r J_w, plus the projected posture damping), for the
  /// caller to integrate implicitly: the wrist's last joint carries so little
  /// inertia that explicit damping of a few N·m·s/rad is unstable at 1 kHz.
  /// Both are zero outside the arm's joints.
  void compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
               Eigen::Ref<Eigen::VectorXd> tau_task, Eigen::Ref<Eigen::MatrixXd> B);

  /// The reference being tracked; −1 without references.
  [[nodiscard]] int reference_index() const { return references_.empty() ? -1 : index_; }
  /// The hand's rest posture now (size n): moving at hand_posture_speed_rad_s
  /// toward the current reference's own (or back to the one the task was made with).
  [[nodiscard]] const Eigen::VectorXd& rest_posture() const { return rest_.current(); }
  /// Whether joint d's rest posture is away from the one the task was made with.
  [[nodiscard]] bool rest_posture_moved(int d) const { return rest_.moved(d); }
  /// The commanded frame after the last compute().
  [[nodiscard]] const Eigen::Isometry3d& commanded() const { return T_world_commanded_; }
  /// The force guard's offset of the palm's target from the commanded frame
  /// (world, m) after the last compute(); zero when nothing pressed too hard.
  [[nodiscard]] const Eigen::Vector3d& surface_offset() const { return guard_.offset(); }
  /// The force guard's yields and retreats so far.
  [[nodiscard]] const std::vector<ArmEvent>& events() const { return guard_.events(); }
  [[nodiscard]] const ArmTaskOptions& options() const { return options_; }

 private:
  void advance(const Eigen::Isometry3d& T_world_palm, std::span<const core::Contact> contacts, double t_s);
  /// Ends the current reference (`end` tells the source how), shifting the
  /// later ones by `not_made` (the part of its translation not made when the
  /// object was met); at the last, asks the source for more.
  void move_on(const Eigen::Vector3d& not_made, double t_s, ReferenceEnd end);
  /// Whether the current reference can end: it has a successor, or the source may give one.
  [[nodiscard]] bool can_move_on() const;
  /// Throws std::invalid_argument for a reference the task cannot track.
  void check_reference(const ArmReference& reference) const;
  /// Whether every group of the current reference's until_touching has a link in `contacts`.
  [[nodiscard]] bool touching(std::span<const core::Contact> contacts) const;
  /// The part of the current reference's translation the commanded frame has
  /// not made: what the later references shift by when it ends early.
  [[nodiscard]] Eigen::Vector3d not_made() const {
    return references_[index_].T_world_palm.translation() - T_world_commanded_.translation();
  }

  ArmTaskOptions options_;
  std::vector<ArmReference> references_;
  int palm_link_;
  int num_arm_dofs_;
  Eigen::VectorXd rest_posture_;
  ReferenceSource* source_;
  /// The source gave nothing when last asked: it is not asked again.
  bool source_done_ = false;

  bool started_ = false;
  int index_ = 0;
  double last_t_s_ = 0.0;
  /// The palm's pose at the last tick, for the source.
  Eigen::Isometry3d last_T_world_palm_ = Eigen::Isometry3d::Identity();
  double segment_start_s_ = 0.0;
  /// When the commanded frame and the palm were both at the current
  /// reference, s; −1 before.
  double arrived_s_ = -1.0;
  /// When the commanded frame alone arrived there, s; −1 before.
  double commanded_arrived_s_ = -1.0;
  Eigen::Isometry3d T_world_commanded_ = Eigen::Isometry3d::Identity();
  /// Velocity of the commanded frame over the last tick (feedforward), world frame.
  Eigen::Vector3d v_commanded_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_commanded_ = Eigen::Vector3d::Zero();
  ForceGuard guard_;
  RestPostureRamp rest_;
  /// Retreats made on the current reference, and how far it is still to be
  /// approached slowly after the last one, m.
  int retreats_here_ = 0;
  double slow_for_m_ = 0.0;
  /// How far the commanded frame has travelled on the current reference since anything was sensed, m.
  double off_contact_m_ = 0.0;
  Eigen::Matrix3Xd J_v_, J_w_, J_scratch_, J_difference_;
  /// The palm's rows J over the arm's joints (6 × a), (J Jᵀ)⁻¹ J, I − J⁺J
  /// (a × a) and the arm's distance to its rest posture (a): sized once, as
  /// the task runs at 1 kHz.
  Eigen::Matrix<double, 6, Eigen::Dynamic> palm_rows_, gram_inv_palm_rows_;
  Eigen::MatrixXd posture_projector_;
  Eigen::VectorXd posture_error_;
  /// Which of this tick's contacts the hand cannot relieve, for the force guard.
  HeldContacts held_;
};

/// The rotation vector (axis · angle, world frame) that turns R_from into R_to.
[[nodiscard]] Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R_to, const Eigen::Matrix3d& R_from);

/// J_w (3 × n), the angular-velocity Jacobian of `link` (ω = J_w q̇), from
/// point Jacobians: for the points p and p + e_a of a rigid link, their
/// velocity difference is ω × e_a. J_p and difference are 3 × n scratch.
void angular_jacobian(const Dynamics& dynamics, int link, Eigen::Ref<Eigen::Matrix3Xd> J_w,
                      Eigen::Ref<Eigen::Matrix3Xd> J_p, Eigen::Ref<Eigen::Matrix3Xd> difference);

}  // namespace palpate::control
