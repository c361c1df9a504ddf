// Fuzzes the ground-truth object reader (core::load_ground_truth on a .yaml):
// YAML through yaml-cpp, then the metadata schema (name, units, mesh,
// regions, bump) and the meshes it names. The input is written as
// object.yaml into the scratch folder beside the fixture meshes
// (tetra.ply, tetra.base.ply, named by the seeds), so that valid inputs reach
// the mesh and region loading quickly. Catches yaml-cpp exceptions that
// escape untranslated, unchecked numbers, and crashes.

#include "fuzz_support.hpp"
#include "palpate/core/ground_truth.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = palpate::fuzz::scratch_with_fixtures().write("object.yaml", data, size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::core::load_ground_truth(file); });
  return 0;
}
