<?xml version="1.0"?>
<!-- A test arm with prismatic joints along coordinate axes (with and without a rotated
     placement) between revolute joints about x, y and z, for the joint-frame algorithms'
     coordinate-axis paths. -->
<robot name="slider_arm">
  <link name="base"/>
  <link name="carriage">
    <inertial><origin xyz="0.03 -0.02 0.05" rpy="0.2 0.1 -0.3"/><mass value="4"/><inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.03"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.1 0.02 0.01"/><mass value="2.5"/><inertia ixx="0.006" ixy="0.0004" ixz="0" iyy="0.02" iyz="0.0002" izz="0.021"/></inertial>
  </link>
  <link name="slide">
    <inertial><origin xyz="0 0.01 0.08" rpy="-0.1 0.3 0.2"/><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0.0003" iyy="0.0035" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="0.02 0 0.03"/><mass value="0.5"/><inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0005" iyz="0.00002" izz="0.0003"/></inertial>
  </link>
  <link name="flange">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.00015"/></inertial>
  </link>
  <joint name="rail" type="prismatic">
    <parent link="base"/><child link="carriage"/><origin xyz="0.1 0.2 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="500" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="carriage"/><child link="upper"/><origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="2"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="upper"/><child link="slide"/><origin xyz="0.3 0 0" rpy="0 -1.5707963267948966 0.4"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.4" effort="200" velocity="1"/>
  </joint>
  <joint name="wrist_roll" type="revolute">
    <parent link="slide"/><child link="wrist"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/>
  </joint>
  <joint name="lift" type="prismatic">
    <parent link="wrist"/><child link="flange"/><origin xyz="0.05 0 0.05" rpy="0.3 0.2 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.1" effort="50" velocity="1"/>
  </joint>
</robot>
