palpate_test(urdf_loader_test.cpp palpate_sim)
palpate_test(robot_models_test.cpp palpate_sim)
palpate_test(multibody_dynamics_test.cpp palpate_sim)
palpate_test(world_test.cpp palpate_sim)
palpate_test(world_hold_press_test.cpp palpate_sim)
palpate_test(tactile_skin_test.cpp palpate_sim)
palpate_test(tactile_skin_sliding_test.cpp palpate_sim)
palpate_test(episode_test.cpp palpate_experiment)
# White-box: sim/'s private Bullet kernels.
