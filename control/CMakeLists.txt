# Controllers land with the control issue. For now the module is its
# interfaces (control::Dynamics, implemented by sim/); they are header-only.
add_library(palpate_control INTERFACE)
target_include_directories(palpate_control INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_control INTERFACE palpate_core Eigen3::Eigen)
