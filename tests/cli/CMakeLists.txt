# palpate evaluate, run as a program on tiny files.
palpate_test(evaluate_cli_test.cpp palpate_core)
target_compile_definitions(evaluate_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
target_include_directories(evaluate_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(evaluate_cli_test palpate)

# palpate bump, run as a user would.
palpate_test(bump_cli_test.cpp palpate_core)
target_compile_definitions(bump_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
target_include_directories(bump_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(bump_cli_test palpate)

# palpate reconstruct (then palpate evaluate on its meshes), run as a user would;
# a dozen runs of the program, CGAL included: slow under the sanitizers.
palpate_test(reconstruct_cli_test.cpp palpate_reconstruct LABELS slow)
target_link_libraries(reconstruct_cli_test PRIVATE palpate_evaluate)
target_compile_definitions(reconstruct_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
target_include_directories(reconstruct_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(reconstruct_cli_test palpate)

# palpate explore's bad input, run as a user would.
palpate_test(explore_cli_test.cpp palpate_core)
target_compile_definitions(explore_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
target_include_directories(explore_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(explore_cli_test palpate)
