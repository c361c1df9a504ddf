#pragma once
// The on-disk record palpate writes in both PCD and PLY: eight float32 and
// two int32 (link, taxel), little endian, in the order of the field names below.

#include <array>
#include <cstddef>
#include <cstdint>

#include "palpate/core/tactile_cloud.hpp"

namespace palpate::core::detail {

/// PCL's names, which PCD readers expect.
inline constexpr std::array<const char*, 10> kPcdFieldNames{"x",        "y",     "z", "normal_x", "normal_y",
                                                            "normal_z", "force", "t", "link",     "taxel"};
/// The same fields under the PLY convention: MeshLab and CloudCompare take
/// normals only from nx ny nz (measured: both load normal_x… as no normal),
/// and PCL's PLY reader maps nx ny nz to normal_x….
inline constexpr std::array<const char*, 10> kPlyFieldNames{"x",  "y",     "z", "nx",   "ny",
                                                            "nz", "force", "t", "link", "taxel"};
/// How many of the names above are float32; the rest are int32.
inline constexpr std::size_t kFloatFields = 8;

#pragma pack(push, 1)
struct SampleRecord {
  float values[kFloatFields];
  std::int32_t link;
  std::int32_t taxel;
};
#pragma pack(pop)
static_assert(sizeof(SampleRecord) == 40);

inline SampleRecord to_record(const TactileSample& s) {
  return SampleRecord{{static_cast<float>(s.position.x()), static_cast<float>(s.position.y()),
                       static_cast<float>(s.position.z()), static_cast<float>(s.normal.x()),
                       static_cast<float>(s.normal.y()), static_cast<float>(s.normal.z()),
                       static_cast<float>(s.force_N), static_cast<float>(s.t_s)},
                      s.link, s.taxel};
}

}  // namespace palpate::core::detail
