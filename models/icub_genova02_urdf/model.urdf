<?xml version="1.0"?>
<!--
  Derived by icub-forcesim (models/tools/derive_urdf.py) from robotology/icub-models iCub/robots/iCubGenova02/model.urdf, commit dca8c61.
  Licence: CC BY-SA 4.0 (LICENSE in this folder).
  Changes: 130 <gazebo> blocks and 70 non-F/T <sensor> tags removed;
  no mass property needed a repair;
  nothing else. Meshes are referenced, not included.
-->
<robot name="iCub">
  <link name="root_link">
    <inertial>
      <origin xyz="0.025612699999999995 0.00017707299999999008 -0.0445339" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <mass value="5.12739" />
      <inertia ixx="0.0145428" ixy="-3.37917e-05" ixz="-3.74897e-05" iyy="0.0206942" iyz="-0.00196027" izz="0.0252204" />
    </inertial>
    <visual>
      <origin xyz="-0.036399999999999995 0 0.032" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_root_link_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="root_link_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.036399999999999995 0 0.032" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_root_link_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <link name="root_link_ems_gyro_eb5" />
  <joint name="root_link_ems_gyro_eb5_fixed_joint" type="fixed">
    <origin xyz="0.0493308 -0.012577100000000023 -0.11569100000000002" rpy="3.141592653589793 1.2915440450258349 3.141592653589793" />
    <parent link="root_link" />
    <child link="root_link_ems_gyro_eb5" />
    <dynamics damping="0.1" />
  </joint>
  <link name="root_link_imu_frame" />
  <joint name="root_link_imu_frame_fixed_joint" type="fixed">
    <origin xyz="0.08515499999999998 -0.011000000000000022 -0.11230899999999999" rpy="-2.0943952105869323 0 -1.5707963267948963" />
    <parent link="root_link" />
    <child link="root_link_imu_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="root_link_imu_acc" />
  <joint name="root_link_imu_acc_fixed_joint" type="fixed">
    <origin xyz="0.08515499999999998 -0.011000000000000022 -0.11230899999999999" rpy="-2.0943952105869323 0 -1.5707963267948963" />
    <parent link="root_link" />
    <child link="root_link_imu_acc" />
    <dynamics damping="0.1" />
  </joint>
  <link name="torso_1">
    <inertial>
      <origin xyz="0.026980635899999997 0.02914798 -0.00043979999999999714" rpy="0 0 0" />
      <mass value="0.67144" />
      <inertia ixx="0.00040911" ixy="-1.04522e-06" ixz="-1.02516e-06" iyy="0.000384141" iyz="6.50708e-06" izz="0.000299445" />
    </inertial>
    <visual>
      <origin xyz="0.026934799809264998 0.03199999999999968 0.036400000000000286" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_lap_belt_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="torso_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.026934799809264998 0.03199999999999968 0.036400000000000286" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_lap_belt_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0.02693479999999999 0" rpy="1.5707963267948961 0 -1.5707963267948961" />
    <axis xyz="1.0 0.0 0.0" />
    <parent link="root_link" />
    <child link="torso_1" />
    <limit effort="50000" lower="-0.3490658503988659" upper="1.2217304763960306" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="torso_2">
    <inertial>
      <origin xyz="-0.00011350780926499999 0.036152500000000004 0.05709630000000001" rpy="0 0 0" />
      <mass value="0.425685" />
      <inertia ixx="0.000829234" ixy="2.37006e-08" ixz="9.25231e-08" iyy="0.000436517" iyz="-1.74814e-07" izz="0.000604802" />
    </inertial>
    <visual>
      <origin xyz="0 0.1433 0.03865310000000001" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_lap_belt_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="torso_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.1433 0.03865310000000001" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_lap_belt_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0.026934799809264998 0.032 -0.05734460000000001" rpy="0 0 0" />
    <axis xyz="0.0 0.0 -1.0" />
    <parent link="torso_1" />
    <child link="torso_2" />
    <limit effort="50000" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="chest">
    <inertial>
      <origin xyz="0.000188619190735 0.07309099999999999 -0.047238100000000005" rpy="0 0 0" />
      <mass value="7.638" />
      <inertia ixx="0.043032487861801666" ixy="2.9107538880437883e-05" ixz="0.00018198522994852988" iyy="0.04408357255482159" iyz="-0.0004291064091076428" izz="0.026056324991143805" />
    </inertial>
    <visual>
      <origin xyz="0 0.09280000000000001 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_chest_bb_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="chest_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.09280000000000001 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_chest_bb_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0.05 0.06284210000000001" rpy="0 0 0" />
    <axis xyz="0.0 -1.0 0.0" />
    <parent link="torso_2" />
    <child link="chest" />
    <limit effort="50000" lower="-0.8726646259971648" upper="0.8726646259971648" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="chest_ems_gyro_eb1" />
  <joint name="chest_ems_gyro_eb1_fixed_joint" type="fixed">
    <origin xyz="0.069201600190735 0.06454800000000001 -0.0635258" rpy="3.1415169122972952 -0.2617993091222473 0.0002926418802545251" />
    <parent link="chest" />
    <child link="chest_ems_gyro_eb1" />
    <dynamics damping="0.1" />
  </joint>
  <link name="chest_ems_gyro_eb2" />
  <joint name="chest_ems_gyro_eb2_fixed_joint" type="fixed">
    <origin xyz="0.016037100190735 0.08755899999999998 -0.0653479" rpy="3.141590501042822 0.2617993198185103 3.1415843367812997" />
    <parent link="chest" />
    <child link="chest_ems_gyro_eb2" />
    <dynamics damping="0.1" />
  </joint>
  <link name="chest_ems_gyro_eb3" />
  <joint name="chest_ems_gyro_eb3_fixed_joint" type="fixed">
    <origin xyz="-0.018641699809265 0.064521 -0.0770785" rpy="3.141109162025268 0.26110051647116095 -0.00030907146255546275" />
    <parent link="chest" />
    <child link="chest_ems_gyro_eb3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="chest_ems_gyro_eb4" />
  <joint name="chest_ems_gyro_eb4_fixed_joint" type="fixed">
    <origin xyz="-0.06657839980926501 0.08755899999999998 -0.0518054" rpy="-3.1415905047625503 -0.26179931981852844 3.141584339870295" />
    <parent link="chest" />
    <child link="chest_ems_gyro_eb4" />
    <dynamics damping="0.1" />
  </joint>
  <link name="neck_1">
    <inertial>
      <origin xyz="0.0143705608 0.006567000000000017 -0.006384200000000003" rpy="0 0 0" />
      <mass value="0.125793" />
      <inertia ixx="4.0647e-05" ixy="8.09156e-08" ixz="-3.74998e-08" iyy="3.881e-05" iyz="9.39717e-06" izz="4.7535e-05" />
    </inertial>
    <visual>
      <origin xyz="0.014299999809265 -0.07999699999999998 -0.029500800000000004" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_neck_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="neck_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.014299999809265 -0.07999699999999998 -0.029500800000000004" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_neck_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="-0.014299999809265 0.17279699999999998 0.005311800000000002" rpy="0 0 0" />
    <axis xyz="-1.0 0.0 0.0" />
    <parent link="chest" />
    <child link="neck_1" />
    <limit effort="50000" lower="-0.6981317007977318" upper="0.3839724354387525" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="neck_2">
    <inertial>
      <origin xyz="-8.8573009265e-05 0.03522499999999998 -0.01954527" rpy="0 0 0" />
      <mass value="0.177087" />
      <inertia ixx="0.000117943" ixy="-5.25591e-07" ixz="4.68307e-07" iyy="4.04013e-05" iyz="9.81476e-06" izz="0.000105186" />
    </inertial>
    <visual>
      <origin xyz="0 -0.089497 -0.05030077" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_neck_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="neck_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.089497 -0.05030077" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_neck_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="neck_roll" type="revolute">
    <origin xyz="0.014299999809265 0.009500000000000008 0.020799969999999997" rpy="0 0 0" />
    <axis xyz="0.0 0.0 1.0" />
    <parent link="neck_1" />
    <child link="neck_2" />
    <limit effort="50000" lower="-0.3490658503988659" upper="0.3490658503988659" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="-0.000574157809265 0.11351100000000003 -0.007539199999999999" rpy="0 0 0" />
      <mass value="1.50691" />
      <inertia ixx="0.00680478" ixy="-1.60267e-05" ixz="7.28166e-05" iyy="0.00634736" iyz="0.000292091" izz="0.00478116" />
    </inertial>
    <visual>
      <origin xyz="0 -0.06715299999999999 -0.029500800000000004" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_head_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="head_color">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.06715299999999999 -0.029500800000000004" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_head_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 -0.022344000000000003 -0.020799969999999997" rpy="0 0 0" />
    <axis xyz="0.0 1.0 0.0" />
    <parent link="neck_2" />
    <child link="head" />
    <limit effort="50000" lower="-0.8726646259971648" upper="0.8726646259971648" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="imu_frame" />
  <joint name="imu_frame_fixed_joint" type="fixed">
    <origin xyz="0.009500000190735 0.133444 0.009299999999999996" rpy="-1.5707963267948961 1.570796326794896 0" />
    <parent link="head" />
    <child link="imu_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="head_imu_0" />
  <joint name="head_imu_0_fixed_joint" type="fixed">
    <origin xyz="0.009500000190735 0.133444 0.009299999999999996" rpy="-1.5707963267948961 1.570796326794896 0" />
    <parent link="head" />
    <child link="head_imu_0" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="-0.012265601413295815 3.200000000000425e-05 -0.003210642904490607" rpy="0 0 0" />
      <mass value="0.114862" />
      <inertia ixx="2.24541e-05" ixy="-1.65173e-08" ixz="-3.55626e-06" iyy="2.29582e-05" iyz="-6.13337e-08" izz="1.00116e-05" />
    </inertial>
    <visual>
      <origin xyz="0.09900792530759175 0 -0.026529248755802246" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_shoulder_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.09900792530759175 0 -0.026529248755802246" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="-0.12001599980926501 0.09280000000000001 0.007969299999999999" rpy="0 -0.523598883792035 3.141592653589793" />
    <axis xyz="-0.965925926173269 0.0 0.25881927552505174" />
    <parent link="chest" />
    <child link="r_shoulder_1" />
    <limit effort="50000" lower="-1.6667894356545847" upper="0.17453292519943295" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="-0.021414170943809915 0.00027172527255134304 -0.019440234453461297" rpy="0 0 0" />
      <mass value="0.238162" />
      <inertia ixx="0.000158626" ixy="-1.12091e-07" ixz="1.02574e-05" iyy="0.000206526" iyz="1.19785e-06" izz="0.000104956" />
    </inertial>
    <visual>
      <origin xyz="0.10658780856753214 2.3191471541783582e-07 -0.04073921211753291" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_shoulder_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.10658780856753214 2.3191471541783582e-07 -0.04073921211753291" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="-0.007580465732273667 0 0.014210246363868029" rpy="-0.2705976115829963 -0.252680154648383 -1.5015568003498745" />
    <axis xyz="-0.258819 -2.0285226262510233e-17 -0.965926" />
    <parent link="r_shoulder_1" />
    <child link="r_shoulder_2" />
    <limit effort="50000" lower="0.0" upper="2.8064894372068823" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_shoulder_3">
    <inertial>
      <origin xyz="-0.026762076687111974 -6.999999999979245e-06 0.014699920771321831" rpy="0 0 0" />
      <mass value="0.35913" />
      <inertia ixx="0.000142333" ixy="3.60361e-07" ixz="4.94445e-05" iyy="0.000197746" iyz="2.65919e-07" izz="0.000151821" />
    </inertial>
    <visual>
      <origin xyz="0.13193387916408805 0 -0.03535156676465449" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_shoulder_3_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.13193387916408805 0 -0.03535156676465449" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="-0.025346071323150046 2.3275042730641626e-07 -0.0053876480645656255" rpy="-0.2526895461750575 0.008518618321396994 0.06703988914196896" />
    <axis xyz="0.9659258438815126 -2.220446049250313e-16 -0.2588189794466167" />
    <parent link="r_shoulder_2" />
    <child link="r_shoulder_3" />
    <limit effort="50000" lower="-0.6457718232379019" upper="1.3962634015954636" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_arm_ft" />
  <joint name="r_arm_ft_fixed_joint" type="fixed">
    <origin xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
    <parent link="r_shoulder_3" />
    <child link="r_arm_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_arm_ft_imu" />
  <joint name="r_arm_ft_imu_fixed_joint" type="fixed">
    <origin xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
    <parent link="r_shoulder_3" />
    <child link="r_arm_ft_imu" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="-0.006087 0.0001260000000000011 0.029312099999999987" rpy="0 1.30899700696774 0" />
      <mass value="0.745104" />
      <inertia ixx="0.000509527" ixy="1.19292e-06" ixz="-1.17426e-05" iyy="0.000668487" iyz="1.13363e-06" izz="0.000599254" />
    </inertial>
    <visual>
      <origin xyz="-0.014999999999999994 0 -0.19329999999999997" rpy="0 1.30899700696774 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_elbow_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_upper_arm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.014999999999999994 0 -0.19329999999999997" rpy="0 1.30899700696774 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_elbow_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_arm_ft_sensor" type="fixed">
    <origin xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
    <parent link="r_shoulder_3" />
    <child link="r_upper_arm" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_elbow_1">
    <inertial>
      <origin xyz="-0.006739129328428656 0.018801899999999996 -0.004657692361536201" rpy="0 0 0" />
      <mass value="0.267903" />
      <inertia ixx="8.13344e-05" ixy="7.36974e-06" ixz="-1.04536e-05" iyy="5.86947e-05" iyz="3.92498e-06" izz="9.68353e-05" />
    </inertial>
    <visual>
      <origin xyz="0.25939046331664584 0.022499899999999948 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_elbow_1_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.25939046331664584 0.022499899999999948 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 -0.022499900000000003 0.07925999999999998" rpy="0 1.3089970069677397 0" />
    <axis xyz="2.220446049250313e-16 1.0000000000000002 0.0" />
    <parent link="r_upper_arm" />
    <child link="r_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="-0.04043911338861204 -0.00032799999999999496 0.005327334483865201" rpy="0 0 0" />
      <mass value="0.6347" />
      <inertia ixx="0.000370044" ixy="-1.65419e-06" ixz="0.00010538" iyy="0.000672279" iyz="1.1456e-06" izz="0.000553637" />
    </inertial>
    <visual>
      <origin xyz="0.29688696737542175 0 -0.07955060152271212" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_forearm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.29688696737542175 0 -0.07955060152271212" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_forearm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_wrist_prosup" type="revolute">
    <origin xyz="-0.0384624299026574 0.022499900000000017 -0.0052231681940338075" rpy="0 0 0" />
    <axis xyz="0.9659258438815126 -2.220446049250313e-16 -0.2588189794466167" />
    <parent link="r_elbow_1" />
    <child link="r_forearm" />
    <limit effort="50000" lower="-1.0471975511965976" upper="1.0471975511965976" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_forearm_skin_0" />
  <joint name="r_forearm_skin_0_fixed_joint" type="fixed">
    <origin xyz="-0.04544932866182965 0.030076999999999993 -0.006286560379014218" rpy="1.6918152229167889 -0.27102674434071783 -3.0688043822713253" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_0" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_1" />
  <joint name="r_forearm_skin_1_fixed_joint" type="fixed">
    <origin xyz="-0.03337289358257035 0.02882600000000002 -0.019845686771095515" rpy="1.8669402327820506 -0.2744425337639908 -3.0994697798425186" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_1" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_2" />
  <joint name="r_forearm_skin_2_fixed_joint" type="fixed">
    <origin xyz="-0.014698892985226357 0.031278999999999973 -0.016011733837060345" rpy="1.7284728701922574 -0.26401521911581066 -3.127332606870116" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_2" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_3" />
  <joint name="r_forearm_skin_3_fixed_joint" type="fixed">
    <origin xyz="-0.04556729362200617 -0.030891000000000002 -0.006330009293506465" rpy="-1.694872808587699 -0.26975772710448953 3.0795974357388127" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_4" />
  <joint name="r_forearm_skin_4_fixed_joint" type="fixed">
    <origin xyz="-0.06353263329961753 -0.02811630000000001 -0.008997842580659854" rpy="-1.807349601935264 -0.03931317963272516 2.9799764363205914" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_4" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_5" />
  <joint name="r_forearm_skin_5_fixed_joint" type="fixed">
    <origin xyz="-0.06882119419679653 -0.0179483 -0.023113336179072505" rpy="-2.541047580603648 -0.38562726064167885 3.0548698966694605" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_5" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_6" />
  <joint name="r_forearm_skin_6_fixed_joint" type="fixed">
    <origin xyz="-0.033394843625473715 -0.029547900000000002 -0.019832558343293956" rpy="-1.8662816465326075 -0.27288633618099856 3.104485850211511" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_6" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_7" />
  <joint name="r_forearm_skin_7_fixed_joint" type="fixed">
    <origin xyz="-0.014722426007426966 -0.031942200000000004 -0.015932648270323382" rpy="-1.725646408570656 -0.26399290072226816 3.127212542664466" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_7" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_8" />
  <joint name="r_forearm_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0228528628554271 -0.009786200000000009 -0.041885146374950645" rpy="-2.9480197913728667 -0.27060509051232057 3.139805572846308" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_8" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_9" />
  <joint name="r_forearm_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.03760327346828466 -0.018955000000000014 -0.03401633711864639" rpy="-2.5840651770760545 -0.2933217195995048 3.121284073962177" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_9" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_10" />
  <joint name="r_forearm_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.05422852108875307 -0.009786099999999992 -0.03214690828659369" rpy="-2.94123313405522 -0.32830447192219026 3.12762637539622" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_10" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_11" />
  <joint name="r_forearm_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.05422409120236691 0.00904300000000001 -0.03214312594517525" rpy="2.9392983595663433 -0.3291013897448521 -3.127319164460641" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_11" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_12" />
  <joint name="r_forearm_skin_12_fixed_joint" type="fixed">
    <origin xyz="-0.03759946338683661 0.01821600000000001 -0.034019117996090566" rpy="2.5830350596406384 -0.2948305020697442 -3.120265803141759" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_12" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_13" />
  <joint name="r_forearm_skin_13_fixed_joint" type="fixed">
    <origin xyz="-0.022855086840518728 0.009047999999999987 -0.04189190092085042" rpy="2.948966791979468 -0.27058394718877915 -3.1398188035221444" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_13" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_14" />
  <joint name="r_forearm_skin_14_fixed_joint" type="fixed">
    <origin xyz="-0.06877032763640067 0.01716000000000001 -0.02302395585107192" rpy="2.480449918677725 -0.29554256628052245 -2.918773491387445" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_14" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_15" />
  <joint name="r_forearm_skin_15_fixed_joint" type="fixed">
    <origin xyz="-0.06337864196616988 0.027145000000000002 -0.008794054555439966" rpy="1.8049276974140638 -0.289783281915754 -3.027658914283702" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_15" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_16" />
  <joint name="r_forearm_skin_16_fixed_joint" type="fixed">
    <origin xyz="-0.03792482186997503 0.030487000000000014 0.020636950360473926" rpy="1.4128000702560044 -0.25082462138972744 -3.0657274234313623" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_16" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_17" />
  <joint name="r_forearm_skin_17_fixed_joint" type="fixed">
    <origin xyz="-0.05431705488213744 0.027725000000000027 0.030329124017862287" rpy="1.2722371620529929 -0.23059304703026898 -3.031955428370696" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_17" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_19" />
  <joint name="r_forearm_skin_19_fixed_joint" type="fixed">
    <origin xyz="-0.038126610713769264 -0.03129409999999999 0.02069060539304483" rpy="-1.415608887032208 -0.2525692902263516 3.0771521788870553" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_19" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_22" />
  <joint name="r_forearm_skin_22_fixed_joint" type="fixed">
    <origin xyz="-0.05441739504212798 -0.028722300000000006 0.030603751660850165" rpy="-1.26582427279506 -0.23432815137878316 3.0478831797095465" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_22" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_24" />
  <joint name="r_forearm_skin_24_fixed_joint" type="fixed">
    <origin xyz="-0.07003453195640522 -0.009716399999999986 0.05006910871401307" rpy="-0.23489327644017136 -0.03881729939817664 3.0867634545899256" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_24" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_25" />
  <joint name="r_forearm_skin_25_fixed_joint" type="fixed">
    <origin xyz="-0.053599921629492835 -0.018223800000000012 0.04546981250452139" rpy="-0.5642955277146758 -0.13698027219744066 3.05963182792421" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_25" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_28" />
  <joint name="r_forearm_skin_28_fixed_joint" type="fixed">
    <origin xyz="-0.05358592721475829 0.01741200000000001 0.04535203739698063" rpy="0.5907706440800042 -0.05316072260629339 3.1059708116712708" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_28" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_skin_29" />
  <joint name="r_forearm_skin_29_fixed_joint" type="fixed">
    <origin xyz="-0.07003558050313372 0.008954000000000018 0.05001110362329029" rpy="0.24863098220864202 -0.03831365567858803 -3.0832899911631824" />
    <parent link="r_forearm" />
    <child link="r_forearm_skin_29" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_forearm_dh_frame" />
  <joint name="r_forearm_dh_frame_fixed_joint" type="fixed">
    <origin xyz="-0.1028711023733811 7.000000000020878e-06 0.027564221311064674" rpy="-0.26179931982715643 0 -1.5707963267948968" />
    <parent link="r_forearm" />
    <child link="r_forearm_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_wrist_1">
    <inertial>
      <origin xyz="0.0009861019555474082 -0.0011759999999999826 0.004101327367239241" rpy="0 0 0" />
      <mass value="0.0362615" />
      <inertia ixx="5.57722e-06" ixy="-3.10462e-08" ixz="-9.44554e-07" iyy="5.29845e-06" iyz="-1.59685e-07" izz="1.87724e-06" />
    </inertial>
    <visual>
      <origin xyz="0.40039217624844703 -7.0000000000763896e-06 -0.1047483045162671" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.40039217624844703 -7.0000000000763896e-06 -0.1047483045162671" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="-0.1035052088730253 7.000000000020878e-06 0.02519770299355497" rpy="0 0 0" />
    <axis xyz="0.2588189794466167 0.0 0.9659258438815124" />
    <parent link="r_forearm" />
    <child link="r_wrist_1" />
    <limit effort="50000" lower="-1.3962634015954636" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="-0.0646681637170268 0.005600200000000041 0.022681294091780244" rpy="0 0 0" />
      <mass value="0.248289" />
      <inertia ixx="0.000162381" ixy="-2.3536e-06" ixz="3.61526e-05" iyy="0.00043138" iyz="2.07146e-05" izz="0.00030575" />
    </inertial>
    <visual>
      <origin xyz="0.39975806974880285 0.019492899999999924 -0.1071148228337768" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hand_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_hand_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.39975806974880285 0.019492899999999924 -0.1071148228337768" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hand_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="0.0006341064996442103 -0.0194999 0.002366518317509704" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -1.0000000000000002 0.0" />
    <parent link="r_wrist_1" />
    <child link="r_hand" />
    <limit effort="50000" lower="-0.3490658503988659" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="r_hand_dh_frame" />
  <joint name="r_hand_dh_frame_fixed_joint" type="fixed">
    <origin xyz="-0.05765429784284365 -0.005556799999999987 0.013693832308330513" rpy="-1.5707963267948963 -0.2617993198271562 3.141592653589793" />
    <parent link="r_hand" />
    <child link="r_hand_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_shoulder_1">
    <inertial>
      <origin xyz="-0.008985000000000007 -3.300000000000525e-05 -0.0088998" rpy="0 0 0" />
      <mass value="0.114882" />
      <inertia ixx="2.24676e-05" ixy="-1.77064e-08" ixz="3.55951e-06" iyy="2.29712e-05" iyz="6.57597e-08" izz="1.00139e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.12025748200000001 0 -0.032223" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_shoulder_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.12025748200000001 0 -0.032223" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0.12001600019073501 0.09280000000000001 0.007969299999999999" rpy="0 0 0" />
    <axis xyz="0.965926 0.0 0.258819" />
    <parent link="chest" />
    <child link="l_shoulder_1" />
    <limit effort="50000" lower="-1.6667894356545847" upper="0.17453292519943295" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_shoulder_2">
    <inertial>
      <origin xyz="0.021474595127247476 0.00026895789968721384 -0.019410736153453706" rpy="0 0 0" />
      <mass value="0.238162" />
      <inertia ixx="0.000159621" ixy="1.19701e-07" ixz="-1.29687e-05" iyy="0.000222574" iyz="1.20112e-06" izz="0.000120056" />
    </inertial>
    <visual>
      <origin xyz="-0.10658669158059955 1.108009343442351e-07 -0.040743380770989907" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_shoulder_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10658669158059955 1.108009343442351e-07 -0.040743380770989907" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="-0.013671000000000016 0 0.0085204" rpy="0.2705973179159596 0.25268017754236044 -1.5015568855866173" />
    <axis xyz="-0.258819 2.0285226262510233e-17 0.965926" />
    <parent link="l_shoulder_1" />
    <child link="l_shoulder_2" />
    <limit effort="50000" lower="0.0" upper="2.8064894372068823" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_shoulder_3">
    <inertial>
      <origin xyz="0.026798412222026474 -1.5999999999988246e-05 0.014695680617730612" rpy="0 0 0" />
      <mass value="0.35913" />
      <inertia ixx="0.00014245" ixy="-2.22441e-07" ixz="-4.95846e-05" iyy="0.000197807" iyz="1.07538e-07" izz="0.000151706" />
    </inertial>
    <visual>
      <origin xyz="-0.1319010376853961 0 -0.03534276691935331" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_shoulder_3_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.1319010376853961 0 -0.03534276691935331" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0.025314346831209797 1.1163643820477631e-07 -0.0054006165626487995" rpy="-0.2526895461750575 -0.008518618321396994 -0.06703988914196896" />
    <axis xyz="0.9659258438815126 2.220446049250313e-16 0.2588189794466167" />
    <parent link="l_shoulder_2" />
    <child link="l_shoulder_3" />
    <limit effort="50000" lower="-0.6457718232379019" upper="1.3962634015954636" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_arm_ft" />
  <joint name="l_arm_ft_fixed_joint" type="fixed">
    <origin xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
    <parent link="l_shoulder_3" />
    <child link="l_arm_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_arm_ft_imu" />
  <joint name="l_arm_ft_imu_fixed_joint" type="fixed">
    <origin xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
    <parent link="l_shoulder_3" />
    <child link="l_arm_ft_imu" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="-0.006120999999999996 -0.00018899999999999473 0.02936839999999999" rpy="0 -1.30899700696774 -3.1415926535897922" />
      <mass value="0.746799" />
      <inertia ixx="0.000509731" ixy="-6.90767e-07" ixz="1.20048e-05" iyy="0.00067086" iyz="3.11833e-06" izz="0.000601202" />
    </inertial>
    <visual>
      <origin xyz="-0.014999999999999994 0 -0.19329999999999997" rpy="0 -1.30899700696774 -3.1415926535897922" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_elbow_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_upper_arm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.014999999999999994 0 -0.19329999999999997" rpy="0 -1.30899700696774 -3.1415926535897922" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_elbow_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_arm_ft_sensor" type="fixed">
    <origin xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
    <parent link="l_shoulder_3" />
    <child link="l_upper_arm" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_elbow_1">
    <inertial>
      <origin xyz="0.006739129328428652 0.030301900000000007 -0.004657692361536201" rpy="0 0 0" />
      <mass value="0.267903" />
      <inertia ixx="8.13352e-05" ixy="-7.37159e-06" ixz="1.04505e-05" iyy="5.86823e-05" iyz="3.9319e-06" izz="9.68469e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.25939046331664584 0.03399989999999996 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_elbow_1_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.25939046331664584 0.03399989999999996 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0.03399989999999997 0.07925999999999998" rpy="0 -1.3089970069677395 -3.141592653589793" />
    <axis xyz="2.220446049250313e-16 -1.0000000000000002 0.0" />
    <parent link="l_upper_arm" />
    <child link="l_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0.040451182882303864 -0.000686000000000006 0.005323632143791272" rpy="0 0 0" />
      <mass value="0.636185" />
      <inertia ixx="0.000371447" ixy="4.34562e-06" ixz="-0.000105871" iyy="0.000674229" iyz="4.05222e-06" izz="0.000557115" />
    </inertial>
    <visual>
      <origin xyz="-0.29688696737542175 0 -0.07955060152271212" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_forearm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.29688696737542175 0 -0.07955060152271212" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_forearm_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_wrist_prosup" type="revolute">
    <origin xyz="0.03846242990265739 0.03399990000000003 -0.0052231681940338075" rpy="0 0 0" />
    <axis xyz="0.9659258438815126 2.220446049250313e-16 0.2588189794466167" />
    <parent link="l_elbow_1" />
    <child link="l_forearm" />
    <limit effort="50000" lower="-1.0471975511965976" upper="1.0471975511965976" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_forearm_skin_0" />
  <joint name="l_forearm_skin_0_fixed_joint" type="fixed">
    <origin xyz="0.045449328661829665 -0.032316899999999996 -0.006286560379014218" rpy="1.6918152229167884 -0.2710267443407179 0.07278827131846853" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_0" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_1" />
  <joint name="l_forearm_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.03337289358257036 -0.031066200000000016 -0.019845686771095515" rpy="1.8669402327820506 -0.27444253376399064 0.04212287374727489" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_1" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_2" />
  <joint name="l_forearm_skin_2_fixed_joint" type="fixed">
    <origin xyz="0.01469889298522637 -0.033518400000000004 -0.016011733837060345" rpy="1.7284728701922578 -0.2640152191158104 0.014260046719677696" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_2" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_3" />
  <joint name="l_forearm_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.04556729362200616 0.02865100000000001 -0.006330009293506465" rpy="-1.6948728085876998 -0.2697577271044896 -0.061995217850980305" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_4" />
  <joint name="l_forearm_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.0635326332996175 0.02587700000000001 -0.008997842580659854" rpy="-1.8174787010829498 -0.28740688488516286 -0.09983161528264395" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_4" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_5" />
  <joint name="l_forearm_skin_5_fixed_joint" type="fixed">
    <origin xyz="0.06882119419679653 0.015709 -0.023113336179072505" rpy="-2.541047580603648 -0.38562726064167896 -0.08672275692033206" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_5" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_6" />
  <joint name="l_forearm_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0333948436254737 0.027308000000000027 -0.019832558343293956" rpy="-1.866281646532607 -0.27288633618099856 -0.037106803378281816" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_6" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_7" />
  <joint name="l_forearm_skin_7_fixed_joint" type="fixed">
    <origin xyz="0.014722426007426952 0.02970199999999998 -0.015932648270323382" rpy="-1.7256464085706567 -0.2639929007222682 -0.014380110925327112" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_7" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_8" />
  <joint name="l_forearm_skin_8_fixed_joint" type="fixed">
    <origin xyz="0.0228528628554271 0.007545999999999997 -0.041885146374950645" rpy="-2.9480197913728667 -0.27060509051232073 -0.0017870807434848186" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_8" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_9" />
  <joint name="l_forearm_skin_9_fixed_joint" type="fixed">
    <origin xyz="0.03760327346828466 0.016715000000000008 -0.03401633711864639" rpy="-2.5840651770760545 -0.29332171959950476 -0.020308579627615755" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_9" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_10" />
  <joint name="l_forearm_skin_10_fixed_joint" type="fixed">
    <origin xyz="0.05422852108875307 0.007546000000000011 -0.03214690828659369" rpy="-2.9412331340552202 -0.3283044719221903 -0.01396627819357275" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_10" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_11" />
  <joint name="l_forearm_skin_11_fixed_joint" type="fixed">
    <origin xyz="0.05422409120236691 -0.011283199999999993 -0.03214312594517525" rpy="2.9392983595663433 -0.3291013897448523 0.01427348912915269" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_11" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_12" />
  <joint name="l_forearm_skin_12_fixed_joint" type="fixed">
    <origin xyz="0.037599463386836625 -0.020455600000000018 -0.034019117996090566" rpy="2.5830350596406384 -0.29483050206974426 0.02132685044803458" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_12" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_13" />
  <joint name="l_forearm_skin_13_fixed_joint" type="fixed">
    <origin xyz="0.022855086840518728 -0.0112878 -0.04189190092085042" rpy="2.948966791979468 -0.2705839471887793 0.0017738500676491309" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_13" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_14" />
  <joint name="l_forearm_skin_14_fixed_joint" type="fixed">
    <origin xyz="0.06877032763640067 -0.019399899999999998 -0.02302395585107192" rpy="2.5246225036344367 -0.3877945117708607 0.09129241116830253" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_14" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_15" />
  <joint name="l_forearm_skin_15_fixed_joint" type="fixed">
    <origin xyz="0.06337864196616988 -0.029384300000000002 -0.008794054555439966" rpy="1.8049276974140638 -0.28978328191575403 0.11393373930609194" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_15" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_16" />
  <joint name="l_forearm_skin_16_fixed_joint" type="fixed">
    <origin xyz="0.03792482186997504 -0.0327268 0.020636950360473926" rpy="1.4128000702560044 -0.25082462138972744 0.0758652301584316" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_16" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_17" />
  <joint name="l_forearm_skin_17_fixed_joint" type="fixed">
    <origin xyz="0.05431705488213746 -0.029964599999999994 0.030329124017862287" rpy="1.2722371620529929 -0.23059304703026898 0.10963722521909765" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_17" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_19" />
  <joint name="l_forearm_skin_19_fixed_joint" type="fixed">
    <origin xyz="0.03812661071376925 0.029053999999999996 0.02069060539304483" rpy="-1.415608887032208 -0.2525692902263517 -0.06444047470273734" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_19" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_22" />
  <joint name="l_forearm_skin_22_fixed_joint" type="fixed">
    <origin xyz="0.05441739504212797 0.026483000000000007 0.030603751660850165" rpy="-1.2658242727950597 -0.23432815137878313 -0.09370947388024636" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_22" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_24" />
  <joint name="l_forearm_skin_24_fixed_joint" type="fixed">
    <origin xyz="0.07003453195640522 0.007477000000000011 0.05006910871401307" rpy="-0.23489327644017152 -0.03881729939817665 -0.054829198999867323" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_24" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_25" />
  <joint name="l_forearm_skin_25_fixed_joint" type="fixed">
    <origin xyz="0.05359992162949282 0.015984000000000026 0.04546981250452139" rpy="-0.5642955277146758 -0.1369802721974407 -0.08196082566558262" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_25" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_28" />
  <joint name="l_forearm_skin_28_fixed_joint" type="fixed">
    <origin xyz="0.05358592721475831 -0.01965220000000001 0.04535203739698063" rpy="0.5793111069492733 -0.13399430677809196 0.08675978583118527" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_28" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_skin_29" />
  <joint name="l_forearm_skin_29_fixed_joint" type="fixed">
    <origin xyz="0.07003558050313372 -0.011193599999999984 0.05001110362329029" rpy="0.24863098220864197 -0.03831365567858803 0.05830266242661145" />
    <parent link="l_forearm" />
    <child link="l_forearm_skin_29" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_forearm_dh_frame" />
  <joint name="l_forearm_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.1028711023733811 7.000000000020878e-06 0.027564221311064674" rpy="2.879793333762637 0 1.5707963267948968" />
    <parent link="l_forearm" />
    <child link="l_forearm_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_wrist_1">
    <inertial>
      <origin xyz="-0.000981313804427647 -0.0011779999999999846 0.004083457739127433" rpy="0 0 0" />
      <mass value="0.0362152" />
      <inertia ixx="5.56774e-06" ixy="3.08362e-08" ixz="9.42153e-07" iyy="5.28838e-06" iyz="-1.58924e-07" izz="1.87579e-06" />
    </inertial>
    <visual>
      <origin xyz="-0.4003145305546131 -7.0000000000763896e-06 -0.10503808226943155" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.4003145305546131 -7.0000000000763896e-06 -0.10503808226943155" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="0.10342756317919133 7.000000000020878e-06 0.025487480746719426" rpy="0 0 0" />
    <axis xyz="0.2588189794466167 0.0 -0.9659258438815124" />
    <parent link="l_forearm" />
    <child link="l_wrist_1" />
    <limit effort="50000" lower="-1.3962634015954636" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0.0647680204056704 0.005630400000000035 0.02266022084492256" rpy="0 0 0" />
      <mass value="0.247806" />
      <inertia ixx="0.000162491" ixy="2.96453e-06" ixz="-3.68906e-05" iyy="0.000430657" iyz="2.06885e-05" izz="0.000304729" />
    </inertial>
    <visual>
      <origin xyz="-0.39968042405496884 0.019492899999999924 -0.10740460058694125" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hand_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_hand_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.39968042405496884 0.019492899999999924 -0.10740460058694125" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hand_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <origin xyz="-0.0006341064996442103 -0.0194999 0.0023665183175097023" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 1.0000000000000002 0.0" />
    <parent link="l_wrist_1" />
    <child link="l_hand" />
    <limit effort="50000" lower="-0.3490658503988659" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <link name="l_hand_dh_frame" />
  <joint name="l_hand_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.05765429784284365 -0.005556799999999987 0.013693832308330513" rpy="-1.5707963267948963 -0.2617993198271562 0" />
    <parent link="l_hand" />
    <child link="l_hand_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_hip_1">
    <inertial>
      <origin xyz="-0.0005145000000000149 -0.038075299999999986 -7.099999999998774e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.919978" />
      <inertia ixx="0.000404268" ixy="-1.26852e-06" ixz="1.11055e-06" iyy="0.000574741" iyz="-7.69474e-07" izz="0.000580025" />
    </inertial>
    <visual>
      <origin xyz="0.04285150000011213 0.025999999999999232 0.1519129999999679" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hip_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_hip_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04285150000011213 0.025999999999999232 0.1519129999999679" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hip_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0.006451499999999992 0.025999999999999968 -0.11991299999999999" rpy="0 0 -3.141592653589793" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="root_link" />
    <child link="r_hip_1" />
    <limit effort="55.5" lower="-0.7853981633974483" upper="2.3387411976724017" velocity="5.1" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="-0.0013753999999999988 3.4999999999757447e-06 -0.04428199999999996" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.418361" />
      <inertia ixx="0.000487866" ixy="-2.70231e-07" ixz="1.85338e-07" iyy="0.000286099" iyz="1.22793e-05" izz="0.000315174" />
    </inertial>
    <visual>
      <origin xyz="0.04285149980937101 0.07010000000000424 0.15191299999996632" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hip_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_hip_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04285149980937101 0.07010000000000424 0.15191299999996632" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_hip_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 -0.04409999999999998 0" rpy="0 0 0" />
    <axis xyz="-0.9999999999999998 0.0 -2.220446049250313e-16" />
    <parent link="r_hip_1" />
    <child link="r_hip_2" />
    <limit effort="37.0" lower="-0.3490658503988659" upper="2.0943951023931953" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_hip_3">
    <inertial>
      <origin xyz="-0.0001229999999999981 -0.00028229999999998534 0.008718000000000031" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <mass value="0.126212" />
      <inertia ixx="3.27938e-05" ixy="2.67901e-07" ixz="-4.41463e-09" iyy="5.69957e-05" iyz="3.32338e-08" izz="3.26449e-05" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980936601 -0.07010000000000244 -0.22621299999996644" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_hip_3_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980936601 -0.07010000000000244 -0.22621299999996644" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_leg_ft_sensor" type="fixed">
    <origin xyz="-0.0008575000000000041 0 -0.07429999999999995" rpy="3.141592653589793 0 0" />
    <parent link="r_hip_2" />
    <child link="r_hip_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_leg_ft" />
  <joint name="r_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="r_hip_3" />
    <child link="r_leg_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_leg">
    <inertial>
      <origin xyz="0.0033999000000000043 -2.9100000000018e-05 -0.078954" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.8035" />
      <inertia ixx="0.006477514229987116" ixy="0.0001295794295884975" ixz="5.482050947393938e-06" iyy="0.0014593786411035647" iyz="-0.0001366130868747447" izz="0.006467208238130081" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980936801 0.07010000000000305 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_upper_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980936801 0.07010000000000305 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 0.014399999999999996" rpy="-3.141592653589793 0 0" />
    <axis xyz="0.0 -2.220446049250313e-16 -0.9999999999999998" />
    <parent link="r_hip_3" />
    <child link="r_upper_leg" />
    <limit effort="37.0" lower="-1.3962634015954636" upper="1.3962634015954636" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_upper_leg_ems_gyro_eb8" />
  <joint name="r_upper_leg_ems_gyro_eb8_fixed_joint" type="fixed">
    <origin xyz="-0.01307899999999998 0.04040719999999998 -0.035654999999999964" rpy="1.5707963267948966 1.5707963267948961 0" />
    <parent link="r_upper_leg" />
    <child link="r_upper_leg_ems_gyro_eb8" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_leg_ems_gyro_eb11" />
  <joint name="r_upper_leg_ems_gyro_eb11_fixed_joint" type="fixed">
    <origin xyz="-0.013081000000000002 -0.04040700000000001 -0.087979" rpy="1.5707963267948966 1.5707963267948961 0" />
    <parent link="r_upper_leg" />
    <child link="r_upper_leg_ems_gyro_eb11" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_leg_back_contact" />
  <joint name="r_upper_leg_back_contact_fixed_joint" type="fixed">
    <origin xyz="-0.05119989999999999 0 0.014599999999999946" rpy="0 1.5707963267948963 0" />
    <parent link="r_upper_leg" />
    <child link="r_upper_leg_back_contact" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_leg_dh_frame" />
  <joint name="r_upper_leg_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0 0 -0.14582499999999995" rpy="1.5707963267948966 0 0" />
    <parent link="r_upper_leg" />
    <child link="r_upper_leg_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg">
    <inertial>
      <origin xyz="0.0012363000000000027 -0.003513100000000033 -0.08879400000000004" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.472" />
      <inertia ixx="0.00423993167477533" ixy="0.00022881454885381036" ixz="-5.556464594531433e-05" iyy="0.0015209504344685463" iyz="-0.0002641329792432387" izz="0.004573585842061655" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980936701 0.07010000019073806 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shank_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_lower_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980936701 0.07010000019073806 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_shank_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.14582499999999995" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="r_upper_leg" />
    <child link="r_lower_leg" />
    <limit effort="37.0" lower="-2.1642082724729685" upper="0.06981317007977318" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_lower_leg_ems_gyro_eb9" />
  <joint name="r_lower_leg_ems_gyro_eb9_fixed_joint" type="fixed">
    <origin xyz="0.044503292 0.014343499999999974 -0.08830099999999996" rpy="-3.1415926535897905 -1.3526297834539558 0" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_ems_gyro_eb9" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_0" />
  <joint name="r_lower_leg_skin_0_fixed_joint" type="fixed">
    <origin xyz="0.054411699999999986 -0.031213999999999992 -0.002634000000000025" rpy="2.0917380908554746e-06 -1.4153067624694633 2.48648458622082" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_0" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_3" />
  <joint name="r_lower_leg_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.051578780000000005 0.03042049999999999 -0.0028429999999999844" rpy="0 -1.4295105408285231 -2.3039148418553874" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_4" />
  <joint name="r_lower_leg_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.058310299999999995 0.016783599999999996 0.007272000000000001" rpy="-2.9863636151870843e-07 -1.256367488755018 -2.758923800870981" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_4" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_5" />
  <joint name="r_lower_leg_skin_5_fixed_joint" type="fixed">
    <origin xyz="0.06365029999999999 0.00030940000000000134 -0.0019720000000000293" rpy="0 -1.3865221506831833 -3.1414716980716264" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_5" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_6" />
  <joint name="r_lower_leg_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.05208552 0.03044339999999998 -0.022148999999999974" rpy="-3.1415892795257605 -1.4678512341064953 0.8374928890768593" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_6" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_9" />
  <joint name="r_lower_leg_skin_9_fixed_joint" type="fixed">
    <origin xyz="0.0598214 0.016797299999999987 -0.03096199999999999" rpy="-3.1415920235620423 -1.3422475532506952 0.37929447771782354" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_9" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_10" />
  <joint name="r_lower_leg_skin_10_fixed_joint" type="fixed">
    <origin xyz="0.0644607 0.00034239999999997883 -0.021204999999999974" rpy="3.141592653553929 -1.4709580354104241 0.00043002167526072775" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_10" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_11" />
  <joint name="r_lower_leg_skin_11_fixed_joint" type="fixed">
    <origin xyz="0.06071079999999999 -0.01609160000000001 -0.030884999999999996" rpy="-3.1415921825227295 -1.32811804060386 -0.27213836787954737" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_11" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_14" />
  <joint name="r_lower_leg_skin_14_fixed_joint" type="fixed">
    <origin xyz="0.05504769999999999 -0.03117600000000001 -0.02190000000000003" rpy="-3.141591818848249 -1.4650273563521197 -0.6540334071673023" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_14" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_15" />
  <joint name="r_lower_leg_skin_15_fixed_joint" type="fixed">
    <origin xyz="0.05917079999999999 -0.016178800000000007 0.0072429999999999994" rpy="4.274842569949443e-07 -1.2520363307607896 2.8679885947088186" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_15" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_16" />
  <joint name="r_lower_leg_skin_16_fixed_joint" type="fixed">
    <origin xyz="0.027287499999999985 -0.050287 -0.004549000000000025" rpy="1.3307591512293707e-05 -1.5326085351498482 1.9628024283508803" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_16" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_17" />
  <joint name="r_lower_leg_skin_17_fixed_joint" type="fixed">
    <origin xyz="0.027874999999999987 -0.05031200000000001 -0.023882000000000014" rpy="-3.141564526201752 -1.563662402374811 -1.1802250875588731" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_17" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_19" />
  <joint name="r_lower_leg_skin_19_fixed_joint" type="fixed">
    <origin xyz="0.035753400000000005 0.04106279999999999 0.006064999999999987" rpy="-8.908777174257102e-07 -1.4349869697782824 -2.1586361801672447" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_19" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_20" />
  <joint name="r_lower_leg_skin_20_fixed_joint" type="fixed">
    <origin xyz="0.023441900000000012 0.04799079999999998 -0.004952000000000012" rpy="-3.2055654966350685e-06 -1.5001551303072314 -1.8675509241250097" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_20" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_21" />
  <joint name="r_lower_leg_skin_21_fixed_joint" type="fixed">
    <origin xyz="0.02427040000000001 0.04853779999999998 -0.024276999999999993" rpy="2.2967114955750172e-05 -1.5554551388057172 -1.8741197231626954" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_21" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_28" />
  <joint name="r_lower_leg_skin_28_fixed_joint" type="fixed">
    <origin xyz="0.04087214999999999 -0.04244000000000002 -0.03275600000000001" rpy="3.1415808886539165 -1.5225246216918655 -0.9296810297631274" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_28" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_29" />
  <joint name="r_lower_leg_skin_29_fixed_joint" type="fixed">
    <origin xyz="0.038466369999999986 -0.04351600000000001 -0.05242000000000002" rpy="3.1415801704422774 -1.5342984156258153 -0.9154363466305139" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_29" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_31" />
  <joint name="r_lower_leg_skin_31_fixed_joint" type="fixed">
    <origin xyz="0.03914637999999999 -0.04227099999999999 0.006327000000000027" rpy="-6.583817471389409e-07 -1.4186494462021593 2.2085303298592955" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_31" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_32" />
  <joint name="r_lower_leg_skin_32_fixed_joint" type="fixed">
    <origin xyz="0.045983010000000005 0.032584699999999966 -0.080733" rpy="-3.141590149878832 -1.5223828979770995 0.6459403808870791" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_32" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_35" />
  <joint name="r_lower_leg_skin_35_fixed_joint" type="fixed">
    <origin xyz="0.047748659999999984 -0.031231999999999996 -0.08011299999999999" rpy="-3.1415866827530436 -1.517584673322529 -0.541532486468427" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_35" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_36" />
  <joint name="r_lower_leg_skin_36_fixed_joint" type="fixed">
    <origin xyz="0.05322408999999999 -0.01560180000000004 -0.088362" rpy="-3.141590341443774 -1.5158726528065043 -0.20740733566009956" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_36" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_37" />
  <joint name="r_lower_leg_skin_37_fixed_joint" type="fixed">
    <origin xyz="0.05525719999999999 0.0009643999999999903 -0.078318" rpy="-3.1415818045233417 -1.5231833689799856 0.007524505830633038" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_37" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_38" />
  <joint name="r_lower_leg_skin_38_fixed_joint" type="fixed">
    <origin xyz="0.04880466999999999 -0.031263 -0.060757000000000005" rpy="3.1415866519890936 -1.515729955403707 -0.5421535995897704" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_38" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_41" />
  <joint name="r_lower_leg_skin_41_fixed_joint" type="fixed">
    <origin xyz="0.05660089999999999 -0.01591290000000002 -0.049853999999999954" rpy="-3.1415919882511 -1.4068134359704096 -0.24823308941290081" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_41" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_42" />
  <joint name="r_lower_leg_skin_42_fixed_joint" type="fixed">
    <origin xyz="0.057010599999999995 0.000796199999999983 -0.059079999999999966" rpy="3.14158970239263 -1.4352475041611767 0.006879436515041273" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_42" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_43" />
  <joint name="r_lower_leg_skin_43_fixed_joint" type="fixed">
    <origin xyz="0.04712542 0.03236529999999998 -0.06136200000000003" rpy="-3.1415913662061943 -1.5384303823718677 0.6242175236666732" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_43" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_46" />
  <joint name="r_lower_leg_skin_46_fixed_joint" type="fixed">
    <origin xyz="0.0558156 0.01721639999999998 -0.05018" rpy="-3.141589878093782 -1.4275988160283246 0.3256077108756132" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_46" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_47" />
  <joint name="r_lower_leg_skin_47_fixed_joint" type="fixed">
    <origin xyz="0.052641629999999995 0.01763889999999997 -0.08886" rpy="3.141589635185022 -1.51690559405793 0.26264042505775587" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_47" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_49" />
  <joint name="r_lower_leg_skin_49_fixed_joint" type="fixed">
    <origin xyz="0.04113137 0.032438499999999953 -0.138859" rpy="-3.141589347506919 -1.489961356950246 0.729763592113092" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_49" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_50" />
  <joint name="r_lower_leg_skin_50_fixed_joint" type="fixed">
    <origin xyz="0.04301694700000001 0.03252729999999996 -0.11946899999999999" rpy="3.1415906959631426 -1.4990073263616448 0.6957840200808761" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_50" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_51" />
  <joint name="r_lower_leg_skin_51_fixed_joint" type="fixed">
    <origin xyz="0.051415829999999996 0.017758999999999962 -0.10820600000000002" rpy="-3.141588901786459 -1.5062847571686897 0.27207993571349487" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_51" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_52" />
  <joint name="r_lower_leg_skin_52_fixed_joint" type="fixed">
    <origin xyz="0.052998319999999995 0.0012663999999999592 -0.11689500000000003" rpy="-3.1415916404202857 -1.5031867442105085 0.010871726099418466" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_52" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_53" />
  <joint name="r_lower_leg_skin_53_fixed_joint" type="fixed">
    <origin xyz="0.05207311999999999 -0.015433900000000042 -0.10765399999999997" rpy="3.1415906398667093 -1.5059530744712215 -0.21140732289166783" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_53" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_54" />
  <joint name="r_lower_leg_skin_54_fixed_joint" type="fixed">
    <origin xyz="0.045127079999999986 -0.030749000000000026 -0.11878700000000003" rpy="3.141588251928216 -1.4974514557145624 -0.5751153744726872" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_54" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_55" />
  <joint name="r_lower_leg_skin_55_fixed_joint" type="fixed">
    <origin xyz="0.04350266299999999 -0.030489000000000016 -0.13814300000000007" rpy="3.1415890648626297 -1.4899578703820784 -0.5972199437885269" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_55" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_56" />
  <joint name="r_lower_leg_skin_56_fixed_joint" type="fixed">
    <origin xyz="0.049268389999999995 -0.015121000000000051 -0.1462179999999999" rpy="-3.141589204039199 -1.491248198275157 -0.22348447640041147" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_56" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_60" />
  <joint name="r_lower_leg_skin_60_fixed_joint" type="fixed">
    <origin xyz="0.04836967 0.01805599999999996 -0.14693799999999996" rpy="-3.141591733372508 -1.4898596852742692 0.3029518719544257" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_60" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_lower_leg_skin_61" />
  <joint name="r_lower_leg_skin_61_fixed_joint" type="fixed">
    <origin xyz="0.051619519999999995 0.0014265999999999723 -0.13616899999999993" rpy="-3.141591009251115 -1.4960209708613401 0.013201427520491136" />
    <parent link="r_lower_leg" />
    <child link="r_lower_leg_skin_61" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0.015143405473968807 -0.0008685000000000082 4.2859082720503316e-05" rpy="1.3089971473150515 0 1.5707963267948972" />
      <mass value="0.6803" />
      <inertia ixx="0.0004046207392315529" ixy="8.523488844593136e-06" ixz="-2.8913590319053794e-05" iyy="0.0004379396781535379" iyz="3.7330395179426065e-05" izz="0.00031892819418424145" />
    </inertial>
    <visual>
      <origin xyz="-0.10974272424511755 0.07010000019073763 0.5784445022502984" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_ankle_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_ankle_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10974272424511755 0.07010000019073763 0.5784445022502984" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_ankle_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.20049999999999996" rpy="0 0.2617991794798451 0" />
    <axis xyz="-6.661338147750939e-16 1.0000000000000002 4.440892098500626e-16" />
    <parent link="r_lower_leg" />
    <child link="r_ankle_1" />
    <limit effort="37.0" lower="-0.8726646259971648" upper="0.3490658503988659" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_ankle_2">
    <inertial>
      <origin xyz="0.0011452157753235048 -8.299999999988872e-06 -0.038511854107377785" rpy="1.3089971473150515 0 1.5707963267948972" />
      <mass value="0.265337" />
      <inertia ixx="0.000327646" ixy="-7.94989e-08" ixz="8.24551e-09" iyy="0.000244632" iyz="2.0701e-05" izz="0.000155777" />
    </inertial>
    <visual>
      <origin xyz="-0.10974272442308745 0.07010000019073363 0.5784445022026116" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_foot_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_ankle_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10974272442308745 0.07010000019073363 0.5784445022026116" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_foot_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="-1.0000001561184808 -6.013654019199066e-16 1.197939497389039e-07" />
    <parent link="r_ankle_1" />
    <child link="r_ankle_2" />
    <limit effort="37.0" lower="-0.4363323129985824" upper="0.4363323129985824" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.039779742643594365 0.004553699994905444 -0.006311816589999797" rpy="-1.8325955078225733 0 -1.5707963267948988" />
      <mass value="0.357881" />
      <inertia ixx="0.00109611" ixy="-2.9193e-07" ixz="-3.70109e-05" iyy="0.00125706" iyz="5.10952e-06" izz="0.000215359" />
    </inertial>
    <visual>
      <origin xyz="-0.10624279747351179 -0.07010000018839523 -0.638744845567865" rpy="-1.8325955078225733 0 -1.5707963267948988" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_sole_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="r_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10624279747351179 -0.07010000018839523 -0.638744845567865" rpy="-1.8325955078225733 0 -1.5707963267948988" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_r_sole_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="r_foot_ft_sensor" type="fixed">
    <origin xyz="-0.0034999280659716164 0 -0.060500343280208146" rpy="3.141592652417863 0 0" />
    <parent link="r_ankle_2" />
    <child link="r_foot" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_sole" />
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0.021450226059648816 0 0.006691276652475264" rpy="-3.1415926535897913 0.2617991810276664 0" />
    <parent link="r_foot" />
    <child link="r_sole" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_foot_ft" />
  <joint name="r_foot_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="r_foot" />
    <child link="r_foot_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_hip_1">
    <inertial>
      <origin xyz="-0.0005107999999999918 0.03809229999999998 -8.299999999999974e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.919725" />
      <inertia ixx="0.000404539" ixy="1.18502e-06" ixz="-9.64514e-07" iyy="0.000573315" iyz="-1.06028e-06" izz="0.000578982" />
    </inertial>
    <visual>
      <origin xyz="0.04285150000005946 -0.025999999999999673 0.15191299999998345" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hip_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_hip_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04285150000005946 -0.025999999999999673 0.15191299999998345" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hip_1_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0.006451499999999999 -0.026000000000000023 -0.11991299999999999" rpy="0 0 -3.141592653589793" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="root_link" />
    <child link="l_hip_1" />
    <limit effort="55.5" lower="-0.7853981633974483" upper="2.3387411976724017" velocity="5.1" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="-0.0015761999999999998 -1.939999999998887e-05 -0.04405299999999995" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.421106" />
      <inertia ixx="0.000494284" ixy="1.5483e-07" ixz="-1.86308e-07" iyy="0.000288736" iyz="1.52962e-05" izz="0.000319008" />
    </inertial>
    <visual>
      <origin xyz="0.04285149980932397 -0.07010000000000878 0.15191299999997981" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hip_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_hip_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04285149980932397 -0.07010000000000878 0.15191299999997981" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_hip_2_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0.044099999999999986 0" rpy="0 0 0" />
    <axis xyz="0.9999999999999998 0.0 2.220446049250313e-16" />
    <parent link="l_hip_1" />
    <child link="l_hip_2" />
    <limit effort="37.0" lower="-0.3490658503988659" upper="2.0943951023931953" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_hip_3">
    <inertial>
      <origin xyz="-0.0001229999999999981 -0.000282300000000027 0.008718000000000031" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <mass value="0.126212" />
      <inertia ixx="3.27938e-05" ixy="2.67901e-07" ixz="-4.41463e-09" iyy="5.69957e-05" iyz="3.32338e-08" izz="3.26449e-05" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980932098 0.07010000000001013 -0.22621299999998032" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_hip_3_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980932098 0.07010000000001013 -0.22621299999998032" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_leg_ft_sensor" type="fixed">
    <origin xyz="-0.0008575000000000041 0 -0.07429999999999995" rpy="3.141592653589793 0 0" />
    <parent link="l_hip_2" />
    <child link="l_hip_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_leg_ft" />
  <joint name="l_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="l_hip_3" />
    <child link="l_leg_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_leg">
    <inertial>
      <origin xyz="0.0033868000000000023 0.00010179999999999911 -0.07891600000000001" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.8084" />
      <inertia ixx="0.0064851267308372795" ixy="-0.00012421121423996344" ixz="-3.973994214790893e-06" iyy="0.0014625052983306384" iyz="-0.00013681806887964204" izz="0.006476192420462333" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980932098 -0.07010000000000993 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_upper_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980932098 -0.07010000000000993 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_thigh_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 0.014399999999999996" rpy="-3.141592653589793 0 0" />
    <axis xyz="0.0 2.220446049250313e-16 0.9999999999999998" />
    <parent link="l_hip_3" />
    <child link="l_upper_leg" />
    <limit effort="37.0" lower="-1.3962634015954636" upper="1.3962634015954636" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_upper_leg_ems_gyro_eb6" />
  <joint name="l_upper_leg_ems_gyro_eb6_fixed_joint" type="fixed">
    <origin xyz="-0.013081000000000002 -0.040407200000000004 -0.087979" rpy="1.5707963267948966 1.5707963267948961 0" />
    <parent link="l_upper_leg" />
    <child link="l_upper_leg_ems_gyro_eb6" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_leg_ems_gyro_eb10" />
  <joint name="l_upper_leg_ems_gyro_eb10_fixed_joint" type="fixed">
    <origin xyz="-0.013078999999999986 0.040407 -0.035654999999999964" rpy="-1.570796326794897 -1.570796326794896 0" />
    <parent link="l_upper_leg" />
    <child link="l_upper_leg_ems_gyro_eb10" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_leg_back_contact" />
  <joint name="l_upper_leg_back_contact_fixed_joint" type="fixed">
    <origin xyz="-0.05125669999999998 0 0.014599999999999946" rpy="0 1.5707963267948963 0" />
    <parent link="l_upper_leg" />
    <child link="l_upper_leg_back_contact" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_leg_dh_frame" />
  <joint name="l_upper_leg_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0 0 -0.14582499999999995" rpy="1.5707963267948966 0 0" />
    <parent link="l_upper_leg" />
    <child link="l_upper_leg_dh_frame" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_lower_leg">
    <inertial>
      <origin xyz="0.0009997000000000061 0.0034968999999999834 -0.088567" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.4724" />
      <inertia ixx="0.0042369860649861665" ixy="-0.00023961518142281364" ixz="6.76166218238396e-05" iyy="0.0015222131363604985" iyz="-0.00023314283575035712" izz="0.004570071832070392" />
    </inertial>
    <visual>
      <origin xyz="0.04370899980931698 -0.0701000001907579 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shank_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_lower_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.04370899980931698 -0.0701000001907579 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_shank_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.14582499999999995" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="l_upper_leg" />
    <child link="l_lower_leg" />
    <limit effort="37.0" lower="-2.1642082724729685" upper="0.06981317007977318" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_lower_leg_ems_gyro_eb7" />
  <joint name="l_lower_leg_ems_gyro_eb7_fixed_joint" type="fixed">
    <origin xyz="0.04450329199999999 0.011818499999999968 -0.08830099999999996" rpy="-3.1415926535897905 -1.3526297834539558 0" />
    <parent link="l_lower_leg" />
    <child link="l_lower_leg_ems_gyro_eb7" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_ankle_1">
    <inertial>
      <origin xyz="0.015152971856010333 0.0009021000000000029 4.2316556559285345e-05" rpy="1.3089971473150515 0 1.5707963267948972" />
      <mass value="0.6798" />
      <inertia ixx="0.00040447618553062084" ixy="-8.97867775831874e-06" ixz="2.9134846047326194e-05" iyy="0.00043720150287133953" iyz="3.730206268073148e-05" izz="0.00031828795462876227" />
    </inertial>
    <visual>
      <origin xyz="-0.10974272424516864 -0.07010000019077839 0.5784445022502847" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_ankle_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_ankle_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10974272424516864 -0.07010000019077839 0.5784445022502847" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_ankle_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.20049999999999996" rpy="0 0.2617991794798451 0" />
    <axis xyz="-6.661338147750939e-16 1.0000000000000002 4.440892098500626e-16" />
    <parent link="l_lower_leg" />
    <child link="l_ankle_1" />
    <limit effort="37.0" lower="-0.8726646259971648" upper="0.3490658503988659" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_ankle_2">
    <inertial>
      <origin xyz="0.0011452157753235326 -8.299999999974994e-06 -0.038511854107377674" rpy="1.3089971473150515 0 1.5707963267948972" />
      <mass value="0.265337" />
      <inertia ixx="0.000327646" ixy="-7.94989e-08" ixz="8.24551e-09" iyy="0.000244632" iyz="2.0701e-05" izz="0.000155777" />
    </inertial>
    <visual>
      <origin xyz="-0.10974272442313178 -0.07010000019077639 0.5784445022025997" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_foot_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_ankle_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10974272442313178 -0.07010000019077639 0.5784445022025997" rpy="1.3089971473150515 0 1.5707963267948972" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_foot_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="1.0000001561184808 6.013654019199066e-16 -1.197939497389039e-07" />
    <parent link="l_ankle_1" />
    <child link="l_ankle_2" />
    <limit effort="37.0" lower="-0.4363323129985824" upper="0.4363323129985824" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.039750932040142115 -0.004553700065474869 -0.006325837575665405" rpy="-1.8325955188932355 0 -1.570796326794913" />
      <mass value="0.357881" />
      <inertia ixx="0.00109523" ixy="2.85562e-07" ixz="3.69444e-05" iyy="0.00125599" iyz="5.08349e-06" izz="0.000215553" />
    </inertial>
    <visual>
      <origin xyz="-0.10624280452087159 0.07010000017001501 -0.6387448443895202" rpy="-1.8325955188932355 0 -1.570796326794913" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_sole_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="l_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.10624280452087159 0.07010000017001501 -0.6387448443895202" rpy="-1.8325955188932355 0 -1.570796326794913" />
      <geometry>
        <mesh filename="package://iCub/meshes/simmechanics/2-5_plus/sim_sea_2-5_l_sole_prt-binary.stl" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="l_foot_ft_sensor" type="fixed">
    <origin xyz="-0.0034999280659716164 0 -0.060500343280208146" rpy="-3.141592643239301 0 0" />
    <parent link="l_ankle_2" />
    <child link="l_foot" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_sole" />
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0.021450226059648844 0 0.006691276652475486" rpy="-3.1415926535897634 0.2617991920983335 0" />
    <parent link="l_foot" />
    <child link="l_sole" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_foot_ft" />
  <joint name="l_foot_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="l_foot" />
    <child link="l_foot_ft" />
    <dynamics damping="0.1" />
  </joint>
  <link name="base_link" />
  <joint name="base_link_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 0 0" />
    <parent link="root_link" />
    <child link="base_link" />
  </joint>
  <link name="l_foot_dh_frame" />
  <joint name="l_foot_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.0 0 0.004" rpy="0 1.5708 0" />
    <axis xyz="0 0 0" />
    <parent link="l_foot" />
    <child link="l_foot_dh_frame" />
  </joint>
  <link name="r_foot_dh_frame" />
  <joint name="r_foot_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.0 0 0.004" rpy="0 1.5708 0" />
    <axis xyz="0 0 0" />
    <parent link="r_foot" />
    <child link="r_foot_dh_frame" />
  </joint>
  <sensor name="l_leg_ft" type="force_torque">
    <parent joint="l_leg_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="2.220446049250313e-16 -2.220446049250314e-16 2.220446049250313e-16" xyz="0.0 -1.3877787807814457e-17 0.0" />
  </sensor>
  <sensor name="r_leg_ft" type="force_torque">
    <parent joint="r_leg_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="2.220446049250313e-16 -2.220446049250314e-16 2.220446049250313e-16" xyz="0.0 0.0 0.0" />
  </sensor>
  <sensor name="l_foot_ft" type="force_torque">
    <parent joint="l_foot_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="8.326672905715809e-17 7.89941954365876e-17 -1.1102230252060279e-16" xyz="2.7755575615628914e-17 0.0 0.0" />
  </sensor>
  <sensor name="r_foot_ft" type="force_torque">
    <parent joint="r_foot_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="-1.234981408297681e-16 -2.7755575615628907e-17 -9.476347689503035e-17" xyz="-2.7755575615628914e-17 0.0 -1.1102230246251565e-16" />
  </sensor>
  <sensor name="l_arm_ft" type="force_torque">
    <parent joint="l_arm_ft_sensor" />
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="-4.3625653762663687e-16 -1.3089970069677406 -3.1415926535897922" xyz="0.05093014324520106 1.3877787807814457e-17 0.029175829465900395" />
  </sensor>
  <sensor name="r_arm_ft" type="force_torque">
    <parent joint="r_arm_ft_sensor" />
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="-6.358700866473837e-16 -1.3089970069677404 6.58301142551668e-16" xyz="-0.05089730176650909 1.3877787807814457e-17 0.029167029620599215" />
  </sensor>
</robot>
