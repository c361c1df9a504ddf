# Exp 1 (the thesis, §4.4.1): the hand, palm down with its fingers slightly bent,
# strokes the top of the table with the bump, two lines 85 mm apart, while
# the torque-controlled arm tracks the references by impedance in the null
# space of the contacts. The thumb is unused (not tactile). 35 s.
# The strokes hold the palm 0.105 m above the top (z 0.155), low enough for
# each finger's distal link to lie on the table beside its tip: the thesis
# has two links per finger on average (higher, only the tips touch; lower,
# the bump is missed: docs/NOTES.md, "Scenes").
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
# Each run sets the object down anew (the thesis repeats each Exp 1
# exploration 10 times): 5 mm and 2° (standard deviations), drawn from the seed.
object: {mesh: ../objects/table-bump.ply, placement_noise: {xy_m: 0.005, yaw_rad: 0.035}}
sensor:
  # Taxels 4 mm apart on every face: fingers touch with sides and backs too (docs/NOTES.md).
  taxel_pitch_m: 0.004
  taxel_faces: all
  tactile_links: [palm, index_link_1, index_link_2, index_link_3, index_tip, middle_link_1, middle_link_2,
                  middle_link_3, middle_tip, ring_link_1, ring_link_2, ring_link_3, ring_tip]
controller:
  name: active
  # Surface following (the thesis adapts the tracked frame from the contacts):
  # a contact above 1 N backs the palm's target away along its normal at
  # 0.3 m/s per newton of excess; without it the strokes jam on the bump or
  # the spheres' slopes in some placements (docs/NOTES.md, "Scenes").
  parameters: {arm_force_limit_N: 1.0, arm_force_admittance_m_s_N: 0.3, arm_speed_m_s: 0.02, reference_timeout_s: 15}
references:
  - {xyz: [-0.12, -0.045, 0.20], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.12, -0.045, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, -0.045, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.08, 0.04, 0.155], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.12, 0.04, 0.155], rpy: [3.14159265, 0, 0]}
# For `palpate explore --strategy random|next-best-touch` (data/sweeps/autonomous.yaml):
# the box known to hold the table (0.3 m square, top at z 0.05), the budget, and the
# planner's arm, held stiff and faster than the references' strokes.
exploration:
  strategy: fixed
  region: {center: [0, 0, 0.035], size: [0.32, 0.32, 0.07]}
  budget_s: 120
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200,
    arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 15,
    reference_settle_timeout_s: 2}
duration_s: 35
seed: 1
friction: 0.4
