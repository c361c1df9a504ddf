// Fuzzes the tactile-cloud PLY reader (core::read_ply_cloud): header parsing
// (format, elements, property types and lists), ASCII and binary bodies of
// either endianness, and the mapping of properties onto cloud fields. The
// input is written to a .ply scratch file, as the reader takes a path.
// Catches reads past a short body, counts that overflow a size computation,
// unchecked number parsing, and any exception other than InputError.

#include "fuzz_support.hpp"
#include "palpate/core/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = palpate::fuzz::scratch().write("cloud.ply", data, size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::core::read_ply_cloud(file); });
  return 0;
}
