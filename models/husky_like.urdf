<?xml version="1.0"?>
<!-- husky_like: a four-wheel skid-steer base modelled on the Clearpath Robotics Husky
     UGV.

     This is an approximation written for this project from the manufacturer's published
     specifications (as remembered, rounded); it is NOT Clearpath's husky_description, and
     no vendor file or mesh was copied. It is licensed like the rest of this repository.

     Published figures used (Husky data sheet, approximately): overall 0.990 x 0.670 x
     0.390 m, 50 kg, wheel radius 0.165 m (13 in tyres), track 0.555 m, wheelbase
     0.512 m, ground clearance 0.13 m, top speed 1.0 m/s, payload 75 kg.
     Dimensions here:
       - base_link frame on the ground, under the centre of the four wheel axles;
       - chassis box 0.99 x 0.43 x 0.26 m (bumpers included in the length), 38.3 kg, from
         z = 0.13 to 0.39 m (0.43 wide so that it clears the wheels' inner faces by 5 mm);
       - four driven wheels, radius 0.165 m, 0.115 m wide (track 0.555 m + one wheel width =
         the 0.67 m overall width), 2.64 kg each, at x = +-0.256 m, y = +-0.2775 m, axles at
         z = 0.165 m; continuous joints about y;
       - wheel limits: velocity 6.06 rad/s (1.0 m/s / 0.165 m); effort 32 N m per wheel,
         about 1.4 times the 22.4 N m a wheel needs to skid-turn the 50 kg base on the spot
         at the project's wheel friction of 1.2 (each side pushes mu m g wheelbase /
         (2 track) = 271 N), and more than the 25 N m per wheel to climb a 30 degree grade
         with the full 75 kg payload;
       - a 2D lidar (after a SICK LMS111: 0.105 x 0.102 x 0.162 m, 1.1 kg) on top, scan
         frame base_scan at x = 0.30 m, z = 0.506 m (the scan plane 0.116 m above the
         sensor's foot).
     Total mass 49.96 kg. Inertias are the solid box / cylinder formulas about each link's
     centre of mass (each satisfies the triangle inequality).
     Four driven wheels: a differential-drive-only importer refuses this robot. -->
<robot name="husky_like">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.26" rpy="0 0 0"/>
      <mass value="38.3"/>
      <inertia ixx="0.805896" ixy="0" ixz="0" iyy="3.34391" iyz="0" izz="3.71829"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.26" rpy="0 0 0"/>
      <geometry><box size="0.99 0.43 0.26"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.26" rpy="0 0 0"/>
      <geometry><box size="0.99 0.43 0.26"/></geometry>
    </collision>
  </link>

  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.256 0.2775 0.165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="32" velocity="6.06"/>
  </joint>
  <link name="front_left_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <!-- solid cylinder r 0.165, h 0.115: about the axle (y) m r^2 / 2, across m (3 r^2 + h^2) / 12 -->
      <inertia ixx="0.020878" ixy="0" ixz="0" iyy="0.035937" iyz="0" izz="0.020878"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </collision>
  </link>

  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel_link"/>
    <origin xyz="0.256 -0.2775 0.165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="32" velocity="6.06"/>
  </joint>
  <link name="front_right_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <inertia ixx="0.020878" ixy="0" ixz="0" iyy="0.035937" iyz="0" izz="0.020878"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </collision>
  </link>

  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel_link"/>
    <origin xyz="-0.256 0.2775 0.165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="32" velocity="6.06"/>
  </joint>
  <link name="rear_left_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <inertia ixx="0.020878" ixy="0" ixz="0" iyy="0.035937" iyz="0" izz="0.020878"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </collision>
  </link>

  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.256 -0.2775 0.165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="32" velocity="6.06"/>
  </joint>
  <link name="rear_right_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <inertia ixx="0.020878" ixy="0" ixz="0" iyy="0.035937" iyz="0" izz="0.020878"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.165" length="0.115"/></geometry>
    </collision>
  </link>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="0.3 0 0.506" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.0033594" ixy="0" ixz="0" iyy="0.00341633" iyz="0" izz="0.00196432"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.105 0.102 0.162"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.105 0.102 0.162"/></geometry>
    </collision>
  </link>
</robot>
