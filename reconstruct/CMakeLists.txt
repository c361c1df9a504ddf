# Surface reconstruction lands with the reconstruction issue; the target exists
# so that the module layout of DESIGN.md holds from the start.
add_library(palpate_reconstruct INTERFACE)
target_link_libraries(palpate_reconstruct INTERFACE palpate_core)
