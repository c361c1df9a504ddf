#pragma once
// The tactile skin: each step, one contact per tactile link touching a static
// object, from the manifold points of the step just taken.
//
// Per link, only real points count (positive impulse or distance ≤ 0; Bullet's
// speculative points ahead of contact do not). They merge into one contact:
// the impulse-weighted mean of the object-side points (so a perfect sensor's
// samples lie on the object's surface), the impulse-weighted mean normal
// renormalized (out of the object), and the summed normal force
// (Σ impulse / time step). The sensor model then adds its noise and drops
// contacts below its force threshold. These per-link contacts are what the
// controller reads, with or without taxels.
//
// With taxels (SensorModel::taxel_pitch_m > 0), each tactile link also
// carries a grid of taxels (taxel_layout.hpp), and the skin samples the
// object's surface under them for the cloud: for each link in contact (only
// those, so that the queries stay few), each taxel facing the contact finds
// the object's surface along its normal (the closest point of the object's
// mesh, geometry::SurfaceDistanceTree); a taxel within the skin's
// compression of it is pressed, and the link's force is shared among its
// pressed taxels in proportion to their compression, so that they add up to
// the link's force. Why: Bullet keeps a handful of manifold points per link,
// so a link's contact is one point, while the skin under a phalanx presses a
// patch of the surface.

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "palpate/core/contact.hpp"
#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/taxel_layout.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::sim {

struct SensorModel {
  /// Contacts whose (noisy) normal force is below this are not reported, N; ≥ 0.
  double force_threshold_N = 0.01;
  /// Standard deviation of zero-mean Gaussian noise added to each coordinate
  /// of the contact point, m; ≥ 0 (0: none).
  double position_noise_m = 0.0;
  /// Standard deviation of Gaussian noise added to each component of the unit
  /// normal before renormalizing (about the tilt in rad for small values); ≥ 0.
  double normal_noise = 0.0;
  /// Standard deviation of Gaussian noise on the normal force, N; ≥ 0. The
  /// noisy force is clamped at 0.
  double force_noise_N = 0.0;

  /// Spacing of the taxels on each tactile link, m: 0 for none (the cloud
  /// records each link's merged contact), otherwise in [0.001, 0.02].
  double taxel_pitch_m = 0.0;
  /// Which faces of the links carry taxels.
  TaxelFaces taxel_faces = TaxelFaces::palm;
  /// How far the skin over a taxel gives, m, in [0.0001, 0.01]: a taxel is
  /// pressed while the object's surface lies within this distance of it
  /// along its normal, and its share of the link's force grows with how much
  /// of that it uses.
  double taxel_compression_m = 0.001;
  /// A pressed taxel's sample is recorded once the point it senses has moved
  /// this far from its last recorded one, m, in [0, 0.1] (0: every step); so
  /// a taxel resting on the object adds no samples.
  double taxel_min_move_m = 0.001;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

class TactileSkin {
 public:
  /// The links with LinkInfo::tactile set in `model` are sensed; `seed` seeds
  /// the noise (std::mt19937_64), so equal seeds give equal samples.
  /// `time_step_s` converts impulses to forces.
  /// With taxels, the layout is taxel_layout() of each tactile link's
  /// primitives (link_primitives) at the sensor's pitch and faces.
  TactileSkin(const RobotModel& model, const SensorModel& sensor, double time_step_s, std::uint64_t seed);
  ~TactileSkin();
  TactileSkin(TactileSkin&&) noexcept;
  TactileSkin& operator=(TactileSkin&&) noexcept;
  TactileSkin(const TactileSkin&) = delete;
  TactileSkin& operator=(const TactileSkin&) = delete;

  /// Senses the contacts of the step `world` just took. The span, in link
  /// order, stays valid until the next call. Allocates nothing once its
  /// buffers have grown to the largest manifold seen.
  std::span<const core::Contact> sense(const World& world);

  /// The same from given manifold points (what sense(world) does once it has
  /// read them); points of non-tactile links are ignored.
  std::span<const core::Contact> sense(std::span<const LinkContactPoint> points);

  /// The contacts of the last sense() call.
  [[nodiscard]] std::span<const core::Contact> contacts() const { return contacts_; }
  [[nodiscard]] const SensorModel& sensor() const { return sensor_; }

