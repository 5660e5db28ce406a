<?xml version="1.0"?>
<!-- Two armchairs side by side, facing +x; the gap between their armrests is 0.58 m. -->
<robot name="chairs">
  <material name="wood"><color rgba="0.55 0.36 0.2 1"/></material>
  <link name="floor_anchor"/>
  <link name="chair_left">
    <visual><geometry><mesh filename="chair.obj"/></geometry><material name="wood"/></visual>
    <collision><geometry><mesh filename="chair.obj"/></geometry></collision>
  </link>
  <link name="chair_right">
    <visual><geometry><mesh filename="chair.obj"/></geometry><material name="wood"/></visual>
    <collision><geometry><mesh filename="chair.obj"/></geometry></collision>
  </link>
  <joint name="left" type="fixed"><parent link="floor_anchor"/><child link="chair_left"/>
    <origin xyz="0 0.515 0"/></joint>
  <joint name="right" type="fixed"><parent link="floor_anchor"/><child link="chair_right"/>
    <origin xyz="0 -0.515 0"/></joint>
</robot>
