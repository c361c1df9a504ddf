#include "palpate/sim/tactile_skin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "palpate/core/option_check.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "palpate/geometry/surface_distance.hpp"

namespace palpate::sim {
namespace {

/// A taxel whose normal is within about 78° of facing the link's contact
/// normal may be pressed by the surface there; the others are not queried.
/// Looser than kFacingCos, since the surface's normal varies under a link.
constexpr double kQueryFacingCos = 0.2;
/// A pressed taxel faces the surface it senses within 60°.
constexpr double kFacingCos = 0.5;
/// Taxels farther than this plus the compression from the plane of the
/// link's contact are not queried, m. The object's surface under one link
/// leaves that plane by less (a concave cup wall of 70 mm radius by 3 mm at
/// 20 mm from the contact), and a far taxel's query is the slow kind: the
/// tree is searched out to its distance.
constexpr double kQueryPlaneMargin_m = 0.005;
/// A taxel that moved less than this since its last query keeps that
/// query's face, m: the distance query is most of the taxels' cost, and a
/// pressed link moves a few µm a step. Its closest point slides in the
/// face's plane meanwhile, so the gap stays exact on a flat face and a
/// sample lies at most this far from where a new query would put it.
constexpr double kRequery_m = 1e-4;

const Eigen::Vector3d kNotRecorded = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());

}  // namespace

void SensorModel::validate() const {
  core::require_non_negative(force_threshold_N, "SensorModel::force_threshold_N");
  core::require_non_negative(position_noise_m, "SensorModel::position_noise_m");
  core::require_non_negative(normal_noise, "SensorModel::normal_noise");
  core::require_non_negative(force_noise_N, "SensorModel::force_noise_N");
  core::require(taxel_pitch_m == 0.0 || (taxel_pitch_m >= 0.001 && taxel_pitch_m <= 0.02), "SensorModel::taxel_pitch_m",
                "must be 0 (no taxels) or in [0.001, 0.02], got " + core::format_number(taxel_pitch_m));
  core::require_in_range(taxel_compression_m, 0.0001, 0.01, "SensorModel::taxel_compression_m");
  core::require_in_range(taxel_min_move_m, 0.0, 0.1, "SensorModel::taxel_min_move_m");
}

/// The object's surface as the taxels query it, in the object's frame.
struct TactileSkin::ObjectSurface {
  geometry::SurfaceDistanceTree tree;
  /// Unit normal of each mesh face by its winding (zero for a face without
  /// area), object frame: row f for face f.
  Eigen::MatrixX3d face_normals;
  Eigen::Isometry3d T_world_object;
  Eigen::Isometry3d T_object_world;
};

TactileSkin::TactileSkin(const RobotModel& model, const SensorModel& sensor, double time_step_s, std::uint64_t seed)
    : sensor_(sensor), time_step_s_(time_step_s), random_(seed) {
  sensor_.validate();
  if (!(time_step_s > 0.0)) throw std::invalid_argument("TactileSkin: time_step_s must be > 0");
  for (const LinkInfo& link : model.links) tactile_.push_back(link.tactile);
  sums_.resize(model.links.size());
  contacts_.reserve(model.links.size());
  if (sensor_.taxel_pitch_m > 0.0) {
    const TaxelLayoutOptions layout{.pitch_m = sensor_.taxel_pitch_m, .faces = sensor_.taxel_faces};
    first_taxel_.push_back(0);
    for (int link = 0; link < model.num_links(); ++link) {
      if (model.links[link].tactile) {
        const std::vector<Taxel> of_link = taxel_layout(link_primitives(model, link), layout);
        taxels_.insert(taxels_.end(), of_link.begin(), of_link.end());
      }
      first_taxel_.push_back(static_cast<int>(taxels_.size()));
    }
    const std::size_t n = taxels_.size();
    taxel_query_.assign(n, TaxelQuery{});
    taxel_last_world_.assign(n, kNotRecorded);
    link_last_world_.assign(model.links.size(), kNotRecorded);
    link_face_.assign(model.links.size(), -1);
    taxel_force_N_.assign(n, 0.0);
    taxel_weight_m_.assign(n, 0.0);
    taxel_point_object_.assign(n, Eigen::Vector3d::Zero());
    taxel_normal_object_.assign(n, Eigen::Vector3d::Zero());
    samples_.reserve(n + model.links.size());
  }
}

