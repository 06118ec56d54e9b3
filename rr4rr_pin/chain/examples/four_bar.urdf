<?xml version="1.0"?>
<!--
  A planar four-bar crank-rocker, as the URDF of its open-chain equivalent
  (loaded with four_bar.loop.toml, which closes it at the coupler-rocker pin).

  Plane of motion: x-z, gravity along -z. Seen from the front (x to the right,
  z up, y into the screen) every joint turns counter-clockwise for a positive
  angle: the joint axes are -y.

  Lengths [m] (pin to pin): ground d = 0.30 (crank pivot O2 at the origin,
  rocker pivot O4 at x = d), crank a = 0.10, coupler b = 0.35, rocker c = 0.25.
  Grashof: s + l = 0.10 + 0.35 = 0.45 <= p + q = 0.30 + 0.25 = 0.55, and the
  shortest link is the crank, next to the ground: a crank-rocker (the crank
  turns fully, the rocker oscillates).

  Links: uniform steel bars (rho = 7850 kg/m^3) of section 15 mm (y) x 25 mm
  (in the plane), COM at mid-length on the pin line, inertia of a box
  m (L^2 + h^2) / 12 about y. Each link frame has its x axis along the link,
  from its proximal pin.

  The zero configuration is assembled, on the open branch: at crank = 0 the
  crank lies along the ground line and the coupler-rocker pin B is above it,
  B = (0.35, sqrt(0.06)). The joint origins carry the absolute link angles
  there, theta3_0 = atan2(sqrt(0.06), 0.25) = 0.7751933733103613 rad (coupler)
  and theta4_0 = atan2(sqrt(0.06), 0.05) = 1.369438406004566 rad (rocker), as
  a pitch of -theta (a rotation about +y by -theta turns x by +theta about -y).
  So coupler_pin = theta3 - theta2 - theta3_0 and rocker_pivot = theta4 - theta4_0
  in terms of the absolute angles theta2, theta3, theta4 of the textbook.
  This is the rule for any closed-chain URDF: the zero configuration should
  assemble, on the wanted branch, because the branch is fixed by continuation
  from it. Otherwise give a closed configuration instead: reference = [...]
  (nq values in Pinocchio's q order, here crank, coupler_pin, rocker_pivot) in
  the loop sidecar, or reference= in Python (see docs/chains.md).

  Frames: cut_coupler / cut_rocker are the two halves of the cut pin B;
  spring_ground (on the ground) and spring_coupler (on the coupler plate, off
  the pin line) are the ends of an optional spring.
-->
<robot name="four_bar">
  <material name="black"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.15 1"/></material>
  <material name="green"><color rgba="0.20 0.62 0.35 1"/></material>

  <link name="base">
    <visual>
      <origin xyz="0.15 0.03 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.36 0.015 0.015"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <link name="crank_link">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.294375"/>
      <inertia ixx="2.08515625e-05" ixy="0" ixz="0" iyy="2.6064453125e-04" iyz="0" izz="2.5083203125e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.05 -0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.015 0.025"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="crank" type="revolute">
    <parent link="base"/>
    <child link="crank_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <link name="coupler_link">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="1.0303125"/>
      <inertia ixx="7.298046875e-05" ixy="0" ixz="0" iyy="1.0571435546875e-02" iyz="0" izz="1.0537091796875e-02"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.015 0.025"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="coupler_pin" type="revolute">
    <parent link="crank_link"/>
    <child link="coupler_link"/>
    <origin xyz="0.10 0 0" rpy="0 -0.7751933733103613 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <link name="rocker_link">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.7359375"/>
      <inertia ixx="5.212890625e-05" ixy="0" ixz="0" iyy="3.871337890625e-03" iyz="0" izz="3.846806640625e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.25 0.015 0.025"/></geometry>
      <material name="green"/>
    </visual>
  </link>
  <joint name="rocker_pivot" type="revolute">
    <parent link="base"/>
    <child link="rocker_link"/>
    <origin xyz="0.30 0 0" rpy="0 -1.369438406004566 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <!-- The cut pin B: its coupler half and its rocker half. -->
  <link name="cut_coupler"/>
  <joint name="cut_coupler_fixed" type="fixed">
    <parent link="coupler_link"/>
    <child link="cut_coupler"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="cut_rocker"/>
  <joint name="cut_rocker_fixed" type="fixed">
    <parent link="rocker_link"/>
    <child link="cut_rocker"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Spring ends: a ground anchor below the ground line, beyond the rocker pivot, and a
       point of the coupler plate, 40 mm off its pin line. -->
  <link name="spring_ground">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="spring_ground_fixed" type="fixed">
    <parent link="base"/>
    <child link="spring_ground"/>
    <origin xyz="0.40 0 -0.20" rpy="0 0 0"/>
  </joint>
  <link name="spring_coupler"/>
  <joint name="spring_coupler_fixed" type="fixed">
    <parent link="coupler_link"/>
    <child link="spring_coupler"/>
    <origin xyz="0.20 0 0.04" rpy="0 0 0"/>
  </joint>
</robot>
