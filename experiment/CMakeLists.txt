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
  src/taxel_layout_file.cpp
  src/exploration.cpp
  src/touch_strategy.cpp
  src/touch_options.cpp
  src/revealed_voxels.cpp
  src/touch_planner.cpp
  src/touch_yield.cpp
  src/run_scoring.cpp
  src/experiment_table.cpp
  src/gnuplot.cpp
  src/box_plots.cpp
  src/coverage_comparison.cpp
  src/run_view.cpp
  src/headless_browser.cpp
  src/run_figures.cpp
  src/html_report.cpp
  src/child_process.cpp
  src/mpi_world.cpp
  src/sweep_scheduler.cpp
)
# The viewer's page and scripts, compiled in (src/viewer_assets.hpp).
set(PALPATE_VIEWER_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
set(PALPATE_VIEWER_FILES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js ${PALPATE_THREE_JS} ${PALPATE_ORBIT_CONTROLS_JS})
add_custom_command(
  OUTPUT ${PALPATE_VIEWER_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PALPATE_VIEWER_ASSETS} -DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html
          -DSTYLE=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css -DVIEWER=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js
          -DTHREE=${PALPATE_THREE_JS} -DORBIT_CONTROLS=${PALPATE_ORBIT_CONTROLS_JS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_assets.cmake
  DEPENDS ${PALPATE_VIEWER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_assets.cmake
  COMMENT "Embedding the viewer's page and scripts")
target_sources(palpate_experiment PRIVATE ${PALPATE_VIEWER_ASSETS})
target_include_directories(palpate_experiment PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(palpate_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_experiment
  PUBLIC palpate_core palpate_control palpate_sim palpate_reconstruct palpate_evaluate
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json MPI::MPI_C)
