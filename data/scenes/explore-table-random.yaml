# Random touches on the Exp 1 table: the planner knows only the region below,
# a box around the table's top, never the table. Each touch comes along a
# random line into the region until a tactile link touches, presses 3 cm
# further, strokes along the surface felt and backs off
# (experiment/touch_planner.hpp); `--strategy next-best-touch` chooses the
# lines from what the hand has felt. The arm is held stiff (as in Exp 2) and
# travels faster than Exp 1's strokes, so that a touch takes a few seconds.
name: explore-table-random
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
  # Taxels 4 mm apart on every face: fingers touch with sides and backs too (docs/NOTES.md).
  taxel_pitch_m: 0.004
  taxel_faces: all
  tactile_links: [palm, index_link_1, index_link_2, index_link_3, index_tip, middle_link_1, middle_link_2,
                  middle_link_3, middle_tip, ring_link_1, ring_link_2, ring_link_3, ring_tip]
controller:
  name: active
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200,
    arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 10}
exploration:
  strategy: random
  # The table's top (z 0.05, 0.3 m square about the origin), less a margin.
  region: {center: [0, 0, 0.05], size: [0.24, 0.24, 0.06]}
  budget_s: 60
seed: 1
friction: 0.4
