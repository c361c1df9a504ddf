// Fuzzes the URDF loader (sim::parse_urdf): XML through urdfdom, then
// palpate's checks (joint types, limits, inertias, shapes, the tree from the
// root, tactile flags) and the depth-first ordering of links. The text is
// parsed as if it were robot.urdf in the scratch folder beside the fixture
// meshes (tetra.ply, tetra.base.ply), so that mesh collision shapes of the
// seeds resolve through core::read_mesh; no Bullet world is built. Catches
// unbounded recursion on a malformed tree (a stack overflow under ASan),
// out-of-range lookups, and any exception other than InputError (urdfdom's
// own included).

#include <string>

#include "fuzz_support.hpp"
#include "palpate/sim/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path source = palpate::fuzz::scratch_with_fixtures().path() / "robot.urdf";
  const std::string xml(reinterpret_cast<const char*>(data), size);
  palpate::fuzz::expect_success_or_input_error([&] { (void)palpate::sim::parse_urdf(xml, source); });
  return 0;
}
