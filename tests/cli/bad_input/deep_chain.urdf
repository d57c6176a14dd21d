<?xml version="1.0"?>
<!-- Bad input fixture: a chain of 100 links below the lidar (docs/errors.md). -->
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
      <mass value="0.2"/>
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
  <link name="chain_0"/><joint name="chain_joint_0" type="fixed"><parent link="base_scan"/><child link="chain_0"/></joint>
  <link name="chain_1"/><joint name="chain_joint_1" type="fixed"><parent link="chain_0"/><child link="chain_1"/></joint>
  <link name="chain_2"/><joint name="chain_joint_2" type="fixed"><parent link="chain_1"/><child link="chain_2"/></joint>
  <link name="chain_3"/><joint name="chain_joint_3" type="fixed"><parent link="chain_2"/><child link="chain_3"/></joint>
  <link name="chain_4"/><joint name="chain_joint_4" type="fixed"><parent link="chain_3"/><child link="chain_4"/></joint>
  <link name="chain_5"/><joint name="chain_joint_5" type="fixed"><parent link="chain_4"/><child link="chain_5"/></joint>
  <link name="chain_6"/><joint name="chain_joint_6" type="fixed"><parent link="chain_5"/><child link="chain_6"/></joint>
  <link name="chain_7"/><joint name="chain_joint_7" type="fixed"><parent link="chain_6"/><child link="chain_7"/></joint>
  <link name="chain_8"/><joint name="chain_joint_8" type="fixed"><parent link="chain_7"/><child link="chain_8"/></joint>
  <link name="chain_9"/><joint name="chain_joint_9" type="fixed"><parent link="chain_8"/><child link="chain_9"/></joint>
  <link name="chain_10"/><joint name="chain_joint_10" type="fixed"><parent link="chain_9"/><child link="chain_10"/></joint>
  <link name="chain_11"/><joint name="chain_joint_11" type="fixed"><parent link="chain_10"/><child link="chain_11"/></joint>
  <link name="chain_12"/><joint name="chain_joint_12" type="fixed"><parent link="chain_11"/><child link="chain_12"/></joint>
  <link name="chain_13"/><joint name="chain_joint_13" type="fixed"><parent link="chain_12"/><child link="chain_13"/></joint>
  <link name="chain_14"/><joint name="chain_joint_14" type="fixed"><parent link="chain_13"/><child link="chain_14"/></joint>
  <link name="chain_15"/><joint name="chain_joint_15" type="fixed"><parent link="chain_14"/><child link="chain_15"/></joint>
  <link name="chain_16"/><joint name="chain_joint_16" type="fixed"><parent link="chain_15"/><child link="chain_16"/></joint>
  <link name="chain_17"/><joint name="chain_joint_17" type="fixed"><parent link="chain_16"/><child link="chain_17"/></joint>
  <link name="chain_18"/><joint name="chain_joint_18" type="fixed"><parent link="chain_17"/><child link="chain_18"/></joint>
  <link name="chain_19"/><joint name="chain_joint_19" type="fixed"><parent link="chain_18"/><child link="chain_19"/></joint>
  <link name="chain_20"/><joint name="chain_joint_20" type="fixed"><parent link="chain_19"/><child link="chain_20"/></joint>
  <link name="chain_21"/><joint name="chain_joint_21" type="fixed"><parent link="chain_20"/><child link="chain_21"/></joint>
  <link name="chain_22"/><joint name="chain_joint_22" type="fixed"><parent link="chain_21"/><child link="chain_22"/></joint>
  <link name="chain_23"/><joint name="chain_joint_23" type="fixed"><parent link="chain_22"/><child link="chain_23"/></joint>
  <link name="chain_24"/><joint name="chain_joint_24" type="fixed"><parent link="chain_23"/><child link="chain_24"/></joint>
  <link name="chain_25"/><joint name="chain_joint_25" type="fixed"><parent link="chain_24"/><child link="chain_25"/></joint>
  <link name="chain_26"/><joint name="chain_joint_26" type="fixed"><parent link="chain_25"/><child link="chain_26"/></joint>
  <link name="chain_27"/><joint name="chain_joint_27" type="fixed"><parent link="chain_26"/><child link="chain_27"/></joint>
  <link name="chain_28"/><joint name="chain_joint_28" type="fixed"><parent link="chain_27"/><child link="chain_28"/></joint>
  <link name="chain_29"/><joint name="chain_joint_29" type="fixed"><parent link="chain_28"/><child link="chain_29"/></joint>
  <link name="chain_30"/><joint name="chain_joint_30" type="fixed"><parent link="chain_29"/><child link="chain_30"/></joint>
  <link name="chain_31"/><joint name="chain_joint_31" type="fixed"><parent link="chain_30"/><child link="chain_31"/></joint>
  <link name="chain_32"/><joint name="chain_joint_32" type="fixed"><parent link="chain_31"/><child link="chain_32"/></joint>
  <link name="chain_33"/><joint name="chain_joint_33" type="fixed"><parent link="chain_32"/><child link="chain_33"/></joint>
  <link name="chain_34"/><joint name="chain_joint_34" type="fixed"><parent link="chain_33"/><child link="chain_34"/></joint>
  <link name="chain_35"/><joint name="chain_joint_35" type="fixed"><parent link="chain_34"/><child link="chain_35"/></joint>
  <link name="chain_36"/><joint name="chain_joint_36" type="fixed"><parent link="chain_35"/><child link="chain_36"/></joint>
  <link name="chain_37"/><joint name="chain_joint_37" type="fixed"><parent link="chain_36"/><child link="chain_37"/></joint>
  <link name="chain_38"/><joint name="chain_joint_38" type="fixed"><parent link="chain_37"/><child link="chain_38"/></joint>
  <link name="chain_39"/><joint name="chain_joint_39" type="fixed"><parent link="chain_38"/><child link="chain_39"/></joint>
  <link name="chain_40"/><joint name="chain_joint_40" type="fixed"><parent link="chain_39"/><child link="chain_40"/></joint>
  <link name="chain_41"/><joint name="chain_joint_41" type="fixed"><parent link="chain_40"/><child link="chain_41"/></joint>
  <link name="chain_42"/><joint name="chain_joint_42" type="fixed"><parent link="chain_41"/><child link="chain_42"/></joint>
  <link name="chain_43"/><joint name="chain_joint_43" type="fixed"><parent link="chain_42"/><child link="chain_43"/></joint>
  <link name="chain_44"/><joint name="chain_joint_44" type="fixed"><parent link="chain_43"/><child link="chain_44"/></joint>
  <link name="chain_45"/><joint name="chain_joint_45" type="fixed"><parent link="chain_44"/><child link="chain_45"/></joint>
  <link name="chain_46"/><joint name="chain_joint_46" type="fixed"><parent link="chain_45"/><child link="chain_46"/></joint>
  <link name="chain_47"/><joint name="chain_joint_47" type="fixed"><parent link="chain_46"/><child link="chain_47"/></joint>
  <link name="chain_48"/><joint name="chain_joint_48" type="fixed"><parent link="chain_47"/><child link="chain_48"/></joint>
  <link name="chain_49"/><joint name="chain_joint_49" type="fixed"><parent link="chain_48"/><child link="chain_49"/></joint>
  <link name="chain_50"/><joint name="chain_joint_50" type="fixed"><parent link="chain_49"/><child link="chain_50"/></joint>
  <link name="chain_51"/><joint name="chain_joint_51" type="fixed"><parent link="chain_50"/><child link="chain_51"/></joint>
  <link name="chain_52"/><joint name="chain_joint_52" type="fixed"><parent link="chain_51"/><child link="chain_52"/></joint>
  <link name="chain_53"/><joint name="chain_joint_53" type="fixed"><parent link="chain_52"/><child link="chain_53"/></joint>
  <link name="chain_54"/><joint name="chain_joint_54" type="fixed"><parent link="chain_53"/><child link="chain_54"/></joint>
  <link name="chain_55"/><joint name="chain_joint_55" type="fixed"><parent link="chain_54"/><child link="chain_55"/></joint>
  <link name="chain_56"/><joint name="chain_joint_56" type="fixed"><parent link="chain_55"/><child link="chain_56"/></joint>
  <link name="chain_57"/><joint name="chain_joint_57" type="fixed"><parent link="chain_56"/><child link="chain_57"/></joint>
  <link name="chain_58"/><joint name="chain_joint_58" type="fixed"><parent link="chain_57"/><child link="chain_58"/></joint>
  <link name="chain_59"/><joint name="chain_joint_59" type="fixed"><parent link="chain_58"/><child link="chain_59"/></joint>
  <link name="chain_60"/><joint name="chain_joint_60" type="fixed"><parent link="chain_59"/><child link="chain_60"/></joint>
  <link name="chain_61"/><joint name="chain_joint_61" type="fixed"><parent link="chain_60"/><child link="chain_61"/></joint>
  <link name="chain_62"/><joint name="chain_joint_62" type="fixed"><parent link="chain_61"/><child link="chain_62"/></joint>
  <link name="chain_63"/><joint name="chain_joint_63" type="fixed"><parent link="chain_62"/><child link="chain_63"/></joint>
  <link name="chain_64"/><joint name="chain_joint_64" type="fixed"><parent link="chain_63"/><child link="chain_64"/></joint>
  <link name="chain_65"/><joint name="chain_joint_65" type="fixed"><parent link="chain_64"/><child link="chain_65"/></joint>
  <link name="chain_66"/><joint name="chain_joint_66" type="fixed"><parent link="chain_65"/><child link="chain_66"/></joint>
  <link name="chain_67"/><joint name="chain_joint_67" type="fixed"><parent link="chain_66"/><child link="chain_67"/></joint>
  <link name="chain_68"/><joint name="chain_joint_68" type="fixed"><parent link="chain_67"/><child link="chain_68"/></joint>
  <link name="chain_69"/><joint name="chain_joint_69" type="fixed"><parent link="chain_68"/><child link="chain_69"/></joint>
  <link name="chain_70"/><joint name="chain_joint_70" type="fixed"><parent link="chain_69"/><child link="chain_70"/></joint>
  <link name="chain_71"/><joint name="chain_joint_71" type="fixed"><parent link="chain_70"/><child link="chain_71"/></joint>
  <link name="chain_72"/><joint name="chain_joint_72" type="fixed"><parent link="chain_71"/><child link="chain_72"/></joint>
  <link name="chain_73"/><joint name="chain_joint_73" type="fixed"><parent link="chain_72"/><child link="chain_73"/></joint>
  <link name="chain_74"/><joint name="chain_joint_74" type="fixed"><parent link="chain_73"/><child link="chain_74"/></joint>
  <link name="chain_75"/><joint name="chain_joint_75" type="fixed"><parent link="chain_74"/><child link="chain_75"/></joint>
  <link name="chain_76"/><joint name="chain_joint_76" type="fixed"><parent link="chain_75"/><child link="chain_76"/></joint>
  <link name="chain_77"/><joint name="chain_joint_77" type="fixed"><parent link="chain_76"/><child link="chain_77"/></joint>
  <link name="chain_78"/><joint name="chain_joint_78" type="fixed"><parent link="chain_77"/><child link="chain_78"/></joint>
  <link name="chain_79"/><joint name="chain_joint_79" type="fixed"><parent link="chain_78"/><child link="chain_79"/></joint>
  <link name="chain_80"/><joint name="chain_joint_80" type="fixed"><parent link="chain_79"/><child link="chain_80"/></joint>
  <link name="chain_81"/><joint name="chain_joint_81" type="fixed"><parent link="chain_80"/><child link="chain_81"/></joint>
  <link name="chain_82"/><joint name="chain_joint_82" type="fixed"><parent link="chain_81"/><child link="chain_82"/></joint>
  <link name="chain_83"/><joint name="chain_joint_83" type="fixed"><parent link="chain_82"/><child link="chain_83"/></joint>
  <link name="chain_84"/><joint name="chain_joint_84" type="fixed"><parent link="chain_83"/><child link="chain_84"/></joint>
  <link name="chain_85"/><joint name="chain_joint_85" type="fixed"><parent link="chain_84"/><child link="chain_85"/></joint>
  <link name="chain_86"/><joint name="chain_joint_86" type="fixed"><parent link="chain_85"/><child link="chain_86"/></joint>
  <link name="chain_87"/><joint name="chain_joint_87" type="fixed"><parent link="chain_86"/><child link="chain_87"/></joint>
  <link name="chain_88"/><joint name="chain_joint_88" type="fixed"><parent link="chain_87"/><child link="chain_88"/></joint>
  <link name="chain_89"/><joint name="chain_joint_89" type="fixed"><parent link="chain_88"/><child link="chain_89"/></joint>
  <link name="chain_90"/><joint name="chain_joint_90" type="fixed"><parent link="chain_89"/><child link="chain_90"/></joint>
  <link name="chain_91"/><joint name="chain_joint_91" type="fixed"><parent link="chain_90"/><child link="chain_91"/></joint>
  <link name="chain_92"/><joint name="chain_joint_92" type="fixed"><parent link="chain_91"/><child link="chain_92"/></joint>
  <link name="chain_93"/><joint name="chain_joint_93" type="fixed"><parent link="chain_92"/><child link="chain_93"/></joint>
  <link name="chain_94"/><joint name="chain_joint_94" type="fixed"><parent link="chain_93"/><child link="chain_94"/></joint>
  <link name="chain_95"/><joint name="chain_joint_95" type="fixed"><parent link="chain_94"/><child link="chain_95"/></joint>
  <link name="chain_96"/><joint name="chain_joint_96" type="fixed"><parent link="chain_95"/><child link="chain_96"/></joint>
  <link name="chain_97"/><joint name="chain_joint_97" type="fixed"><parent link="chain_96"/><child link="chain_97"/></joint>
  <link name="chain_98"/><joint name="chain_joint_98" type="fixed"><parent link="chain_97"/><child link="chain_98"/></joint>
  <link name="chain_99"/><joint name="chain_joint_99" type="fixed"><parent link="chain_98"/><child link="chain_99"/></joint>
</robot>
