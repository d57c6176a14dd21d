<?xml version="1.0"?>
<!-- jackal_like: a four-wheel skid-steer base modelled on the Clearpath Robotics Jackal
     UGV.

     This is an approximation written for this project from the manufacturer's published
     specifications (as remembered, rounded); it is NOT Clearpath's jackal_description, and
     no vendor file or mesh was copied. It is licensed like the rest of this repository.

     Published figures used (Jackal data sheet, approximately): overall 0.508 x 0.430 x
     0.250 m, 17 kg, wheel radius 0.098 m, track (left-right wheel separation) 0.37 m,
     wheelbase (front-rear) 0.262 m, top speed 2.0 m/s.
     Dimensions here:
       - base_link frame on the ground, under the centre of the four wheel axles;
       - chassis box 0.508 x 0.30 x 0.185 m, 14.9 kg, from z = 0.065 to 0.25 m (0.30 wide so
         that it clears the wheels' inner faces by 5 mm);
       - four driven wheels, radius 0.098 m, 0.06 m wide (track 0.37 m + one wheel width =
         the 0.43 m overall width), 0.48 kg each, at x = +-0.131 m, y = +-0.185 m, axles at
         z = 0.098 m; continuous joints about y;
       - wheel limits: velocity 20.4 rad/s (2.0 m/s / 0.098 m); effort 5 N m per wheel,
         about 1.4 times the 3.5 N m a wheel needs to skid-turn the 17 kg base on the spot
         at the project's wheel friction of 1.2 (each side pushes mu m g wheelbase /
         (2 track) = 71 N), and above the 4.4 N m per wheel to climb a 30 degree grade
         with the 20 kg payload;
       - a 2D lidar (after a Hokuyo UST-10LX: 0.05 x 0.05 x 0.07 m, 0.13 kg) on top, scan
         frame base_scan at x = 0.12 m, z = 0.30 m.
     Total mass 16.95 kg. Inertias are the solid box / cylinder formulas about each link's
     centre of mass (each satisfies the triangle inequality).
     Four driven wheels: a differential-drive-only importer refuses this robot. -->
<robot name="jackal_like">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1575" rpy="0 0 0"/>
      <mass value="14.9"/>
      <inertia ixx="0.154246" ixy="0" ixz="0" iyy="0.362926" iyz="0" izz="0.432179"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1575" rpy="0 0 0"/>
      <geometry><box size="0.508 0.3 0.185"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1575" rpy="0 0 0"/>
      <geometry><box size="0.508 0.3 0.185"/></geometry>
    </collision>
  </link>

  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.131 0.185 0.098" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20.4"/>
  </joint>
  <link name="front_left_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.48"/>
      <!-- solid cylinder r 0.098, h 0.06: about the axle (y) m r^2 / 2, across m (3 r^2 + h^2) / 12 -->
      <inertia ixx="0.00129648" ixy="0" ixz="0" iyy="0.00230496" iyz="0" izz="0.00129648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel_link"/>
    <origin xyz="0.131 -0.185 0.098" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20.4"/>
  </joint>
  <link name="front_right_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.48"/>
      <inertia ixx="0.00129648" ixy="0" ixz="0" iyy="0.00230496" iyz="0" izz="0.00129648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel_link"/>
    <origin xyz="-0.131 0.185 0.098" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20.4"/>
  </joint>
  <link name="rear_left_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.48"/>
      <inertia ixx="0.00129648" ixy="0" ixz="0" iyy="0.00230496" iyz="0" izz="0.00129648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.131 -0.185 0.098" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20.4"/>
  </joint>
  <link name="rear_right_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.48"/>
      <inertia ixx="0.00129648" ixy="0" ixz="0" iyy="0.00230496" iyz="0" izz="0.00129648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.098" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="0.12 0 0.3" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.13"/>
      <inertia ixx="8.01667e-05" ixy="0" ixz="0" iyy="8.01667e-05" iyz="0" izz="5.41667e-05"/>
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
