# The Bullet world lands with the simulation issue; the target exists so that
# the module layout of DESIGN.md holds from the start.
add_library(palpate_sim INTERFACE)
target_link_libraries(palpate_sim INTERFACE palpate_core palpate_control)
