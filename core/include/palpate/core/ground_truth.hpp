#pragma once
// A ground-truth object: its mesh and the metadata YAML beside it
// (data/objects/<name>.yaml). Schema, all paths relative to the YAML:
//
//   name: cup1
//   description: straight cylindrical cup, inner diameter 0.090 m ...
//   units: m                      # only metres are accepted
//   mesh: cup1.ply
//   frame: z up, origin at the centre of the base on the ground plane
//   regions:                      # `all` (the whole mesh) always exists
//     inside:
//       mesh: cup1.inside.ply     # the object's faces that form the region
//       description: inner wall and inner bottom
//   bump:                         # objects with a bump to localize only
//     center: [x, y, z]           # foot of the bump axis on the supporting plane, m
//     radius: 0.015               # footprint radius, m (the bump is 2·radius wide)
//     height: 0.010               # apex height above the plane, m
//     plane_normal: [0, 0, 1]     # unit, pointing out of the object

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core {

struct BumpTruth {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< on the supporting plane, m
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
  double radius_m = 0.0;
  double height_m = 0.0;
};

/// The region every object of data/objects/ has: its surface without the
/// faces it stands on (objects::add_exposed_region makes it).
inline constexpr const char* kExposedRegion = "exposed";
/// The region name of the whole mesh, which every object has and none may
/// define in its regions.
inline constexpr const char* kWholeMeshRegion = "all";

struct GroundTruthObject {
  std::string name;
  std::filesystem::path source;  ///< the YAML, or the mesh when loaded from a bare mesh
  core::TriangleMesh mesh;
  /// Named regions other than `all`; each a set of the object's faces.
  std::map<std::string, core::TriangleMesh> regions;
  std::optional<BumpTruth> bump;
};

/// Loads an object from its metadata YAML (.yaml/.yml) or from a bare mesh
/// (which then has only the region `all`). Throws core::InputError naming the
/// file, and the line and key for YAML problems (unknown key, wrong type,
/// missing required key, units other than m, a mesh that does not load).
[[nodiscard]] GroundTruthObject load_ground_truth(const std::filesystem::path& path);

/// The mesh of region `name` ("all" gives the whole mesh). Throws
/// core::InputError naming the object's file and listing the regions it has.
[[nodiscard]] const core::TriangleMesh& region_mesh(const GroundTruthObject& object,
                                                    const std::string& name);

/// `object` as it sits at T_world_object: its mesh, its regions and its bump
/// (center, plane normal) in world coordinates, where a run's cloud is.
[[nodiscard]] GroundTruthObject placed(GroundTruthObject object, const Eigen::Isometry3d& T_world_object);

/// Writes `object`'s metadata YAML at `yaml_path` (atomically), with mesh paths
/// relative to it; the meshes themselves are written by the caller.
/// `mesh_files` maps "" (the object) and each region name to a file name.
void write_ground_truth_metadata(const GroundTruthObject& object,
                                 const std::map<std::string, std::string>& mesh_files,
                                 const std::string& description, const std::string& frame,
                                 const std::map<std::string, std::string>& region_descriptions,
                                 const std::filesystem::path& yaml_path);

}  // namespace palpate::core