TactileSkin::~TactileSkin() = default;
TactileSkin::TactileSkin(TactileSkin&&) noexcept = default;
TactileSkin& TactileSkin::operator=(TactileSkin&&) noexcept = default;

void TactileSkin::set_object(const core::TriangleMesh& mesh, const Eigen::Isometry3d& T_world_object) {
  if (!has_taxels()) return;
  object_ = std::make_unique<ObjectSurface>(ObjectSurface{geometry::SurfaceDistanceTree(mesh), core::face_normals(mesh),
                                                          T_world_object, T_world_object.inverse()});
  std::fill(taxel_query_.begin(), taxel_query_.end(), TaxelQuery{});
  std::fill(link_face_.begin(), link_face_.end(), -1);
}

std::span<const core::Contact> TactileSkin::sense(const World& world) {
  world.contact_points(points_);
  return sense(points_);
}

std::span<const core::Contact> TactileSkin::sense(std::span<const LinkContactPoint> points) {
  std::fill(sums_.begin(), sums_.end(), LinkSum{});
  for (const LinkContactPoint& point : points) {
    if (point.link < 0 || point.link >= static_cast<int>(tactile_.size()) || !tactile_[point.link]) continue;
    const bool real = point.impulse_N_s > 0.0 || point.distance_m <= 0.0;
    if (!real) continue;
    LinkSum& sum = sums_[point.link];
    const double impulse = std::max(point.impulse_N_s, 0.0);
    sum.impulse_N_s += impulse;
    sum.weighted_position += impulse * point.p_object_world;
    sum.weighted_normal += impulse * point.normal_world;
    sum.position_sum += point.p_object_world;
    sum.normal_sum += point.normal_world;
    ++sum.points;
  }
  contacts_.clear();
  for (int link = 0; link < static_cast<int>(sums_.size()); ++link) {
    const LinkSum& sum = sums_[link];
    if (sum.points == 0) continue;
    core::Contact contact;
    contact.link = link;
    contact.force_N = sum.impulse_N_s / time_step_s_;
    if (sum.impulse_N_s > 0.0) {
      contact.position = sum.weighted_position / sum.impulse_N_s;
      contact.normal = sum.weighted_normal.normalized();
    } else {
      contact.position = sum.position_sum / sum.points;
      contact.normal = sum.normal_sum.normalized();
    }
    add_noise(contact);
    if (contact.force_N >= sensor_.force_threshold_N) contacts_.push_back(contact);
  }
  return contacts_;
}

