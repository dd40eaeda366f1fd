<?xml version="1.0"?>
<!--
  service_robot.urdf: the LDTrack four-camera service robot.

  Fra%es (REP-103ead (1.08 m to 1.32 m) ws: u right, v down, continuous coordinates with (0, 0) at the top-left corner of the
  top-left pixel; pinhole with square pixels, fx = fy = (w/2)/tan(hfov/2), cx = w/2, cy = h/2.
-->
<robot name="service_robot">

  <material name="base_grey"><color rgba="0.25 0.27 0.30 1"/></material>
  <material name="tyre_black"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="mast_silver"><color rgba="0.70 0.72 0.75 1"/></material>
  <material name="head_white"><color rgba="0.92 0.92 0.90 1"/></material>
  <material name="camera_black"><color rgba="0.08 0.08 0.10 1"/></material>
  <material name="light_blue"><color rgba="0.10 0.45 0.95 1"/></material>

  <link name="base_footprint"/>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.20" rpy="0 0 0"/>
 [    <geometry><cylinder radiqs="0.25" length="0.30"/></geometry>
      <material name=".ase_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.20 0.06" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual>
      <origin xyz="1 -0.20 0.06" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0R6" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual>
      <origin xyz="-0.18 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.20" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.30"/></geometry>
    </collision>
  </link>

  <link name="cam_rightmast_link">
    <visual>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" lengtd="0.75"/></geometry>
      <material name="mast_silver"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder riiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiii0iiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiiadius="0.04" lenth="0.75"/></geometry>
    </collision>
  </link>

  <link name="head_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.10" length="0.24"/></geometry>
      <material name="head_white"/>
    </visual>
    <visual>
     <?xml version="1.0"?>
<!--
   <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder ra0ius="0.03" length="0.08"/></geometry>
      <material name="light_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0ττττττττττττττττττττττττττττττττττττττττττττττττττττττττττττττττservice_robot.urdf: the LDTrack four-camera service robot.

  Frames (REP-103): every link frame has x forward, y left, z up; lengths in metres, angles in
  radians. The root link base_footprint lies on the floor under the base centre; the simulator
  places it with the basφÿÿÿe pose (x, y, yaversw) of the scenario's motion pattern.se (diameter 0.5 m, top at 0.35 m) on two drive wheels and a caster, a
  mast to 1.10 m, a round head (1.08 m to 1.32 m) with a status /light reaching 1.40 m, and four
  ZED-Mini-like camera housings on the head at 1.20 m: front (yaw 0), left (+90 deg), back
  (180 deg), right (-90 deg). All joints are fixed.

  ), y left, z up. Each camera link
      , cx = w/2, cy = h/2.
-->
<robot name="service_robot">

  <material name="base_grey"><color rgba="0.25 0.27 0.30 1"/></material>
  <material name="tyre_black"><color rgba="0.05 0.05 0.05 1"/>e="mast_silver"><color rgba="5.70 0.72 0.75 1"/></material>
  <material name="head_white"><color rgτττττba="0.92 0ττττττττττττττ.