# Surfaces from tactile clouds (PCL preprocessing; CGAL Poisson, alpha wrapping
# and advancing front; PCL greedy projection; PCL Poisson, the bench's peer) and OctoMap occupancy from an
# episode. PCL, CGAL and OctoMap appear only in this module's .cpp files, one
# CGAL-heavy file per method so that each compiles on its own.
set(PALPATE_RECONSTRUCT_PCL_LIBRARIES ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
    ${PCL_FEATURES_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SURFACE_LIBRARIES})
# Poisson's linear solver is Eigen's (CGAL_EIGEN3_ENABLED).
include(CGAL_Eigen3_support)

add_library(palpate_reconstruct
  src/preprocessing.cpp
  src/normal_orientation.cpp
  src/poisson.cpp
  src/pcl_poisson.cpp
  src/surface_trimming.cpp
  src/alpha_wrap.cpp
  src/advancing_front.cpp
  src/greedy_projection.cpp
  src/surface_reconstruction.cpp
  src/occupancy_recorder.cpp
  src/occupancy_volumes.cpp
  src/occupied_voxels.cpp
)
target_include_directories(palpate_reconstruct PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_reconstruct
  PUBLIC palpate_core palpate_geometry
  PRIVATE CGAL::CGAL CGAL::Eigen3_support ${PALPATE_RECONSTRUCT_PCL_LIBRARIES} ${OCTOMAP_LIBRARIES})
target_include_directories(palpate_reconstruct SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(palpate_reconstruct PRIVATE ${PCL_DEFINITIONS})

if(PALPATE_SANITIZE)
  # CGAL 5.5's Poisson_reconstruction_function::Cell_hint::get() forms a
  # reference through its null hint before the first locate (UBSan "reference
  # binding to null pointer", inside CGAL); the rest of UBSan stays on here.
  set_source_files_properties(src/poisson.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=null")
endif()
