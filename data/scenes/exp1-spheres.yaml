# Exp 1 (the thesis, §4.4.1): the shape made of five spheres. The torque-controlled
# arm tracks reference frames around it: a stroke over the top palm down,
# then approaches tilted by 0.6 rad from the -y, +y and -x sides, so the
# hand changes orientation to reach different faces. The thumb is unused.
name: exp1-spheres
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.5, 0, 0.4]}
initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,
  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,
  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,
  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25, thumb_joint_0: 0.3}
# Each run sets the object down anew (the thesis repeats each Exp 1
# exploration 10 times): 5 mm and 2° (standard deviations), drawn from the seed.
object: {mesh: ../objects/spheres.ply, placement_noise: {xy_m: 0.005, yaw_rad: 0.035}}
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
  parameters: {arm_force_limit_N: 1.0, arm_force_admittance_m_s_N: 0.3, arm_speed_m_s: 0.03, arm_angular_speed_rad_s: 0.3, reference_timeout_s: 7}
# The first frame holds the fingertips 2.5 cm above the small top sphere, so
# that the index tip does not strike it on the way in; the other frames hold
# the palm close to the faces (docs/NOTES.md, "Scenes").
references:
  - {xyz: [-0.06, 0, 0.345], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.06, 0, 0.270], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.06, 0, 0.270], rpy: [3.14159265, 0, 0]}
  - {xyz: [0.02, -0.159, 0.295], rpy: [3.74159265, 0, 0]}
  - {xyz: [0.02, -0.159, 0.267], rpy: [3.74159265, 0, 0]}
  - {xyz: [-0.055, 0.177, 0.275], rpy: [2.54159265, 0, 0]}
  - {xyz: [-0.055, 0.177, 0.225], rpy: [2.54159265, 0, 0]}
  - {xyz: [-0.157, 0.075, 0.265], rpy: [3.14159265, -0.6, 0]}
  - {xyz: [-0.157, 0.075, 0.225], rpy: [3.14159265, -0.6, 0]}
# For `palpate explore --strategy random|next-best-touch` (data/sweeps/autonomous.yaml):
# the box known to hold the spheres (0.26 x 0.22 m, 0.195 m tall), the budget, and the
# planner's arm, held stiff and faster than the references' strokes.
exploration:
  strategy: fixed
  region: {center: [0.02, 0.015, 0.1], size: [0.28, 0.24, 0.2]}
  budget_s: 120
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200,
    arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 15,
    reference_settle_timeout_s: 2}
duration_s: 50
seed: 1
friction: 0.4
