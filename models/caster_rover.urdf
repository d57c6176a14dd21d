<?xml version="1.0"?>
<!-- caster_rover: a heavier differential-drive rover, modelled on the Adept MobileRobots
     (formerly ActivMedia) Pioneer 3-DX, but with TWO spherical casters, one front and one
     rear, where the real Pioneer 3-DX has a single rear caster wheel.

     This is an approximation written for this project from the manufacturer's published
     specifications (as remembered, rounded); it is NOT the vendor's description file, and
     no vendor file or mesh was copied. It is licensed like the rest of this repository.

     Published figures used (Pioneer 3-DX data sheet, approximately): body 0.455 x 0.381 x
     0.237 m, 9 kg, drive wheels 0.195 m in diameter, top speed 1.2 m/s.
     Dimensions here:
       - base_link frame on the ground, under the middle of the wheel axle (as diffbot);
       - chassis box 0.45 x 0.32 x 0.15 m, 9.0 kg, from z = 0.05 to 0.20 m (0.32 wide, not
         the data sheet's 0.38 overall width, so that it clears the wheels' inner faces by
         5 mm; overall width with the wheels is 0.41 m);
       - two driven wheels, radius 0.10 m, 0.04 m wide, 0.8 kg each, separation 0.37 m,
         axles at z = 0.10 m; continuous joints about y, limits 12 rad/s (1.2 m/s) and
         6 N m;
       - two caster spheres, radius 0.04 m, 0.1 kg, on fixed joints at x = +0.19 m (front)
         and x = -0.19 m (rear), centres at z = 0.04 m: their bottoms are at z = 0, exactly
         the wheels' contact height, so all four touch the ground when the robot stands;
       - a 2D lidar (after a Hokuyo URG-04LX: 0.05 x 0.05 x 0.07 m, 0.16 kg) on top, scan
         frame base_scan at x = 0.12 m, z = 0.25 m.
     Total mass 10.96 kg. Inertias are the solid box / cylinder / sphere formulas about
     each link's centre of mass (each satisfies the triangle inequality).
     Footprint: the chassis box reaches 0.276 m from the axle centre (its bounding circle),
     the wheels 0.285 m. -->
<robot name="caster_rover">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.093675" ixy="0" ixz="0" iyy="0.16875" iyz="0" izz="0.228675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.45 0.32 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.45 0.32 0.15"/></geometry>
    </collision>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.185 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="6" velocity="12"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <!-- solid cylinder r 0.10, h 0.04: about the axle (y) m r^2 / 2, across m (3 r^2 + h^2) / 12 -->
      <inertia ixx="0.0021067" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0021067"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.185 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="6" velocity="12"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0021067" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0021067"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="caster_front_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_link"/>
    <origin xyz="0.19 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="caster_front_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <!-- solid sphere r 0.04: 2 m r^2 / 5 -->
      <inertia ixx="0.000064" ixy="0" ixz="0" iyy="0.000064" iyz="0" izz="0.000064"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>

  <joint name="caster_rear_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_rear_link"/>
    <origin xyz="-0.19 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="caster_rear_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000064" ixy="0" ixz="0" iyy="0.000064" iyz="0" izz="0.000064"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="0.12 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="0.0000987" ixy="0" ixz="0" iyy="0.0000987" iyz="0" izz="0.0000667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.07"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.07"/></geometry>
    </collision>
  </link>
</robot>
