# palpate evaluate, run as a program on tiny files.
palpate_test(evaluate_cli_test.cpp palpate_core)
target_compile_definitions(evaluate_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
add_dependencies(evaluate_cli_test palpate)

# palpate bump, run as a user would.
palpate_test(bump_cli_test.cpp palpate_core)
target_compile_definitions(bump_cli_test PRIVATE PALPATE_BINARY="$<TARGET_FILE:palpate>")
add_dependencies(bump_cli_test palpate)
