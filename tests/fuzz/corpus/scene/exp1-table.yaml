name: exp1-table
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.5, 0, 0.35]}
initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,
  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,
  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,
  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25, thumb_joint_0: 0.3}
object: {mesh: ../objects/table-bump.ply, placement_noise: {xy_m: 0.005, yaw_rad: 0.035}}
sensor:
  tactile_links: [palm, index_link_1, index_link_2, index_link_3, index_tip, middle_link_1, middle_link_2,
                  middle_link_3, middle_tip, ring_link_1, ring_link_2, ring_link_3, ring_tip]
controller:
  name: active
  parameters: {arm_force_limit_N: 1.0, arm_force_admittance_m_s_N: 0.3, arm_speed_m_s: 0.02, reference_timeout_s: 15}
references:
  - {xyz: [-0.12, -0.045, 0.20], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.12, -0.045, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, -0.045, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, 0.04, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.12, 0.04, 0.155], rpy: [3.14159265, 0, 0]}
duration_s: 35
seed: 1
friction: 0.4
