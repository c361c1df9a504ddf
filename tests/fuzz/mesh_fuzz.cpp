// Fuzzes core::read_mesh for one format, PALPATE_FUZZ_MESH_EXTENSION (".ply",
// ".obj", ".stl" or ".off"): tests/fuzz/CMakeLists.txt builds this file once
// per format (mesh_ply_fuzz, mesh_obj_fuzz, ...), so that each format has its
// own corpus, dictionary and findings. read_mesh dispatches on the extension,
// so the input is written to a scratch file with it. Beyond the format's
// reader this reaches what read_mesh does to every mesh (welding, the defect
// check): catches out-of-range indices, reads past a short body, a reader
// that aborts, and any exception other than InputError.

#include "fuzz_support.hpp"
#include "palpate/core/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = palpate::fuzz::scratch().write(std::string("mesh") + PALPATE_FUZZ_MESH_EXTENSION, data, size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::core::read_mesh(file); });
  return 0;
}
