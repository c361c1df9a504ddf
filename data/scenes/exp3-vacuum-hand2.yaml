# Exp 3 (the thesis, §4.4.1): the vacuum-cleaning robot (concave dust-holder pocket), explored with Hand 2 (a fourth finger) by the active controller:
# palm down, fingers slightly bent, the torque-controlled arm strokes the
# object's top along two lines. 35 s.
name: exp3-vacuum-hand2
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro-5finger.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.5, 0, 0.35]}
initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,
  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,
  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,
  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25,
  little_joint_1: 0.25, little_joint_2: 0.25, little_joint_3: 0.25,
  thumb_joint_0: 0.3}
object: {mesh: ../objects/vacuum-robot.ply}
sensor:
  # Taxels 4 mm apart on every face: fingers touch with sides and backs too (docs/NOTES.md).
  taxel_pitch_m: 0.004
  taxel_faces: all
controller:
  name: active
  parameters: {arm_speed_m_s: 0.02, reference_timeout_s: 15}
references:
  - {xyz: [0.08, -0.03, 0.245], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, -0.03, 0.215], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.15, -0.03, 0.215], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.15, 0.05, 0.215], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, 0.05, 0.215], rpy: [3.14159265, 0, 0]}
duration_s: 35
seed: 1
friction: 0.4
