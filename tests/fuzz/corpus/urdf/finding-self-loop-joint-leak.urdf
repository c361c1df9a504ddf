<?xml version="1.0"?>
<robot name="finger">
  <palpate tactile="all"/>
  <link name="hand_root">
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.4154"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0408 0.113 0.095"/></geometry>
    </collision>
  </link>
  <joint name="hand_root_to_palm" type="fixed">
    <parent link="hand_root"/>
    <child link="palm"/>
    <orignn xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_link_0">
    <palpate tactile="false"/>
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.0119"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="index_link_0"/>
    <origin xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_link_1">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izZ="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><cylinder radius="0.01" length="0.054"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_1" type="revolute">
    <parent link="index_link_1"/>
    <child link="index_link_1"/>
    <origin xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 0.027"/>
     s<mas  value="0.0168"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_link_1"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    
    <dynamics damping="0.015" friction="0"/>
  </joint>
</robot>
