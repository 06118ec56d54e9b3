<?xml version="1.0"?>
<!--
  A planar five-bar linkage with two actuated ground pivots (a 2-DoF parallel
  arm), as the URDF of its open-chain equivalent (loaded with
  five_bar.loop.toml, which closes it at the distal-distal pin P).

  Plane of motion: x-z, gravity along -z. Seen from the front (x to the right,
  z up, y into the screen) every joint turns counter-clockwise for a positive
  angle: the joint axes are -y, as in four_bar.urdf.

  Lengths [m] (pin to pin): ground A1 A2 = 0.20 (shoulder pivot A1 at the
  origin, A2 at x = 0.20), proximal links A1 B1 = A2 B2 = 0.15, distal links
  B1 P = B2 P = 0.25. The tree is base - proximal_1 - distal_1 (joints shoulder_1,
  elbow_1) and base - proximal_2 - distal_2 (shoulder_2, elbow_2); the shoulders
  are actuated, the elbows passive.

  Links: uniform steel bars (rho = 7850 kg/m^3) of section 15 mm (y) x 25 mm
  (in the plane), COM at mid-length on the pin line, inertia of a box
  m (L^2 + h^2) / 12 about y, like the four-bar's. Each link frame has its x
  axis along the link, from its proximal pin.

  The zero configuration is assembled, elbows out (B1 left of A1, B2 right of
  A2, P above the line B1 B2), symmetric about x = 0.10: the proximal links at
  the absolute angles phi1_0 = 3 pi / 4 and phi2_0 = pi / 4, so
  B1 = (-s, s), B2 = (0.20 + s, s) with s = 0.15 / sqrt(2), and
  P = (0.10, s + sqrt(0.25^2 - (0.10 + s)^2)) = (0.10, 0.24761740913300168).
  The distal links' absolute angles there are
  psi1_0 = atan2(P_z - s, 0.10 + s) = 0.6018951191282882 rad and
  psi2_0 = pi - psi1_0 = 2.539697534461505 rad. The joint origins carry them as
  pitches of -angle (a rotation about +y by -angle turns x by +angle about -y):
  shoulder_1 -phi1_0, elbow_1 -(psi1_0 - phi1_0) = +1.7542993710640568,
  shoulder_2 -phi2_0, elbow_2 -(psi2_0 - phi2_0) = -1.7542993710640568.
  So the actuated coordinates are the proximal angles from there,
  shoulder_1 = phi1 - 3 pi / 4 and shoulder_2 = phi2 - pi / 4, and
  elbow_i = psi_i - phi_i - (psi_i_0 - phi_i_0). Pinocchio's q order is
  shoulder_1, elbow_1, shoulder_2, elbow_2 (depth first, the child joints of a
  link in the order of their names).

  Where it assembles: everywhere. The loop closes when |B1 B2| <= 0.50, the
  two distal lengths, and |B1 B2| <= A1 A2 + 2 x 0.15 = 0.50 always. The
  passive Jacobian (elbow_1, elbow_2) is singular only where P, B1 and B2 line
  up: the distal links stretched in line (|B1 B2| = 0.50, at the one pair
  shoulder_1 = pi / 4, shoulder_2 = -pi / 4: both proximal links along the
  ground line, pointing away) or folded onto each other (B1 = B2, where the two
  proximal circles cross, at (0.10, +-0.1118)). Continuation keeps the branch
  of the zero configuration on any path that avoids these points. Turning both
  shoulders together by d keeps |B1 B2| = |0.20 + 0.15 sqrt(2) exp(i d)| <=
  0.412; opening them apart (shoulder_1 up, shoulder_2 down) stretches the
  distal links. The working box |shoulder_1| <= 0.5 rad, |shoulder_2| <= 0.5
  rad stays well clear, elbows out: the angle between the two distal links at
  P is between 69 and 155 degrees (155 at the corner (+0.5, -0.5), the nearest
  it comes to the stretched line; 69 at (-0.5, +0.5)), and the determinant of
  the passive Jacobian is at least 0.027 m^2 of its maximum 0.0625.

  Frames: cut_distal_1 / cut_distal_2 are the two halves of the cut pin P;
  spring_ground_1 (on the base, above A1) and spring_distal_1 (on distal_1, off
  its pin line) are the ends of an optional spring on the first side,
  spring_ground_2 and spring_distal_2 the mirror image on the second side. A
  spring of 50 N/m and free length 0.10 m on each side balances much of the
  weight: over the working box the static shoulder torques drop from 2.03 to
  0.84 N m at most (rms 1.52 to 0.38 N m).
