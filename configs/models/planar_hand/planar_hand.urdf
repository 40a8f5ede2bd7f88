<?xml version="1.0"?>
<!-- A planar two-finger hand for the grasping work (Murray, Li, Sastry 1994, ch. 6): a palm
     fixed to the base and two 3-link fingers, all joints about z, so the fingers move in the
     palm's x-y plane. A branching tree: both fingers hang off the palm. Phalanges 50/40/30 mm,
     50/40/30 g, thin rods (radius 8 mm); finger roots 60 mm apart. Units: m, rad, kg, kg*m^2. -->
<robot name="planar_hand">
  <link name="palm">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" iyy="0.0001" izz="0.0002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="left_joint1" type="revolute">
    <parent link="palm"/>
    <child link="left_link1"/>
    <origin xyz="0.05 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.6" velocity="4" effort="1.5"/>
  </joint>
  <link name="left_link1">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.6e-06" iyy="1.12167e-05" izz="1.12167e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/>
    <child link="left_link2"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="0.1" velocity="4" effort="1.5"/>
  </joint>
  <link name="left_link2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.28e-06" iyy="5.97333e-06" izz="5.97333e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="left_joint3" type="revolute">
    <parent link="left_link2"/>
    <child link="left_link3"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="0.1" velocity="4" effort="1.5"/>
  </joint>
  <link name="left_link3">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.6e-07" iyy="2.73e-06" izz="2.73e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="left_tip_joint" type="fixed">
    <parent link="left_link3"/>
    <child link="left_tip"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_tip"/>
  <joint name="right_joint1" type="revolute">
    <parent link="palm"/>
    <child link="right_link1"/>
    <origin xyz="0.05 -0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="0.5" velocity="4" effort="1.5"/>
  </joint>
  <link name="right_link1">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.6e-06" iyy="1.12167e-05" izz="1.12167e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/>
    <child link="right_link2"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="1.6" velocity="4" effort="1.5"/>
  </joint>
  <link name="right_link2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.28e-06" iyy="5.97333e-06" izz="5.97333e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="right_joint3" type="revolute">
    <parent link="right_link2"/>
    <child link="right_link3"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="1.6" velocity="4" effort="1.5"/>
  </joint>
  <link name="right_link3">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.6e-07" iyy="2.73e-06" izz="2.73e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="right_tip_joint" type="fixed">
    <parent link="right_link3"/>
    <child link="right_tip"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_tip"/>
</robot>
