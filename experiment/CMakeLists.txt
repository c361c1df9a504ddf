# Scenes and sweeps, one run end to end with its recorders, the run record,
# scoring a run, the tables and plots, and the sweep scheduler (processes,
# resume, MPI). Bullet stays in sim/; PCL and CGAL in reconstruct/ and evaluate/.
add_library(palpate_experiment
  src/object_placement.cpp
  src/scene.cpp
  src/sweep.cpp
  src/run_record.cpp
  src/placed_ground_truth.cpp
  src/run_directory.cpp
  src/progress_line.cpp
  src/link_trajectory.cpp
  src/link_pose_recorder.cpp
  src/exploration.cpp
  src/run_scoring.cpp
  src/experiment_table.cpp
  src/box_plots.cpp
  src/child_process.cpp
  src/mpi_world.cpp
  src/sweep_scheduler.cpp
)
target_include_directories(palpate_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_experiment
  PUBLIC palpate_core palpate_control palpate_sim palpate_reconstruct palpate_evaluate
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json MPI::MPI_C)