std::span<const core::TactileSample> TactileSkin::sense_taxels(std::span<const Eigen::Isometry3d> T_world_link,
                                                                double t_s) {
  samples_.clear();
  if (!has_taxels()) return samples_;
  if (!object_) throw std::logic_error("TactileSkin::sense_taxels: the skin has taxels but no object (set_object)");
  std::fill(taxel_force_N_.begin(), taxel_force_N_.end(), 0.0);
  const double compression_m = sensor_.taxel_compression_m;
  const ObjectSurface& object = *object_;
  for (const core::Contact& contact : contacts_) {
    const int link = contact.link;
    const int first = first_taxel_[static_cast<std::size_t>(link)];
    const int last = first_taxel_[static_cast<std::size_t>(link) + 1];
    const Eigen::Isometry3d T_object_link = object.T_object_world * T_world_link[static_cast<std::size_t>(link)];
    const Eigen::Vector3d contact_normal_object = object.T_object_world.linear() * contact.normal;
    const Eigen::Vector3d contact_point_object = object.T_object_world * contact.position;
    double weight_sum_m = 0.0;
    // The search starts from a face near the link: the last one its taxels
    // found, or, for a link new to the object, the one under its contact.
    int& hint = link_face_[static_cast<std::size_t>(link)];
    if (hint < 0) hint = object.tree.closest_point(contact_point_object).face;
    for (int t = first; t < last; ++t) {
      taxel_weight_m_[t] = 0.0;
      const Taxel& taxel = taxels_[static_cast<std::size_t>(t)];
      const Eigen::Vector3d n_object = T_object_link.linear() * taxel.n_link;
      if (n_object.dot(contact_normal_object) > -kQueryFacingCos) continue;
      const Eigen::Vector3d p_object = T_object_link * taxel.p_link;
      if (std::abs((p_object - contact_point_object).dot(contact_normal_object)) > compression_m + kQueryPlaneMargin_m)
        continue;
      TaxelQuery& query = taxel_query_[static_cast<std::size_t>(t)];
      if (!(query.face >= 0 && (p_object - query.p_object).squaredNorm() < kRequery_m * kRequery_m)) {
        if (query.face >= 0) hint = query.face;
        const geometry::SurfacePoint closest = object.tree.closest_point(p_object, hint);
        query = TaxelQuery{p_object, closest.point, closest.face};
      }
      hint = query.face;
      // Out of the object on the side the link is: the contact's normal
      // (Bullet's) tells, so a mesh wound either way senses alike.
      const Eigen::Vector3d wound_normal = object.face_normals.row(query.face).transpose();
      const Eigen::Vector3d face_normal = wound_normal.dot(contact_normal_object) < 0.0 ? -wound_normal : wound_normal;
      // Within kRequery_m of its query the surface is taken as the query's
      // face plane: the closest point moves with the taxel along it.
      const Eigen::Vector3d moved = p_object - query.p_object;
      const Eigen::Vector3d point = query.point + moved - moved.dot(face_normal) * face_normal;
      const Eigen::Vector3d offset = p_object - point;
      if (n_object.dot(face_normal) > -kFacingCos) continue;
      // The surface along the taxel's normal: the closest point must lie
      // (nearly) straight under the taxel, not beside it past an edge.
      const double gap_m = offset.dot(face_normal);
      if (std::abs(gap_m) > compression_m) continue;
      const double lateral_m = (offset - gap_m * face_normal).norm();
      if (lateral_m > 0.5 * std::abs(gap_m) + 0.1 * compression_m) continue;
      taxel_weight_m_[t] = compression_m - gap_m;
      taxel_point_object_[t] = point;
      taxel_normal_object_[t] = face_normal;
      weight_sum_m += taxel_weight_m_[t];
    }
    if (weight_sum_m <= 0.0) {
      if (moved_enough(contact.position, link_last_world_[static_cast<std::size_t>(link)]))
        samples_.push_back(core::TactileSample{contact.position, contact.normal, contact.force_N, t_s, link, -1});
      continue;
    }
    for (int t = first; t < last; ++t) {
      if (taxel_weight_m_[t] <= 0.0) continue;
      taxel_force_N_[t] = contact.force_N * taxel_weight_m_[t] / weight_sum_m;
      const Eigen::Vector3d p_world = object.T_world_object * taxel_point_object_[t];
      if (!moved_enough(p_world, taxel_last_world_[static_cast<std::size_t>(t)])) continue;
      core::TactileSample sample{p_world, object.T_world_object.linear() * taxel_normal_object_[t], taxel_force_N_[t],
                                 t_s, link, t};
      add_position_and_normal_noise(sample.position, sample.normal);
      samples_.push_back(sample);
    }
  }
  return samples_;
}

bool TactileSkin::moved_enough(const Eigen::Vector3d& p_world, Eigen::Vector3d& last_world) const {
  if (last_world.allFinite() && (p_world - last_world).norm() < sensor_.taxel_min_move_m) return false;
  last_world = p_world;
  return true;
}

void TactileSkin::add_noise(core::Contact& contact) {
  add_position_and_normal_noise(contact.position, contact.normal);
  if (sensor_.force_noise_N > 0.0)
    contact.force_N = std::max(0.0, contact.force_N + sensor_.force_noise_N * standard_normal_(random_));
}

void TactileSkin::add_position_and_normal_noise(Eigen::Vector3d& position, Eigen::Vector3d& normal) {
  // Draws happen only for the noise terms in use, in a fixed order, so a
  // noiseless sensor is exact and equal seeds give equal samples.
  if (sensor_.position_noise_m > 0.0)
    for (int axis = 0; axis < 3; ++axis) position[axis] += sensor_.position_noise_m * standard_normal_(random_);
  if (sensor_.normal_noise > 0.0) {
    Eigen::Vector3d noisy = normal;
    for (int axis = 0; axis < 3; ++axis) noisy[axis] += sensor_.normal_noise * standard_normal_(random_);
    if (noisy.norm() > 0.0) normal = noisy.normalized();
  }
}

}  // namespace palpate::sim
