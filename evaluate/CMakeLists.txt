# Metrics against ground truth and bump localization. PCL and CGAL appear only
# in this module's .cpp files.
# Only the PCL parts evaluate uses (PCL_LIBRARIES would drag in VTK).
set(PALPATE_PCL_LIBRARIES ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
    ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES})
add_library(palpate_evaluate)
target_include_directories(palpate_evaluate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_evaluate
  PUBLIC palpate_core palpate_geometry
  PRIVATE CGAL::CGAL ${PALPATE_PCL_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(palpate_evaluate SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(palpate_evaluate PRIVATE ${PCL_DEFINITIONS})

# One list per part of the module, so the parts grow independently.
include(metrics.cmake)
include(bump.cmake)
