<?xml version="1.0"?>
<!-- The SCARA arm of scara_dh.yaml written as URDF (link frames on the joint axes).
     Units: m, rad, kg, kg*m^2. -->
<robot name="scara">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="arm1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="6" effort="60"/>
  </joint>
  <link name="arm1">
    <inertial>
      <origin xyz="0.175 0 0.40" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.005" iyy="0.0433" izz="0.0433" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="arm1"/>
    <child link="arm2"/>
    <origin xyz="0.35 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" velocity="6" effort="30"/>
  </joint>
  <link name="arm2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.002" iyy="0.0195" izz="0.0195" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint3" type="prismatic">
    <parent link="arm2"/>
    <child link="quill"/>
    <origin xyz="0.30 0 0" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.25" velocity="1" effort="200"/>
  </joint>
  <link name="quill">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0060" iyy="0.0060" izz="0.0001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="quill"/>
    <child link="wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" velocity="10" effort="5"/>
  </joint>
  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0003" iyy="0.0003" izz="0.0001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist"/>
    <child link="tool"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
