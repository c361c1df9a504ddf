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
  view.cpp
  signal_cleanup.cpp
)
target_link_libraries(palpate PRIVATE palpate_experiment palpate_objects palpate_geometry CLI11::CLI11)
target_compile_definitions(palpate PRIVATE PALPATE_VERSION="${PROJECT_VERSION}"
                                           PALPATE_DATA_DIR="${PALPATE_DATA_DIR}")
