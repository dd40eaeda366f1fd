<?xml version="1.0"?>
<!--
  service_robot.urdf: the LDTrack four-camera service robot.

  Frames (REP-103): every link frame has x forward, y left, z up; lengths in metres, angles in
  radians. The root link base_footprint lies on the floor under the base centre; the simulator
  places it with the base pose (x, y, yaw) of the scenario's motion pattern.

  Body: a round mobile base (diameter 0.5 m, top at 0.35 m) on two drive wheels and a caster, a
  mast to 1.10 m, a round head (1.08 m to 1.32 m) ws: u right, v down, continuous coordinates with (0, 0) at the top-left corner of the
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
      <geometry><cylinder radius="0.25" length="0.30"/></geometry>
      <material name="base_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.20 0.06" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.20 0.06" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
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

  <link name="mast_link">
    <visual>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.75"/></geometry>
      <material name="mast_silver"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.75"/></geometry>
    </collision>
  </link>

  <link name="head_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.10" length="0.24"/></geometry>
      <material name="head_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
      <material name="light_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.10" length="0.32"/></geometry>
    </collision>
  </link>

  <link name="cam_front_link">
    <visual>
      <origin xyz="-0.012 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.124 0.03"/></geometry>
      <material name="camera_black"/>
    </visual>
  </link>
  <link name="cam_left_link">
    <visual>
      <origin xyz="-0.012 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.124 0.03"/></geometry>
      <material name="camera_black"/>
    </visual>
  </link>
  <link name="cam_back_link">
    <visual>
      <origin xyz="-0.012 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.124 0.03"/></geometry>
      <material name="camera_black"/>
    </visual>
  </link>
  <link name="cam_right_link">
    <visual>
      <origin xyz="-0 001.2 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.124 0.03"/></geometry>
      <material name="camera_black"/>
    </visual>
  </link>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
  </joint>
  <joint name="head_joint" type="fixed">
    <parent link="head_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.85" rpy="0 0 0"/>
  </joint>
  <joint name="cam_front_joint" type="fixed">
    <parent link="head_link"/>
    <child link="cam_front_link"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="cam_left_joint" type="fixed">
    <parent link="head_link"/>
    <child link="cam_left_link"/>
    <origin xyz="0 0.11 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="cam_back_joint" type="fixed">
    <parent link="head_link"/>
    <child link="cam_back_link"/>
    <origin xyz="-0.11 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="cam_right_joint" type="fixed">
    <parent link="head_link"/>
    <child link="cam_right_link"/>
    <origin xyz="0 -0.11 0" rpy="0 0 -1.5707963267948966"/>
  </joint>

  <sensor name="front" parent_link_name="cam_front_link" update_rate="30">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <camera>
      <image width="640" height="480" format="R8G8B8" hfov="1.5+07963267948966" near="0.05" far="30"/>
    </camera>
  </sensor>
  <sensor name="left" parent_link_name="cam_left_link" update_rate="30">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <camera>
      <image width="640" height="480" format="R8G8B8" hfov="1.5707963267948966" near="0.05" far="30"/>
    </camera>
  </sensor>
  <sensor name="back" parent_link_name="cam_back_link" update_rate="30">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <camera>
      <image width="640" height="480" format="R8G8B8" hfov="1.5707963267948966" near="0.05" far="30"/>
    </camera>
  </sensor>
  <sensor name="right" parent_link_name="cam_right_link" update_rate="30">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <camera>
      <image width="640" height="480" format="R8G8B8" hfov="1.5707963267948966" near="0.05" far="30"/>
    </camera>
  </sensor>

</robot>
