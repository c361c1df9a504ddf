#pragma once
// Shared by the PCD and PLY cloud readers: which named field of a foreign
// file fills which member of TactileSample, and decoding of one scalar.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/core/tactile_cloud.hpp"

namespace palpate::core::detail {

static_assert(std::endian::native == std::endian::little, "cloud I/O assumes a little-endian machine");

enum class SampleField { x, y, z, normal_x, normal_y, normal_z, force, t, link, taxel };

/// Maps a field name used by palpate, PCL, CloudCompare or MeshLab to a
/// sample member; nullopt for fields palpate ignores (rgb, curvature, …).
std::optional<SampleField> sample_field_named(const std::string& name);

/// Stores value into the member `field` of `sample`. Throws InputError naming
/// `path` and the point for a link or taxel that is not a whole number in
/// int32's range.
void set_sample_field(TactileSample& sample, SampleField field, double value, const std::filesystem::path& path,
                      std::size_t point);

enum class ScalarKind { signed_int, unsigned_int, floating };

/// Decodes one scalar of `size` bytes (1, 2, 4 or 8) stored little- or big-endian.
double decode_scalar(const unsigned char* bytes, ScalarKind kind, int size, bool big_endian);

/// The header fields that were present, for TactileCloud::has_*.
struct PresentFields {
  bool x = false, y = false, z = false;
  bool normal = false, force = false, t = false, link = false, taxel = false;
  void mark(SampleField field);
  /// Throws InputError naming `file` when x, y or z is missing.
  void apply_to(TactileCloud& cloud, const std::string& file) const;
};

}  // namespace palpate::core::detail
