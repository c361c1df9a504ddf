#pragma once
// A ground-truth object as a generator builds it, before it is written to
// data/objects/: the object (mesh, regions, bump truth) and the words of its
// metadata YAML.

#include <filesystem>
#include <map>
#include <string>

#include "palpate/core/ground_truth.hpp"

namespace palpate::objects {

struct GeneratedObject {
  /// name, mesh, regions (each a core::submesh of the mesh's faces) and bump;
  /// `source` is left empty. Coordinates are exactly representable as float,
  /// the precision of the PLY files, so what is written is what was checked.
  core::GroundTruthObject truth;
  /// One paragraph with the dimensions a user needs to know what is scored.
  std::string description;
  /// One line per region of truth.regions.
  std::map<std::string, std::string> region_descriptions;
};

/// Frame written into every metadata YAML.
inline constexpr const char* kObjectFrame =
    "z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres";

/// How far from the ground plane (m) a face's corners may be for it to count
/// as a face the object stands on. A corner a generator put on z = 0 is there
/// exactly, or within the remeshing's projection error; 1 µm is far above
/// that and far below any edge of the catalog's meshes (a millimetre and
/// more), so a face of a wall rising from the ground never has all three
/// corners within it.
inline constexpr double kGroundTolerance_m = 1e-6;

/// Adds the region core::kExposedRegion to `object` (truth.regions and
/// region_descriptions), from the faces of truth.mesh: every face but those
/// with all three corners within kGroundTolerance_m of z = 0 and a normal
/// pointing down (the object frame puts z = 0 at the lowest point). An
/// object that touches the ground at a point or along an edge keeps every
/// face. Call it once truth.mesh is final (rounded to float).
void add_exposed_region(GeneratedObject& object);

/// Rounds every vertex coordinate to the nearest float (in place), so that a
/// mesh survives the trip through a PLY file bit for bit.
void round_to_float(core::TriangleMesh& mesh);

/// Writes DIR/<name>.ply, DIR/<name>.<region>.ply for each region and
/// DIR/<name>.yaml, each atomically. `dir` must exist (core::InputError if not).
void write_generated_object(const GeneratedObject& object, const std::filesystem::path& dir);

}  // namespace palpate::objects
