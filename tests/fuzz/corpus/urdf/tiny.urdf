<robot name="tiny">
  <link name="base"><visual><geometry><box size="0.5 0.5 1"/></geometry></visual></link>
  <link name="cam_link"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <joint name="cam_joint" type="fixed">
    <parent link="base"/><child link="cam_link"/>
    <origin xyz="0.1 0 1" rpy="0 0 0"/>
  </joint>
  <sensor name="cam_x" parent_link_name="cam_link" update_rate="30">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <camera><image width="640" height="480" hfov="1.5708" near="0.05" far="30"/></camera>
  </sensor>
</robot>
