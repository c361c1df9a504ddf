#pragma once
// Tactile clouds as PCD (.pcd) and PLY (.ply), chosen by extension.
//
// Written: PCD binary with the fields x y z normal_x normal_y normal_z force
// t link taxel (float32 ×8, int32 link and taxel), and PLY binary little endian with the same
// fields, the normals named nx ny nz as MeshLab and CloudCompare expect (PCL
// reads them as normal_x…).
// Read: also clouds from other tools: ASCII or binary (PCD binary_compressed
// too), float or double, with only x y z; normals as normal_x… or nx ny nz;
// other fields are skipped; missing ones keep their defaults.

#include <filesystem>
#include <iosfwd>

#include "palpate/core/tactile_cloud.hpp"

namespace palpate::core {

/// Throws InputError naming the file for a missing file, an unknown extension,
/// a malformed header or body, or a cloud without x y z.
[[nodiscard]] TactileCloud read_cloud(const std::filesystem::path& path);

/// Writes atomically; throws InputError for an unknown extension.
void write_cloud(const TactileCloud& cloud, const std::filesystem::path& path);

// Format-specific entry points (the dispatch above calls these).
[[nodiscard]] TactileCloud read_pcd(const std::filesystem::path& path);
[[nodiscard]] TactileCloud read_ply_cloud(const std::filesystem::path& path);
void write_pcd(const TactileCloud& cloud, std::ostream& out);
void write_ply_cloud(const TactileCloud& cloud, std::ostream& out);

}  // namespace palpate::core
