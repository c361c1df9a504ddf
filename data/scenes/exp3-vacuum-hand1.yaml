# Exp 3 (the thesis, §4.4.1): the vacuum-cleaning robot (concave dust-holder pocket), explored with Hand 1 (flexion limits released) by the active controller:
# palm down, fingers slightly bent, the torque-controlled arm strokes the
# object's top along two lines. 35 s.
name: exp3-vacuum-hand1
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro-released.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.5, 0, 0.35]}
initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,
  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,
  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,
  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25,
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
# For `palpate explore --strategy random|next-best-touch` (data/sweeps/autonomous.yaml):
# the box known to hold the vacuum robot (0.34 m across, 0.09 m tall), the budget, and the
# planner's arm, held stiff and faster than the references' strokes.
exploration:
  strategy: fixed
  region: {center: [0, 0, 0.045], size: [0.36, 0.36, 0.1]}
  budget_s: 120
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200,
    arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 15,
    reference_settle_timeout_s: 2}
duration_s: 35
seed: 1
friction: 0.4