  /// Whether the skin has taxels (SensorModel::taxel_pitch_m > 0).
  [[nodiscard]] bool has_taxels() const { return !taxels_.empty(); }
  /// The taxels of every tactile link, in link order (empty without taxels);
  /// a taxel's index here is TactileSample::taxel.
  [[nodiscard]] const std::vector<Taxel>& taxels() const { return taxels_; }

  /// The object the taxels sense: its mesh (its own frame, m; copied into a
  /// distance tree) placed at T_world_object, as given to World::add_static_mesh.
  /// Does nothing without taxels. Throws std::invalid_argument for a mesh
  /// without a face of nonzero area.
  void set_object(const core::TriangleMesh& mesh, const Eigen::Isometry3d& T_world_object);

  /// The taxel samples for the contacts of the last sense() call, the links
  /// posed at T_world_link (indexed by model link, the state those contacts
  /// belong to) at time t_s: one per pressed taxel whose point moved at
  /// least SensorModel::taxel_min_move_m since its last sample, in link and
  /// taxel order, with position and normal noise drawn per sample. A link in
  /// contact none of whose taxels is pressed (it touches with a face without
  /// taxels) gives its merged contact instead, taxel −1, under the same
  /// move rule. Empty without taxels. The span stays valid until the next
  /// call; allocates nothing once its buffers have grown. Throws
  /// std::logic_error when the skin has taxels but no object.
  std::span<const core::TactileSample> sense_taxels(std::span<const Eigen::Isometry3d> T_world_link, double t_s);

  /// Per taxel, its force at the last sense_taxels call, N (0 when not
  /// pressed), whether or not a sample was recorded for it; the pressed
  /// taxels of a link add up to the link's contact force.
  [[nodiscard]] std::span<const double> taxel_forces() const { return taxel_force_N_; }

 private:
  /// Per link: the sums the merge needs.
  struct LinkSum {
    double impulse_N_s = 0.0;
    Eigen::Vector3d weighted_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero();
    // For links whose real points carry no impulse (force 0).
    Eigen::Vector3d position_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    int points = 0;
  };

  void add_noise(core::Contact& contact);
  /// Whether `p_world` is at least taxel_min_move_m from `last_world`
  /// (non-finite: nothing recorded yet), and if so makes it the last.
  bool moved_enough(const Eigen::Vector3d& p_world, Eigen::Vector3d& last_world) const;
  void add_position_and_normal_noise(Eigen::Vector3d& position, Eigen::Vector3d& normal);

  struct ObjectSurface;

  SensorModel sensor_;
  double time_step_s_;
  std::vector<bool> tactile_;
  std::mt19937_64 random_;
  std::normal_distribution<double> standard_normal_{0.0, 1.0};
  // Scratch, reused every step.
  std::vector<LinkContactPoint> points_;
  std::vector<LinkSum> sums_;
  std::vector<core::Contact> contacts_;

  // Taxels (all empty without them).
  std::vector<Taxel> taxels_;
  /// taxels_[first_taxel_[link] .. first_taxel_[link + 1]) belong to link; size num links + 1.
  std::vector<int> first_taxel_;
  std::unique_ptr<ObjectSurface> object_;
  /// A taxel's last distance query, object frame.
  struct TaxelQuery {
    /// Where the taxel was, m.
    Eigen::Vector3d p_object = Eigen::Vector3d::Zero();
    /// Its closest point on the object then, m.
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    /// The face holding it; −1 before any query.
    int face = -1;
  };
  std::vector<TaxelQuery> taxel_query_;
  /// Per link: the object face its taxels found last, −1 before any.
  std::vector<int> link_face_;
  /// Per taxel: where its last recorded sample lies, world frame, m (NaN before any).
  std::vector<Eigen::Vector3d> taxel_last_world_;
  /// Per link: the same for its merged contact recorded in place of taxels.
  std::vector<Eigen::Vector3d> link_last_world_;
  /// Scratch per taxel for one step: force share (N), compression weight (m), surface point and normal (object frame).
  std::vector<double> taxel_force_N_;
  std::vector<double> taxel_weight_m_;
  std::vector<Eigen::Vector3d> taxel_point_object_;
  std::vector<Eigen::Vector3d> taxel_normal_object_;
  std::vector<core::TactileSample> samples_;
};

}  // namespace palpate::sim
