<robot name="r">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="fixed">
    <origin xyz="0 0 &#4294967333;.900000000e" rpy="&#4294967333;s &#4294967333;n 0"/>
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
