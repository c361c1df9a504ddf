# Exp 2's protocol (the thesis, §4.4.1, as data/scenes/exp2-cup1.yaml) on a straight mug of 0.100 m inside, with a handle,
# narrower than the hand's finger row at rest (the force-regulation scenes:
# everyday cups and mugs are 0.07-0.10 m inside). The depths are cup1's,
# measured from this cup's rim top (z = 0.103 m).
name: exp2-mug-100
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
  mesh: ../objects/mug-100.ply
  pose: {xyz: [0, 0, 0]}
controller:
  name: active
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15,
    arm_angular_speed_rad_s: 0.1}
references:
  - {xyz: [-0.012, 0, 0.30], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.185], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.160], rpy: [3.14159265, 0, 0], until_touching: [index_link_0, middle_link_0, ring_link_0]}
  - {xyz: [0, -0.012, 0.160], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0, -0.012, 0.30], rpy: [3.14159265, 0, 1.5707963]}
duration_s: 30
seed: 1
# Smooth cup and skin (a contact's coefficient is 0.4 × 0.4): with more
# friction, tips stick to the wall and the other links cannot follow.
friction: 0.4
