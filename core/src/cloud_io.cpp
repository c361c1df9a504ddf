#include "palpate/core/cloud_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "cloud_fields.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/input_file.hpp"
#include "palpate/core/option_check.hpp"

namespace palpate::core {
namespace detail {

std::optional<SampleField> sample_field_named(const std::string& name) {
  if (name == "x") return SampleField::x;
  if (name == "y") return SampleField::y;
  if (name == "z") return SampleField::z;
  if (name == "normal_x" || name == "nx") return SampleField::normal_x;
  if (name == "normal_y" || name == "ny") return SampleField::normal_y;
  if (name == "normal_z" || name == "nz") return SampleField::normal_z;
  if (name == "force") return SampleField::force;
  if (name == "t" || name == "time" || name == "timestamp") return SampleField::t;
  if (name == "link") return SampleField::link;
  if (name == "taxel") return SampleField::taxel;
  return std::nullopt;
}

namespace {

std::int32_t whole_number(double value, const char* field, const std::filesystem::path& path, std::size_t point) {
  if (!(value >= std::numeric_limits<std::int32_t>::min() && value <= std::numeric_limits<std::int32_t>::max()) ||
      value != std::floor(value))
    throw InputError(path, "point " + std::to_string(point) + ": " + field + " " + format_number(value) +
                               " is not a whole number in int's range");
  return static_cast<std::int32_t>(value);
}

}  // namespace

void set_sample_field(TactileSample& sample, SampleField field, double value, const std::filesystem::path& path,
                      std::size_t point) {
  switch (field) {
    case SampleField::x: sample.position.x() = value; break;
    case SampleField::y: sample.position.y() = value; break;
    case SampleField::z: sample.position.z() = value; break;
    case SampleField::normal_x: sample.normal.x() = value; break;
    case SampleField::normal_y: sample.normal.y() = value; break;
    case SampleField::normal_z: sample.normal.z() = value; break;
    case SampleField::force: sample.force_N = value; break;
    case SampleField::t: sample.t_s = value; break;
    case SampleField::link: sample.link = whole_number(value, "link", path, point); break;
    case SampleField::taxel: sample.taxel = whole_number(value, "taxel", path, point); break;
  }
}

double decode_scalar(const unsigned char* bytes, ScalarKind kind, int size, bool big_endian) {
  unsigned char buffer[8];
  std::memcpy(buffer, bytes, static_cast<std::size_t>(size));
  if (big_endian) std::reverse(buffer, buffer + size);
  auto load = [&](auto value) {
    std::memcpy(&value, buffer, sizeof value);
    return static_cast<double>(value);
  };
  switch (kind) {
    case ScalarKind::floating:
      return size == 4 ? load(float{}) : load(double{});
    case ScalarKind::signed_int:
      switch (size) {
        case 1: return load(std::int8_t{});
        case 2: return load(std::int16_t{});
        case 4: return load(std::int32_t{});
        default: return load(std::int64_t{});
      }
    case ScalarKind::unsigned_int:
      switch (size) {
        case 1: return load(std::uint8_t{});
        case 2: return load(std::uint16_t{});
        case 4: return load(std::uint32_t{});
        default: return load(std::uint64_t{});
      }
  }
  return 0.0;
}

void PresentFields::mark(SampleField field) {
  switch (field) {
    case SampleField::x: x = true; break;
    case SampleField::y: y = true; break;
    case SampleField::z: z = true; break;
    case SampleField::normal_x:
    case SampleField::normal_y:
    case SampleField::normal_z: normal = true; break;
    case SampleField::force: force = true; break;
    case SampleField::t: t = true; break;
    case SampleField::link: link = true; break;
    case SampleField::taxel: taxel = true; break;
  }
}

void PresentFields::apply_to(TactileCloud& cloud, const std::string& file) const {
  if (!(x && y && z)) throw InputError(file, "cloud has no x y z fields");
  cloud.has_normals = normal;
  cloud.has_force = force;
  cloud.has_time = t;
  cloud.has_link = link;
  cloud.has_taxel = taxel;
}

}  // namespace detail

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

TactileCloud read_cloud(const std::filesystem::path& path) {
  require_input_file(path, "cloud");
  const std::string ext = lower_extension(path);
  if (ext != ".pcd" && ext != ".ply") {
    throw InputError(path, "unsupported cloud extension '" + path.extension().string() + "' (supported: .pcd, .ply)");
  }
  TactileCloud cloud = ext == ".pcd" ? read_pcd(path) : read_ply_cloud(path);
  // Everything downstream (trees, fits, metrics) assumes finite samples;
  // organized PCL clouds mark missing points with NaN, and they are refused
  // here rather than silently dropped so that sample indices stay meaningful.
  if (const std::string defect = find_cloud_defect(cloud); !defect.empty()) throw InputError(path, defect);
  return cloud;
}

void write_cloud(const TactileCloud& cloud, const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".pcd") {
    write_file_atomically(path, [&](std::ostream& out) { write_pcd(cloud, out); });
  } else if (ext == ".ply") {
    write_file_atomically(path, [&](std::ostream& out) { write_ply_cloud(cloud, out); });
  } else {
    throw InputError(path, "unsupported cloud extension '" + path.extension().string() + "' (supported: .pcd, .ply)");
  }
}

}  // namespace palpate::core
