<?xml version="1.0"?>
<!-- A test arm with the inertials vendor URDFs ship and Pinocchio loads. No moving chain
     joint carries the mount (fixed to the base ahead of the first moving joint, moments
     0.01, 0.01, 0.05 breaking the triangle inequality) nor the antenna (TIAGo's, principal
     moments -3.5e-8, 3.5e-8, 9.1e-8, fixed to a wheel off the base): they enter no
     dynamics. The forearm's smallest principal moment is -1e-12 kg m^2, rounding. -->
<robot name="vendor_inertials">
  <link name="base_link"/>
  <link name="mount">
    <inertial><origin xyz="0 0 0.05"/><mass value="3"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial>
  </link>
  <link name="wheel">
    <inertial><mass value="0.8"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="antenna">
    <inertial><mass value="0.000001"/><inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.02 0 0.15" rpy="0.1 -0.2 0.3"/><mass value="2.5"/><inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.0015" izz="0.012"/></inertial>
  </link>
  <link name="camera">
    <inertial><origin xyz="0.01 0 0"/><mass value="0.3"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.12 0 0.01" rpy="0.4 0.2 -0.1"/><mass value="1.4"/><inertia ixx="-1e-12" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.4"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="tcp"/>

  <joint name="mount_fixed" type="fixed">
    <parent link="base_link"/><child link="mount"/><origin xyz="0 0 0.1"/>
  </joint>
  <joint name="wheel_joint" type="continuous">
    <parent link="base_link"/><child link="wheel"/><origin xyz="0.2 0.1 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="antenna_fixed" type="fixed">
    <parent link="wheel"/><child link="antenna"/><origin xyz="0 0.05 0.02"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="mount"/><child link="upper_arm"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="3"/>
  </joint>
  <joint name="camera_fixed" type="fixed">
    <parent link="upper_arm"/><child link="camera"/><origin xyz="0 0.05 0.2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/><child link="tool"/><origin xyz="0.25 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="4"/>
  </joint>
  <joint name="tcp_fixed" type="fixed">
    <parent link="tool"/><child link="tcp"/><origin xyz="0.1 0 0"/>
  </joint>
</robot>
