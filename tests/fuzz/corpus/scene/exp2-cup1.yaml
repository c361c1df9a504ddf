name: exp2-cup1
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.6, 0, 0.5]}
initial_posture:
  lwr_a1: 0.0
  lwr_a2: -0.6
  lwr_a4: 1.4
  lwr_a6: 0.6
  index_joint_1: 0.25
  index_joint_2: 0.25
  index_joint_3: 0.25
  middle_joint_1: 0.25
  middle_joint_2: 0.25
  middle_joint_3: 0.25
  ring_joint_1: 0.25
  ring_joint_2: 0.25
  ring_joint_3: 0.25
  thumb_joint_0: 0.3
  thumb_joint_1: 0.0
  thumb_joint_2: 0.0
  thumb_joint_3: 0.0
object:
  mesh: ../objects/cup1.ply
  pose: {xyz: [0, 0, 0]}
controller:
  name: active
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15,
    arm_angular_speed_rad_s: 0.1}
references:
  - {xyz: [-0.012, 0, 0.30], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.20], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.175], rpy: [3.14159265, 0, 0], until_touching: [index_link_0, middle_link_0, ring_link_0]}
  - {xyz: [0, -0.012, 0.175], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0, -0.012, 0.30], rpy: [3.14159265, 0, 1.5707963]}
duration_s: 30
seed: 1
friction: 0.4
