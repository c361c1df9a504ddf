// Fuzzes the scene reader (experiment::parse_scene) and the checks of its
// settings (validate_scene_settings, scene_world_options): YAML through
// yaml-cpp, then palpate's schema (unknown keys, types, poses, references,
// sensor and controller settings). The text is parsed as if it were a file in
// data/scenes/, so relative robot and mesh names resolve as in the real
// scenes; the files they name are not read (no robot, no Bullet world), which
// keeps an iteration to a parse. Catches yaml-cpp exceptions that escape
// untranslated (BadConversion, InvalidNode), unchecked numbers, and crashes.

#include <string>

#include "fuzz_support.hpp"
#include "palpate/experiment/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path source = std::filesystem::path(PALPATE_DATA_DIR) / "scenes" / "fuzz.yaml";
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  palpate::fuzz::expect_success_or_input_error([&] {
    const palpate::experiment::Scene scene = palpate::experiment::parse_scene(yaml, source);
    palpate::experiment::validate_scene_settings(scene);
    (void)palpate::experiment::scene_world_options(scene);
  });
  return 0;
}
