<robot name="gripper">
  <link name="palm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f1"><collision><geometry><box size="0.1 0.02 0.02"/></geometry></collision></link>
  <link name="f2"><collision><geometry><cylinder radius="0.01" length="0.05"/></geometry></collision></link>
  <link name="f3"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="a" type="revolute"><parent link="palm"/><child link="f1"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="2"/></joint>
  <joint name="b" type="revolute"><parent link="f1"/><child link="f2"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="3"/>
    <mimic joint="a" multiplier="2" offset="0.1"/></joint>
  <joint name="c" type="prismatic"><parent link="palm"/><child link="f3"/><origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
    <mimic joint="a" multiplier="-0.25"/></joint>
</robot>
