# The Bullet world (double precision) and robots from URDF (urdfdom).
# Bullet and urdfdom stay private: public headers use Eigen and palpate types only.
add_library(palpate_sim
  src/robot_model.cpp
  src/urdf_loader.cpp
  src/compose.cpp
  src/bullet_multibody.cpp
  src/bullet_colliders.cpp
  src/box_triangle_filter.cpp
  src/multibody_kernels.cpp
  src/multibody_dynamics.cpp
  src/world.cpp
  src/tactile_skin.cpp
  src/taxel_layout.cpp
  src/episode.cpp
  src/hand_layout.cpp
  src/arm_ik.cpp
  src/versions.cpp
)
target_include_directories(palpate_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Debian's BulletConfig gives its include directory relative to BULLET_ROOT_DIR.
target_include_directories(palpate_sim SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(palpate_sim PRIVATE ${BULLET_DEFINITIONS} PALPATE_VERSION="${PROJECT_VERSION}")
target_link_libraries(palpate_sim
  PUBLIC palpate_core palpate_geometry palpate_control Eigen3::Eigen
  # The imported target brings tinyxml and console_bridge, which the loader uses too.
  PRIVATE BulletDynamics-float64 BulletCollision-float64 LinearMath-float64 urdfdom::urdfdom_model)
