# libFuzzer targets for the input readers (docs/ARCHITECTURE.md, "Fuzzing").
# Built only with PALPATE_FUZZ (clang, in the sanitizer build); `make fuzz`
# runs each through tests/fuzz/run_fuzz.

# palpate_fuzz_target(<name> <source> <module library> [DEFINITIONS ...])
function(palpate_fuzz_target name source library)
  cmake_parse_arguments(ARG "" "" "DEFINITIONS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE PALPATE_DATA_DIR="${PALPATE_DATA_DIR}"
                                             PALPATE_FUZZ_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
                                             ${ARG_DEFINITIONS})
  add_dependencies(palpate_fuzz_targets ${name})
endfunction()

add_custom_target(palpate_fuzz_targets)

palpate_fuzz_target(cloud_ply_fuzz cloud_ply_fuzz.cpp palpate_core)
palpate_fuzz_target(cloud_pcd_fuzz cloud_pcd_fuzz.cpp palpate_core)
foreach(format ply obj stl off)
  palpate_fuzz_target(mesh_${format}_fuzz mesh_fuzz.cpp palpate_core
                      DEFINITIONS PALPATE_FUZZ_MESH_EXTENSION=".${format}")
endforeach()
palpate_fuzz_target(object_yaml_fuzz object_yaml_fuzz.cpp palpate_core)
palpate_fuzz_target(urdf_fuzz urdf_fuzz.cpp palpate_sim)
palpate_fuzz_target(scene_fuzz scene_fuzz.cpp palpate_experiment)
palpate_fuzz_target(sweep_fuzz sweep_fuzz.cpp palpate_experiment)
