name: n
robot: {hand: ../robots/allegro.urdf, base: {xyz: [0, 0, 0.3], rpy: [3.14159, 0, 0]}}
object: {mesh: ../objects/cup1.ply, pose: {xyz: [0.1, 0, 0]}, placement_noise: {xy_m: 0.005, yaw_rad: 0.035}}
sensor: {tactile_links: [index_tip], force_threshold_N: 0.01, position_noise_m: 0.001, normal_noise: 0.01, force_noise_N: 0.02, stiffness_N_m: 1.0e5, damping_N_s_m: 200, taxel_pitch_m: 0.004, taxel_faces: all, taxel_compression_m: 0.002, taxel_min_move_m: 0.001}
controller: {name: low-compliance, parameters: {P: 0.05, D: 0.01}}
references: []
duration_s: 2.5
seed: 18446744073709551615
friction: 0.4
