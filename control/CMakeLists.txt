# Controllers: state and contacts in, joint torques out. No Bullet here.
add_library(palpate_control STATIC
  src/contact_null_space.cpp
  src/link_surface.cpp
  src/approach_velocity.cpp
  src/force_guard.cpp
  src/held_contacts.cpp
  src/arm_task.cpp
  src/implicit_damping.cpp
  src/hand_arm_layout.cpp
  src/active_controller.cpp
  src/joint_pd_controller.cpp
  src/rest_posture_ramp.cpp
  src/controller_factory.cpp
)
target_include_directories(palpate_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_control PUBLIC palpate_core palpate_geometry Eigen3::Eigen)
