// Fuzzes the sweep reader (experiment::parse_sweep): YAML through yaml-cpp,
// then the sweep's schema (scenes, controllers by name, seeds, duration).
// The text is parsed as if it were a file in data/sweeps/; the scenes it
// names are not loaded. Catches yaml-cpp exceptions that escape untranslated,
// seeds that do not fit 64 bits unsigned, and crashes.

#include <string>

#include "fuzz_support.hpp"
#include "palpate/experiment/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path source = std::filesystem::path(PALPATE_DATA_DIR) / "sweeps" / "fuzz.yaml";
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::experiment::parse_sweep(yaml, source); });
  return 0;
}
