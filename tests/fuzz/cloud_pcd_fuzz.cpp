// Fuzzes the tactile-cloud PCD reader (core::read_pcd): the header (FIELDS,
// SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA), ASCII, binary and
// binary_compressed bodies (LZF decompression of sizes the file declares).
// The input is written to a .pcd scratch file, as the reader takes a path.
// Catches reads or writes past a buffer sized from the header, overflowing
// size products, and any exception other than InputError.

#include "fuzz_support.hpp"
#include "palpate/core/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = palpate::fuzz::scratch().write("cloud.pcd", data, size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::core::read_pcd(file); });
  return 0;
}
