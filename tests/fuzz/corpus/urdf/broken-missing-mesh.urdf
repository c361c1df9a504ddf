<?xml version="1.0"?>
<robot name="finger">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="1"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><mesh filename="no-such.stl"/></geometry>
    </collision>
  </link>
</robot>
