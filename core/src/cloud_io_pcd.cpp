// PCD v0.7 (PCL's format): header of KEY VALUE lines, then ascii, binary
// (point records) or binary_compressed (LZF of the field-by-field arrays).

#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <vector>

#include "cloud_fields.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "sample_record.hpp"
#include "text_words.hpp"

namespace palpate::core {
namespace {

using detail::SampleField;
using detail::ScalarKind;

struct PcdField {
  std::string name;
  int size = 4;
  ScalarKind kind = ScalarKind::floating;
  int count = 1;
  std::size_t offset = 0;  // within a binary point record
  std::optional<SampleField> target;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t points = 0;
  std::string data;
  std::size_t record_size = 0;
};

std::size_t parse_count(const std::string& word, const std::filesystem::path& path, int line, const char* key) {
  const std::optional<std::int64_t> value = detail::parse_integer(word);
  if (!value || *value < 0)
    throw InputError(path, line, std::string("PCD ") + key + " '" + word + "' is not a non-negative integer");
  return static_cast<std::size_t>(*value);
}

/// Bytes from the reading position to the end of `in`.
std::uintmax_t remaining_bytes(std::istream& in) {
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  return here < 0 || end < here ? 0 : static_cast<std::uintmax_t>(end - here);
}

PcdHeader read_header(std::istream& in, const std::filesystem::path& path) {
  PcdHeader header;
  std::size_t width = 0;
  std::size_t height = 1;
  bool have_points = false;
  std::vector<std::string> sizes, types, counts;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> words = detail::split_words_copied(line);
    if (words.empty()) continue;
    const std::string& key = words[0];
    const std::vector<std::string> values(words.begin() + 1, words.end());
    if (key == "VERSION" || key == "VIEWPOINT") {
      continue;
    } else if (key == "FIELDS") {
      for (const std::string& name : values) header.fields.push_back(PcdField{name, 4, ScalarKind::floating, 1, 0, {}});
    } else if (key == "SIZE") {
      sizes = values;
    } else if (key == "TYPE") {
      types = values;
    } else if (key == "COUNT") {
      counts = values;
    } else if (key == "WIDTH" && values.size() == 1) {
      width = parse_count(values[0], path, line_number, "WIDTH");
    } else if (key == "HEIGHT" && values.size() == 1) {
      height = parse_count(values[0], path, line_number, "HEIGHT");
    } else if (key == "POINTS" && values.size() == 1) {
      header.points = parse_count(values[0], path, line_number, "POINTS");
      have_points = true;
    } else if (key == "DATA" && values.size() == 1) {
      header.data = values[0];
      break;
    } else {
      throw InputError(path, line_number, "unexpected PCD header line '" + line + "'");
    }
  }
  if (header.data.empty()) throw InputError(path, "not a PCD file (no DATA line in the header)");
  if (header.fields.empty()) throw InputError(path, "PCD header has no FIELDS");
  if (sizes.size() != header.fields.size() || types.size() != header.fields.size() ||
      (!counts.empty() && counts.size() != header.fields.size())) {
    throw InputError(path, "PCD header: FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  if (width != 0 && height > std::numeric_limits<std::size_t>::max() / width)
    throw InputError(path, "PCD WIDTH × HEIGHT overflows");
  if (!have_points) header.points = width * height;
  if (have_points && header.points != width * height)
    throw InputError(path, "PCD POINTS " + std::to_string(header.points) + " differs from WIDTH × HEIGHT = " +
                               std::to_string(width) + " × " + std::to_string(height));
  std::size_t offset = 0;
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    PcdField& field = header.fields[i];
    const std::size_t size = parse_count(sizes[i], path, 0, "SIZE");
    if (size > 8) throw InputError(path, "PCD field " + field.name + ": SIZE " + sizes[i] + " is not 1, 2, 4 or 8");
    field.size = static_cast<int>(size);
    const std::size_t count = counts.empty() ? 1 : parse_count(counts[i], path, 0, "COUNT");
    if (count < 1 || count > 1'000'000) throw InputError(path, "PCD field " + field.name + ": COUNT " + counts[i] + " is not in [1, 1000000]");
    field.count = static_cast<int>(count);
    if (types[i] == "F") {
      field.kind = ScalarKind::floating;
      if (field.size != 4 && field.size != 8) throw InputError(path, "PCD field " + field.name + ": float of size " + sizes[i]);
    } else if (types[i] == "I" || types[i] == "U") {
      field.kind = types[i] == "I" ? ScalarKind::signed_int : ScalarKind::unsigned_int;
      if (field.size != 1 && field.size != 2 && field.size != 4 && field.size != 8) {
        throw InputError(path, "PCD field " + field.name + ": integer of size " + sizes[i]);
      }
    } else {
      throw InputError(path, "PCD field " + field.name + ": unknown TYPE '" + types[i] + "'");
    }
    field.offset = offset;
    offset += static_cast<std::size_t>(field.size) * static_cast<std::size_t>(field.count);
    // Only single-valued fields map to sample members; arrays (e.g. a
    // feature histogram) are carried past.
    if (field.count == 1) field.target = detail::sample_field_named(field.name);
  }
  header.record_size = offset;
  return header;
}

// LZF decompression as used by PCL for binary_compressed (liblzf format).
std::vector<unsigned char> lzf_decompress(const std::vector<unsigned char>& in, std::size_t out_size,
                                          const std::filesystem::path& path) {
  std::vector<unsigned char> out(out_size);
  std::size_t ip = 0;
  std::size_t op = 0;
  const auto corrupt = [&]() { return InputError(path, "corrupt binary_compressed PCD data"); };
  while (ip < in.size()) {
    std::size_t control = in[ip++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (ip + length > in.size() || op + length > out_size) throw corrupt();
      std::copy_n(in.begin() + static_cast<std::ptrdiff_t>(ip), length, out.begin() + static_cast<std::ptrdiff_t>(op));
      ip += length;
      op += length;
    } else {
      std::size_t length = control >> 5;
      std::size_t back = (control & 0x1f) << 8;
      if (length == 7) {
        if (ip >= in.size()) throw corrupt();
        length += in[ip++];
      }
      if (ip >= in.size()) throw corrupt();
      back += in[ip++];
      length += 2;
      if (back + 1 > op || op + length > out_size) throw corrupt();
      std::size_t ref = op - back - 1;
      for (std::size_t k = 0; k < length; ++k) out[op++] = out[ref++];  // may overlap: byte by byte
    }
  }
  if (op != out_size) throw corrupt();
  return out;
}

void read_ascii_body(std::istream& in, const PcdHeader& header, TactileCloud& cloud, const std::filesystem::path& path) {
  for (std::size_t p = 0; p < header.points; ++p) {
    TactileSample& sample = cloud.samples[p];
    for (const PcdField& field : header.fields) {
      for (int c = 0; c < field.count; ++c) {
        std::string word;
        if (!(in >> word)) throw InputError(path, "PCD ends after " + std::to_string(p) + " of " + std::to_string(header.points) + " points");
        // PCL writes "nan" for missing points, which is a number here;
        // read_cloud refuses it with the point named.
        const std::optional<double> value = detail::parse_number(word);
        if (!value) throw InputError(path, "point " + std::to_string(p) + ": '" + word + "' is not a number");
        if (field.target && c == 0) detail::set_sample_field(sample, *field.target, *value, path, p);
      }
    }
  }
}

}  // namespace

TactileCloud read_pcd(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  const PcdHeader header = read_header(in, path);
  detail::PresentFields present;
  for (const PcdField& field : header.fields) {
    if (field.target) present.mark(*field.target);
  }
  // The header's counts are checked against the file before anything is allocated.
  const std::uintmax_t remaining = remaining_bytes(in);
  std::size_t values_each = 0;
  for (const PcdField& field : header.fields) values_each += static_cast<std::size_t>(field.count);
  const std::size_t bytes_each = header.data == "ascii" ? values_each : header.record_size;
  const bool compressed = header.data == "binary_compressed";
  // LZF turns 3 bytes into at most 264: a compressed body is at least 1/88 of its size.
  const std::uintmax_t capacity = compressed ? remaining * 88 : remaining;
  if (bytes_each > 0 && header.points > capacity / bytes_each)
    throw InputError(path, "PCD header declares " + std::to_string(header.points) + " points, more than the " +
                               std::to_string(remaining) + " bytes after it can hold");
  TactileCloud cloud;
  present.apply_to(cloud, path.string());
  cloud.samples.resize(header.points);

  if (header.data == "ascii") {
    read_ascii_body(in, header, cloud, path);
    return cloud;
  }
  const std::size_t body_size = header.points * header.record_size;
  std::vector<unsigned char> body;
  if (header.data == "binary") {
    body.resize(body_size);
    in.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(body_size));
    if (static_cast<std::size_t>(in.gcount()) != body_size) throw InputError(path, "PCD binary data is truncated");
  } else if (header.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
    if (!in) throw InputError(path, "PCD binary_compressed data is truncated");
    if (sizes[1] != body_size) throw InputError(path, "PCD binary_compressed size does not match the header");
    if (sizes[0] > remaining) throw InputError(path, "PCD binary_compressed data is truncated");
    std::vector<unsigned char> compressed(sizes[0]);
    in.read(reinterpret_cast<char*>(compressed.data()), sizes[0]);
    if (static_cast<std::size_t>(in.gcount()) != sizes[0]) throw InputError(path, "PCD binary_compressed data is truncated");
    body = lzf_decompress(compressed, body_size, path);
  } else {
    throw InputError(path, "unknown PCD DATA '" + header.data + "' (ascii, binary or binary_compressed)");
  }

