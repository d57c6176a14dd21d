<?xml version="1.0"?>
<!-- Bad input fixture: a wheel of mass -0.2 kg (docs/errors.md). -->
<robot name="diffbot">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.02 0 0.06" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0214" ixy="0" ixz="0" iyy="0.0321" iyz="0" izz="0.0492"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.30 0.20 0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.30 0.20 0.08"/></geometry>
    </collision>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.13 0.05" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.5" velocity="20.0"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <mass value="-0.2"/>
      <inertia ixx="0.000140" ixy="0" ixz="0" iyy="0.000140" iyz="0" izz="0.000250"/>
    </inertial>
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.13 0.05" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.5" velocity="20.0"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.000140" ixy="0" ixz="0" iyy="0.000140" iyz="0" izz="0.000250"/>
    </inertial>
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.14 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="caster_link">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/>
    </inertial>
    <collision>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
</robot>
