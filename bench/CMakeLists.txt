# palpate_bench(<source> <library>)
function(palpate_bench source library)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE PALPATE_DATA_DIR="${PALPATE_DATA_DIR}")
endfunction()
# Metrics: coverage and accuracy (see each file for its target time).
palpate_bench(coverage_bench.cpp palpate_evaluate)
palpate_bench(accuracy_bench.cpp palpate_evaluate)

# Bump localization and the synthetic raster scan.
palpate_bench(bump_bench.cpp palpate_evaluate)
target_link_libraries(bump_bench PRIVATE palpate_objects)

# Simulation: controller dynamics and one physics step (arm + hand, n = 23).
palpate_bench(sim_dynamics_bench.cpp palpate_sim)

# Simulation: one episode step (skin included) of arm + hand in a cup.
palpate_bench(sim_step_bench.cpp palpate_experiment)

# Control: one tick of the active controller (n = 23, k = 0, 6, 11 contacts).
palpate_bench(controller_bench.cpp palpate_sim)

# Surface reconstruction: Poisson and alpha wrapping of 20,000 oriented points.
palpate_bench(reconstruct_bench.cpp palpate_reconstruct)
target_link_libraries(reconstruct_bench PRIVATE palpate_evaluate)

# Physics beside a peer: palpate's world and MuJoCo's on the same robot,
# wall and torques; only where Debian's libmujoco-dev is installed.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  palpate_bench(mujoco_peer_bench.cpp palpate_sim)
  target_include_directories(mujoco_peer_bench PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_peer_bench PRIVATE ${MUJOCO_LIBRARY})
else()
  message(STATUS "MuJoCo (libmujoco-dev) not found: bench/mujoco_peer_bench is not built")
endif()
