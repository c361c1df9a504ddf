<?xml version="1.0"?>
<!-- palpate robot model: KUKA LWR 4+-like 7-DOF arm, fixed base, no tactile skin.
     Written for palpate from the robots' public kinematic and dynamic parameters:
     kinematics, limits, efforts and velocities of the CentroEPiaggio description (A2 axis at
     0.3105 m, A3 at 0.7105, A5 at 1.1005, flange at 1.1785 above the base at q = 0; all joint
     frames aligned, axes z, -y, z, +y, z, -y, z); masses, centres of mass and most inertias from the
     CAD export of rtt_lwr, moved into these link frames (its frames 1, 3, 5 sit 8 / 8.5 mm lower).
     Link 1 uses the CAD tensor divided by 10 (as published it is 10x link 3's, a typo); links 6
     and 7 use solid-cylinder estimates (r 0.07 h 0.12; r 0.04 h 0.05) in place of unphysical values.
     Damping 0.2 N·m·s/rad (rtt_lwr's range), no joint friction.
     Collision: spheres and cylinders as in the CentroEPiaggio description; link 7 (the flange
     frame) is a cylinder ending at the flange face so the hand mounts on it. -->
<robot name="lwr">
  <!-- Base frame at the bottom of the robot base, z up. -->
  <link name="lwr_base">
    <inertial>
      <origin xyz="-0.0006 0 0.0482"/>
      <mass value="1.2103"/>
      <inertia ixx="2.6260e-02" ixy="0" ixz="0" iyy="2.8070e-02" iyz="0" izz="3.0700e-02"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.055"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
    </collision>
  </link>
  <link name="lwr_link_1">
    <inertial>
      <origin xyz="0 0.0233 0.1101"/>
      <mass value="2.3034"/>
      <inertia ixx="1.5610e-02" ixy="0" ixz="0" iyy="1.5350e-02" iyz="3.1900e-03" izz="4.4070e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06 0.2"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0.1" rpy="-0.2915 0 0"/>
      <geometry><cylinder radius="0.07" length="0.208"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a1" type="revolute">
    <parent link="lwr_base"/>
    <child link="lwr_link_1"/>
    <origin xyz="0 0 0.11"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="176" velocity="1.9199"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwr_link_2">
    <inertial>
      <origin xyz="0 -0.0327 0.0737"/>
      <mass value="2.3034"/>
      <inertia ixx="1.4230e-02" ixy="0" ixz="0" iyy="1.4130e-02" iyz="2.3000e-03" izz="4.2480e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.06 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03 0.1" rpy="-0.2915 0 0"/>
      <geometry><cylinder radius="0.07" length="0.208"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a2" type="revolute">
    <parent link="lwr_link_1"/>
    <child link="lwr_link_2"/>
    <origin xyz="0 0 0.2005"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="176" velocity="1.9199"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwr_link_3">
    <inertial>
      <origin xyz="0 -0.0233 0.1097"/>
      <mass value="2.3034"/>
      <inertia ixx="1.5610e-02" ixy="0" ixz="0" iyy="1.5350e-02" iyz="-3.2000e-03" izz="4.4070e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.06 0.2"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03 0.1" rpy="0.2915 0 0"/>
      <geometry><cylinder radius="0.07" length="0.208"/></geometry>
    </collision>
  </link>
  <joint name="lwr_e1" type="revolute">
    <parent link="lwr_link_2"/>
    <child link="lwr_link_3"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2.234"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwr_link_4">
    <inertial>
      <origin xyz="0 0.0327 0.0737"/>
      <mass value="2.3034"/>
      <inertia ixx="1.4230e-02" ixy="0" ixz="0" iyy="1.4130e-02" iyz="2.3000e-03" izz="4.2480e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0.1" rpy="0.2915 0 0"/>
      <geometry><cylinder radius="0.07" length="0.208"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a3" type="revolute">
    <parent link="lwr_link_3"/>
    <child link="lwr_link_4"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="100" velocity="2.234"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwr_link_5">
    <inertial>
      <origin xyz="0 0.0208 0.0777"/>
      <mass value="1.6006"/>
      <inertia ixx="8.8080e-03" ixy="0" ixz="0" iyy="8.1350e-03" iyz="2.6000e-03" izz="3.5970e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04 0.19"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02 0.095" rpy="-0.207 0 0"/>
      <geometry><cylinder radius="0.07" length="0.198"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a4" type="revolute">
    <parent link="lwr_link_4"/>
    <child link="lwr_link_5"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="3.5605"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwr_link_6">
    <inertial>
      <origin xyz="0 -0.0045 -0.003"/>
      <mass value="1.493"/>
      <inertia ixx="3.6205e-03" ixy="0" ixz="0" iyy="3.6205e-03" iyz="0" izz="3.6579e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.01 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a5" type="revolute">
    <parent link="lwr_link_5"/>
    <child link="lwr_link_6"/>
    <origin xyz="0 0 0.19"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="38" velocity="3.2114"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <!-- The flange: the hand mounts on this frame (z out of the flange face). -->
  <link name="lwr_link_7">
    <inertial>
      <origin xyz="0 0 -0.0158"/>
      <mass value="0.1087"/>
      <inertia ixx="6.6126e-05" ixy="0" ixz="0" iyy="6.6126e-05" iyz="0" izz="8.6960e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="lwr_a6" type="revolute">
    <parent link="lwr_link_6"/>
    <child link="lwr_link_7"/>
    <origin xyz="0 0 0.078"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="38" velocity="3.2114"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
</robot>
