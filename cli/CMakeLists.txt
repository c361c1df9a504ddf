add_executable(palpate
  main.cpp
  explore.cpp
  evaluate.cpp
  bump.cpp
  objects.cpp
  reconstruct.cpp
  report.cpp
  sweep.cpp
  demo.cpp
  child_process.cpp
  mpi_world.cpp
  box_plots.cpp
)
target_link_libraries(palpate PRIVATE palpate_core palpate_sim palpate_reconstruct palpate_evaluate CLI11::CLI11 MPI::MPI_C)
target_compile_definitions(palpate PRIVATE PALPATE_VERSION="${PROJECT_VERSION}"
                                           PALPATE_DATA_DIR="${PALPATE_DATA_DIR}")