-->
<robot name="five_bar">
  <material name="black"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.15 1"/></material>
  <material name="green"><color rgba="0.20 0.62 0.35 1"/></material>

  <link name="base">
    <visual>
      <origin xyz="0.10 0.04 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.26 0.015 0.015"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <!-- First side: A1 - B1 - P -->
  <link name="proximal_1">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="0.4415625"/>
      <inertia ixx="3.127734375e-05" ixy="0" ixz="0" iyy="8.50927734375e-04" iyz="0" izz="8.36208984375e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.075 -0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.015 0.025"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="shoulder_1" type="revolute">
    <parent link="base"/>
    <child link="proximal_1"/>
    <origin xyz="0 0 0" rpy="0 -2.356194490192345 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <link name="distal_1">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.7359375"/>
      <inertia ixx="5.212890625e-05" ixy="0" ixz="0" iyy="3.871337890625e-03" iyz="0" izz="3.846806640625e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.25 0.015 0.025"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="elbow_1" type="revolute">
    <parent link="proximal_1"/>
    <child link="distal_1"/>
    <origin xyz="0.15 0 0" rpy="0 1.7542993710640568 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <!-- Second side: A2 - B2 - P -->
  <link name="proximal_2">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="0.4415625"/>
      <inertia ixx="3.127734375e-05" ixy="0" ixz="0" iyy="8.50927734375e-04" iyz="0" izz="8.36208984375e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.075 -0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.015 0.025"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="shoulder_2" type="revolute">
    <parent link="base"/>
    <child link="proximal_2"/>
    <origin xyz="0.20 0 0" rpy="0 -0.7853981633974483 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <link name="distal_2">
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
  <joint name="elbow_2" type="revolute">
    <parent link="proximal_2"/>
    <child link="distal_2"/>
    <origin xyz="0.15 0 0" rpy="0 -1.7542993710640568 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-10" upper="10" effort="50" velocity="50"/>
  </joint>

  <!-- The cut pin P: its distal_1 half and its distal_2 half. -->
  <link name="cut_distal_1"/>
  <joint name="cut_distal_1_fixed" type="fixed">
    <parent link="distal_1"/>
    <child link="cut_distal_1"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>
  <link name="cut_distal_2"/>
  <joint name="cut_distal_2_fixed" type="fixed">
    <parent link="distal_2"/>
    <child link="cut_distal_2"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Spring ends: ground anchors on a post above each shoulder, and points of the distal
       links 100 mm from their elbows, 20 mm off their pin lines on the upper side. -->
  <link name="spring_ground_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="spring_ground_1_fixed" type="fixed">
    <parent link="base"/>
    <child link="spring_ground_1"/>
    <origin xyz="-0.05 0 0.45" rpy="0 0 0"/>
  </joint>
  <link name="spring_distal_1"/>
  <joint name="spring_distal_1_fixed" type="fixed">
    <parent link="distal_1"/>
    <child link="spring_distal_1"/>
    <origin xyz="0.10 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="spring_ground_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="spring_ground_2_fixed" type="fixed">
    <parent link="base"/>
    <child link="spring_ground_2"/>
    <origin xyz="0.25 0 0.45" rpy="0 0 0"/>
  </joint>
  <link name="spring_distal_2"/>
  <joint name="spring_distal_2_fixed" type="fixed">
    <parent link="distal_2"/>
    <child link="spring_distal_2"/>
    <origin xyz="0.10 0 -0.02" rpy="0 0 0"/>
  </joint>
</robot>
