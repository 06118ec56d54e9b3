<?xml version="1.0"?>
<!-- Inline vertical slider-crank in the x-z plane, gravity -z. Crank r = 0.08 m about -y at the origin,
     rod L = 0.25 m, slider (3 kg) on a vertical guide through the crank pivot (prismatic along z).
     Zero configuration assembled: crank along +x, slider at z = sqrt(L^2 - r^2) = 0.23685 m,
     rod at absolute angle atan2(0.23685, -0.08) = 1.8965 rad. -->
<robot name="slider_crank">
  <link name="base"/>
  <link name="crank_link">
    <inertial><origin xyz="0.04 0 0"/><mass value="0.3"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1.7e-4" iyz="0" izz="1.7e-4"/></inertial>
    <visual><origin xyz="0.04 0 0"/><geometry><box size="0.08 0.01 0.02"/></geometry></visual>
  </link>
  <joint name="crank" type="revolute">
    <parent link="base"/><child link="crank_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-20" upper="20" effort="50" velocity="50"/>
  </joint>
  <link name="rod_link">
    <inertial><origin xyz="0.125 0 0"/><mass value="0.5"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="2.6e-3" iyz="0" izz="2.6e-3"/></inertial>
    <visual><origin xyz="0.125 0 0"/><geometry><box size="0.25 0.01 0.02"/></geometry></visual>
  </link>
  <joint name="rod_pin" type="revolute">
    <parent link="crank_link"/><child link="rod_link"/>
    <origin xyz="0.08 0 0" rpy="0 -1.8965258140895267 0"/><axis xyz="0 -1 0"/>
    <limit lower="-20" upper="20" effort="50" velocity="50"/>
  </joint>
  <link name="slider_link">
    <inertial><origin xyz="0 0 0"/><mass value="3.0"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="slider_link"/>
    <origin xyz="0 0 0.2368543856465402" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="500" velocity="5"/>
  </joint>
  <link name="cut_rod"/>
  <joint name="cut_rod_fixed" type="fixed">
    <parent link="rod_link"/><child link="cut_rod"/><origin xyz="0.25 0 0"/>
  </joint>
  <link name="cut_slider"/>
  <joint name="cut_slider_fixed" type="fixed">
    <parent link="slider_link"/><child link="cut_slider"/><origin xyz="0 0 0"/>
  </joint>
  <link name="anchor_top"/>
  <joint name="anchor_top_fixed" type="fixed">
    <parent link="base"/><child link="anchor_top"/><origin xyz="0.10 0 0.60"/>
  </joint>
  <link name="anchor_low"/>
  <joint name="anchor_low_fixed" type="fixed">
    <parent link="base"/><child link="anchor_low"/><origin xyz="-0.10 0 -0.10"/>
  </joint>
  <link name="spring_slider"/>
  <joint name="spring_slider_fixed" type="fixed">
    <parent link="slider_link"/><child link="spring_slider"/><origin xyz="0.03 0 0"/>
  </joint>
  <link name="spring_crank"/>
  <joint name="spring_crank_fixed" type="fixed">
    <parent link="crank_link"/><child link="spring_crank"/><origin xyz="0.06 0 0"/>
  </joint>
</robot>
