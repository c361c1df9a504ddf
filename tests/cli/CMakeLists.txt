# The palpate program, run as a user would: palpate_cli_test(source lib)
# builds the test against `lib` and tells it where the program is.
function(palpate_cli_test source lib)
  palpate_test(${source} ${lib} ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  target_compile_definitions(${name} PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  add_dependencies(${name} palpate)
endfunction()

# palpate evaluate on tiny files.
palpate_cli_test(evaluate_cli_test.cpp palpate_core)

# palpate bump.
palpate_cli_test(bump_cli_test.cpp palpate_core)

# palpate reconstruct (then palpate evaluate on its meshes); a dozen runs of
# the program, CGAL included: slow under the sanitizers.
palpate_cli_test(reconstruct_cli_test.cpp palpate_reconstruct LABELS slow)
target_link_libraries(reconstruct_cli_test PRIVATE palpate_evaluate)

# palpate explore's bad input.
palpate_cli_test(explore_cli_test.cpp palpate_experiment)

# palpate report.
palpate_cli_test(report_cli_test.cpp palpate_experiment)

# palpate sweep (runs palpate explore as child processes).
palpate_cli_test(sweep_cli_test.cpp palpate_core)

# palpate sweep --mpi under mpirun, two processes (slow: Open MPI's own
# allocations are leaks to LeakSanitizer).
palpate_cli_test(sweep_mpi_cli_test.cpp palpate_experiment LABELS slow)
target_compile_definitions(sweep_mpi_cli_test PRIVATE PALPATE_MPIEXEC="${MPIEXEC_EXECUTABLE}")

# palpate demo: the default scene's whole 30 s run and its score.
palpate_cli_test(demo_cli_test.cpp palpate_core LABELS slow)

# evaluate, bump and reconstruct --occupancy on a run whose object was moved.
palpate_cli_test(placed_object_cli_test.cpp palpate_experiment)
palpate_cli_test(placed_object_run_cli_test.cpp palpate_core LABELS slow)

# Every option error of every command names the flag the user wrote.
palpate_cli_test(option_names_cli_test.cpp palpate_core)

# Hundreds of malformed inputs to every command (issue: refused cleanly, nothing written).
palpate_cli_test(malformed_input_campaign_test.cpp palpate_core LABELS slow)

# Signals and stale temporaries (explore and sweep interrupted).
palpate_cli_test(signals_cli_test.cpp palpate_core)

# palpate view's page: its files and bad input.
palpate_cli_test(view_cli_test.cpp palpate_experiment)

# palpate view's page in headless Chromium: screenshots, console errors, the
# slider moving the hand, no network request (a browser start each: slow).
find_package(PNG REQUIRED)
palpate_cli_test(view_browser_cli_test.cpp palpate_experiment LABELS slow)
target_link_libraries(view_browser_cli_test PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
