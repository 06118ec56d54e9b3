<?xml version="1.0"?>
<robot name="rr4rr">
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="black"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="green"><color rgba="0.20 0.62 0.35 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.15 1"/></material>
  <link name="base_link">
    <visual>
      <origin xyz="0.0 0.0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.44"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <link name="L1">
    <inertial>
      <origin xyz="0.25 0.0 0.0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.104" ixy="0" ixz="0" iyy="0.104" iyz="0" izz="0.104"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0.0 0.44" rpy="0 0 0"/>
      <geometry><box size="0.58 0.04 0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="J1" type="revolute">
    <parent link="base_link"/>
    <child link="L1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="1.9198621771937625" effort="1000" velocity="100"/>
  </joint>
  <link name="L2">
    <inertial>
      <origin xyz="0.0 0.0 0.7" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0011"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.6900000000000001" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.5"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="J2" type="revolute">
    <parent link="L1"/>
    <child link="L2"/>
    <origin xyz="0.5 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.530727415391778" upper="2.530727415391778" effort="1000" velocity="100"/>
  </joint>
  <link name="L3">
    <inertial>
      <origin xyz="0.25 0.0 0.0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.0417" iyz="0" izz="0.0417"/>
    </inertial>
    <visual>
      <origin xyz="0.25 -0.04 0.0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.02 0.04"/></geometry>
      <material name="green"/>
    </visual>
  </link>
  <joint name="J3" type="revolute">
    <parent link="L2"/>
    <child link="L3"/>
    <origin xyz="0.0 0.0 0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="1000" velocity="100"/>
  </joint>
  <link name="L5">
    <inertial>
      <origin xyz="0.0 0.0 -0.2" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0013"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.44"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.5"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="P35" type="revolute">
    <parent link="L3"/>
    <child link="L5"/>
    <origin xyz="0.5 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1000" velocity="100"/>
  </joint>
  <link name="L6">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="5.12e-05" ixy="0" ixz="0" iyy="5.12e-05" iyz="0" izz="5.12e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="J4" type="revolute">
    <parent link="L5"/>
    <child link="L6"/>
    <origin xyz="0.0 0.0 -0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="100"/>
  </joint>
  <link name="L4">
    <inertial>
      <origin xyz="0.25 0.0 0.0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.0417" iyz="0" izz="0.0417"/>
    </inertial>
    <visual>
      <origin xyz="0.25 -0.04 0.0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.02 0.04"/></geometry>
      <material name="green"/>
    </visual>
  </link>
  <joint name="P24" type="revolute">
    <parent link="L2"/>
    <child link="L4"/>
    <origin xyz="0.0 0.0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1000" velocity="100"/>
  </joint>
  <link name="ee">
  </link>
  <joint name="ee_fixed" type="fixed">
    <parent link="L6"/>
    <child link="ee"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
  </joint>
  <link name="cut_L4">
  </link>
  <joint name="cut_L4_fixed" type="fixed">
    <parent link="L4"/>
    <child link="cut_L4"/>
    <origin xyz="0.5 0.0 0.0" rpy="0 0 0"/>
  </joint>
  <link name="cut_L5">
  </link>
  <joint name="cut_L5_fixed" type="fixed">
    <parent link="L5"/>
    <child link="cut_L5"/>
    <origin xyz="0.0 0.0 -0.4" rpy="0 0 0"/>
  </joint>
  <link name="pivot24">
  </link>
  <joint name="pivot24_fixed" type="fixed">
    <parent link="L2"/>
    <child link="pivot24"/>
    <origin xyz="0.0 0.0 0.5" rpy="0 0 0"/>
  </joint>
</robot>
