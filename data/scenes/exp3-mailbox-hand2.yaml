# Exp 3 (the thesis, §4.4.1): the mailbox (sharp edges, a flag), explored with Hand 2 (a fourth finger) by the active controller:
# palm down, fingers slightly bent, the torque-controlled arm strokes the
# roof along its ridge, the row of fingers along it, on two lines. 35 s.
name: exp3-mailbox-hand2
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro-5finger.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.5, 0, 0.5]}
initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,
  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,
  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,
  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25,
  little_joint_1: 0.25, little_joint_2: 0.25, little_joint_3: 0.25,
  thumb_joint_0: 0.3}
object: {mesh: ../objects/mailbox.ply}
sensor:
  # Taxels 4 mm apart on every face: fingers touch with sides and backs too (docs/NOTES.md).
  taxel_pitch_m: 0.004
  taxel_faces: all
controller:
  name: active
  parameters: {arm_speed_m_s: 0.02, reference_timeout_s: 15}
references:
  - {xyz: [-0.12, -0.05, 0.375], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [-0.12, -0.05, 0.345], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0.16, -0.05, 0.345], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0.16, -0.02, 0.345], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [-0.12, -0.02, 0.345], rpy: [3.14159265, 0, 1.5707963]}
duration_s: 35
seed: 1
friction: 0.4