  // binary stores point records; binary_compressed stores each field's values
  // for all points contiguously.
  const bool by_field = header.data == "binary_compressed";
  for (const PcdField& field : header.fields) {
    if (!field.target) continue;
    const std::size_t stride = by_field ? static_cast<std::size_t>(field.size) * field.count : header.record_size;
    const std::size_t start = by_field ? header.points * field.offset : field.offset;
    for (std::size_t p = 0; p < header.points; ++p) {
      const double value = detail::decode_scalar(body.data() + start + p * stride, field.kind, field.size, false);
      detail::set_sample_field(cloud.samples[p], *field.target, value, path, p);
    }
  }
  return cloud;
}

void write_pcd(const TactileCloud& cloud, std::ostream& out) {
  const std::size_t n = cloud.size();
  out << "# .PCD v0.7 - Point Cloud Data file format (palpate tactile cloud)\n"
         "VERSION 0.7\nFIELDS";
  for (const char* name : detail::kPcdFieldNames) out << ' ' << name;
  // Every field is 4 bytes (float32, then int32), one value each.
  const std::size_t fields = detail::kPcdFieldNames.size();
  out << "\nSIZE";
  for (std::size_t i = 0; i < fields; ++i) out << " 4";
  out << "\nTYPE";
  for (std::size_t i = 0; i < fields; ++i) out << (i < detail::kFloatFields ? " F" : " I");
  out << "\nCOUNT";
  for (std::size_t i = 0; i < fields; ++i) out << " 1";
  out << "\nWIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
  for (const TactileSample& sample : cloud.samples) {
    const detail::SampleRecord record = detail::to_record(sample);
    out.write(reinterpret_cast<const char*>(&record), sizeof record);
  }
}

}  // namespace palpate::core
