# Controllers land with the control issue; the target exists so that the
# module layout of DESIGN.md holds from the start.
add_library(palpate_control INTERFACE)
target_link_libraries(palpate_control INTERFACE palpate_core)
