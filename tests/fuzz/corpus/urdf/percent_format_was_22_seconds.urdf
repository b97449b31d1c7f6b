<?xml version="1.0"?>
<!-- icub-forcesim iCub (thesis era): derived from robotology/icub-models iCub/robots/iCubLisboa01/model.urdf.
     CC BY-SA 4.0, see models/icub_urdf/README.md for the derivation steps and every repair. -->
<robot name="iCub">
  <material name="icub_white"><color rgba="0.85 0.85 0.85 1"/></material>
  <material name="icub_dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <link name="root_link">
    <inertial>
      <mass value="4.72"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.01612666667" ixy="0" ixz="0" iyy="0.008692666667" iyz="0" izz="0.01530066667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.17 0.11"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.17 0.11"/></geometry>
    </collision>
  </link>
  <link name="l_hip_1">
    <inertial>
      <mass value="0.754"/>
      <origin xyz="0 -0.0782 0" rpy="0 0 0"/>
      <inertia ixx="0.0004710~6" ixy="2.059e-06" ixz="1.451e-06" iyy="0.000346478" iyz="1.545e-06" izz="0.000510315"/>
    </inertial>
  </link>
  <link name="r_hip_1">
    <inertial>
      <mass value="0.754"/>
      <origin xyz="0 -0.0782 0" rpy="0 0 0"/>
      <inertia ixx="0.000471076" ixy="2.059e-06" ixz="-1.451e-06" iyy="0.000346478" iyz="-1.545e-06" izz="0.000510315"/>
    </inertial>
  </link>
  <link name="torso_1">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <link name="l_hip_2">
    <inertial>
      <mass value="0.526"/>
      <origin xyz="0 0 0.03045" rpy="0 0 0"/>
      <inertia ixx="0.000561583" ixy="-7.4e-08" ixz="1.0835e-05" iyy="0.000738049" iyz="-6.2e-08" izz="0.000294119"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
    </collision>
  </link>
  <link name="r_hip_2">
    <inertial>
      <mass value="0.526"/>
      <origin xyz="0 0 0.03045" rpy="0 0 0"/>
      <inertia ixx="0.000561583" ixy="7.4e-08" ixz="1.0835e-05" iyy="0.000738049" iyz="6.2e-08" izz="0.000294119"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.042"/></geometry>
    </collision>
  </link>
  <link name="torso_2">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <link name="l_hip_3">
  </link>
  <link name="r_hip_3">
  </link>
  <link name="chest">
    <inertial>
      <mass value="4.81"/>
      <origin xyz="0.00222898 0.075 0" rpy="0 0 0"/>
      <inertia ixx="0.07472" ixy="-3.6e-06" ixz="-4.705e-05" iyy="0.08145" iyz="0.004567" izz="0.01306"/>
    </inertial>
    <visual>
      <origin xyz="-0.0055 0.088 0" rpy="1.5707963267948966 0 -3.141592653589793"/>
      <geometry><box size="0.11 0.15 0.2"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-0.0055 0.088 0" rpy="1.5707963267948966 0 -3.141592653589793"/>
      <geometry><box size="0.11 0.15 0.2"/></geometry>
    </collision>
  </link>
  <link name="l_upper_leg">
    <inertial>
      <mass value="2.175"/>
      <origin xyz="0.00144 -0.15943 -0.00039" rpy="0 0 0"/>
      <inertia ixx="0.00759107" ixy="-6.726e-05" ixz="2.267e-06" iyy="0.00142302" iyz="3.63726e-05" izz="0.00755385"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.12685 0" rpy="0 1.5707963267948966 -1.5707963267948968"/>
      <geometry><cylinder radius="0.045" length="0.1935"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origiN xyz="0 -0.12685 0" rpy="0 1.5707963267948966 -1.5707963267948968"/>
      <geometry><cylinder radius="0.045" length="0.1935"/></geometry>
    </collision>
  </link>
  <link name="l_leg_ft">
  </link>
  <link name="r_upper_leg">
    <inertial>
      <mass value="2.175"/>
      <origin xyz="0.00144 -0.15943 0.00039" rpy="0 0 0"/>
      <inertia ixx="0.00759107" ixy="-6.726e-05" ixz="-2.267e-06" iyy="0.00142302" iyz="-3.63726e-05" izz="0.00755385"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.12685 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.045" length="0.1935"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 -0.12685 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.045" length="0.1935"/></geometry>
    </collision>
  </link>
  <link name="r_leg_ft">
  </link>
  <link name="l_shoulder_1">
    <inertial>
      <mass value="0.189"/>
      <origin xyz="-5e-06 0.0187 -0.00119" rpy="0 0 0"/>
      <inertia ixx="5.4421e-05" ixy="9e-09" ixz="0" iyy="9.331e-06" iyz="-1.7e-08" izz="5.4862e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 -2.56960808e-05 -5.864905312e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.036"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 -2.56960808e-05 %5.864905312e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.036"/></geometry>
    </collision>
  </link>
  <link name="neck_1">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <link name="r_shoulder_1">
    <inertial>
      <mass value="0.189"/>
      <origin xyz="5e-06 0.0187 0.00119" rpy="0 0 0"/>
      <inertia ixx="0.000123" ixy="2.1e-08" ixz="-1e-09" iyy="2.44e-05" iyz="4.22e-06" izz="0.000113"/>
    </inertial>
    <visual>
      <origin xyz="0 -2.56960808e-05 5.864905312e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.036"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 -2.56960808e-05 5.864905312e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.036"/></geometry>
    </collision>
  </link>
  <link name="l_lower_leg">
    <inertial>
      <mass value="1.264"/>
      <origin xyz="-0.1071 0.00182 0.00211" rpy="0 0 0"/>
      <inertia ixx="0.00099895" ixy="-0.000185699" ixz="-6.3147e-05" iyy="0.00445054" iyz="7.86e-07" izz="0.00420766"/>
    </inertial>
    <visual>
      <origin xyz="-0.1065 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.213"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-0.1065 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.213"/></geometry>
    </collision>
  </link>
  <link name="r_lower_leg">
    <inertial>
      <mass value="1.264"/>
      <origin xyz="-0.1071 0.00182 -0.00211" rpy="0 0 0"/>
      <inertia ixx="0.00099895" ixy="-0.000185699" ixz="6.3147e-05" iyy="0.00445054" iyz="-7.86e-07" izz="0.00420766"/>
    </inertial>
    <visual>
      <origin xyz="-0.1065 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.213"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-0.1065 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.213"/></geometry>
    </collision>
  </link>
  <link name="l_shoulder_2">
    <inertial>
      <mass value="0.179"/>
      <origin xyz="9.4e-05 -0.00627 0.0166" rpy="0 0 0"/>
      <inertia ixx="0.0001372" ixy="4.66e-07" ixz="3.65e-07" iyy="8.2927e-05" iyz="-2.0524e-05" izz="9.9274e-05"/>
    </inertial>
  </link>
  <link name="neck_2">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 1e-05 0.0102" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.022" length="0.034"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 1e-05 0.0102" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.022" length="0.034"/></geometry>
    </collision>
  </link>
  <link name="r_shoulder_2">
    <inertial>
      <mass value="0.179"/>
      <origin xyz="-9.4e-05 -0.00627 -0.0166" rpy="0 0 0"/>
      <inertia ixx="0.000137" ixy="-4.53e-07" ixz="2.03e-07" iyy="8.3e-05" iyz="2.07e-05" izz="9.93e-05"/>
    </inertial>
  </link>
  <link name="l_ankle_1">
    <inertial>
      <mass value="0.746"/>
      <origin xyz="-0.0054 0.00163 0.0172" rpy="0 0 0"/>
      <inertia ixx="0.00063323" ixy="-7.081e-06" ixz="4.1421e-05" iyy="0.00068776" iyz="2.0817e-05" izz="0.000313897"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
    </collision>
  </link>
  <link name="r_ankle_1">
    <inertial>
      <mass value="0.746"/>
      <origin xyz="-0.0054 0.00163 -0.0172" rpy="0 0 0"/>
      <inertia ixx="0.00063323" ixy="-7.081e-06" ixz="-4.1421e-05" iyy="0.00068776" iyz="-2.0817e-05" izz="0.000313897"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
    </collision>
  </link>
  <link name="l_shoulder_3">
    <inertial>
      <mass value="0.156157"/>
      <origin xyz="0.00559398 9.77357e-05 0.0501346" rpy="0 0 0"/>
      <inertia ixx="4.84118e-05" ixy="-5.662e-08" ixz="-4.3618e-06" iyy="5.79067e-05" iyz="-7.42844e-07" izz="6.7103e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.00745 -4e-05 0.034" rpy="-0.2171113147349053 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.033" length="0.069635"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0.00745 -4e-05 0.034" rpy="-0.2171113147349053 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.033" length="0.069635"/></geometry>
    </collision>
  </link>
  <link name="head">
    <inertial>
      <mass value="1.33687"/>
      <origin xyz="0.0185 -0.1108 0" rpy="0 0 0"/>
      <inertia ixx="0.0030079575" ixy="0" ixz="0" iyy="0.0030079575" iyz="0" izz="0.0030079575"/>
    </inertial>
    <visual>
      <origin xyz="0.01851 -0.1108 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="0.01851 -0.1108 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>
  <link name="r_shoulder_3">
    <inertial>
      <mass value="0.155"/>
      <origin xyz="0.00553932 -2.47652e-05 0.0493895" rpy="0 0 0"/>
      <inertia ixx="3.44122e-05" ixy="3.56977e-07" ixz="-3.95372e-06" iyy="4.33544e-05" iyz="-6.5'28e-06" izz="6.49393e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.00745 4e-05 0.034" rpy="-0.2171113147349053 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.033" length="0.069635"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="0.00745 4e-05 0.034" rpy="-0.2171113147349053 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.033" length="0.069635"/></geometry>
    </collision>
  </link>
  <link name="l_foot">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="-0.041 0 0" rpy="0 0 0"/>
      <inertia ixx="1.708333333e-05" ixy="0" ixz="0" iyy="1.441666667e-05" iyz="0" izz="3.333333333e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.031 0 0.025" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.13 0.06 0.02"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.031 0 0.025" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.13 0.06 0.02"/></geometry>
    </collision>
  </link>
  <link name="r_foot">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="-0.041 0 0" rpy="0 0 0"/>
      <inertia ixx="1.708333333e-05" ixy="0" ixz="0" iyy="1.441666667e-05" iyz="0" izz="3.333333333e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.031 0 0.025" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.13 0.06 0.02"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.031 0 0.025" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.13 0.06 0.02"/></geometry>
    </collision>
  </link>
  <link name="l_upper_arm">
    <inertial>
      <mass value="0.727843"/>
      <origin xyz="-0.000156 -9.87e-05 0.0298" rpy="0 0 0"/>
      <inertia ixx="0.000408" ixy="-1.08e-06" ixz="-2.29e-06" iyy="0.00038" iyz="3.57e-06" izz="0.00026"/>
    </inertial>
    <visual>
      <origin xyz="-5e-05 -4e-05 0.04215" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.031" length="0.0843"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-5e-05 -4e-05 0.04215" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.031" length="0.0843"/></geometry>
    </collision>
  </link>
  <link name="imu_frame">
  </link>
  <link name="r_upper_arm">
    <inertial>
      <mass value="0.729"/>
      <origin xyz="-0.00015906 8.28733e-05 0.0298828" rpy="0 0 0"/>
      <inertia ixx="0.000408" ixy="-1.08e-06" ixz="-2.29e-06" iyy="0.00038" iyz="3.57e-06" izz="0.00026"/>
    </inertial>
    <visual>
      <origin xyz="-5e-05 4e-05 0.04215" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.031" length="0.0843"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-5e-05 4e-05 0.04215" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.031" length="0.0843"/></geometry>
    </collision>
  </link>
  <link name="l_sole">
  </link>
  <link name="r_sole">
  </link>
  <link name="l_arm_ft">
  </link>
  <link name="l_elbow_1">
    <inertial>
      <mass value="0.074"/>
      <origin xyz="-0.0013 0.00371 -0.00105" rpy="0 0 0"/>
      <inertia ixx="2.8389e-05" ixy="-5.15e-07" ixz="-4.08e-07" iyy="9.244e-06" iyz="-3.71e-07" izz="2.9968e-05"/>
    </inertial>
    <visual>
      <origin xyz="-5e-05 -4e-05 2e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.029"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="-5e-05 -4e-05 2e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.029"/></geometry>
    </collision>
  </link>
  <link name="r_arm_ft">
  </link>
  <link name="r_elbow_1">
    <inertial>
      <mass value="0.074"/>
      <origin xyz="0.0013 -0.00371 0.00105" rpy="0 0 0"/>
      <inertia ixx="2.84e-05" ixy="-5.02e-07" ixz="-3.99e-07" iyy="9.24e-06" iyz="-3.71e-07" izz="2.99e-05"/>
    </inertial>
    <visual>
      <origin xyz="5e-05 4e-05 -2e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.029"/></geometry>
      <material name="icub_white"/>
    </visual>
    <collision>
      <origin xyz="5e-05 4e-05 -2e-05" rpy="0 0 0"/>
      <geometry><sphere radius="0.029"/></geometry>
    </collision>
  </link>
  <link name="l_forearm">
    <inertial>
      <mass value="0.525"/>
      <origin xyz="0.000347 0.066 0.00476" rpy="0 0 0"/>
      <inertia ixx="0.000765393" ixy="4.337e-06" ixz="2.39e-07" iyy="0.000164578" iyz="1.9381e-05" izz="0.00069806"/>
    </inertial>
    <visual>
      <origin xyz="4e-05 0.06867 0" rpy="-3.141592653589793 -1.570067994804308 1.5707963267948966"/>
      <geometry><cylinder radius="0.026" length="0.1373"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="4e-05 0.06867 0" rpy="-3.141592653589793 -1.570067994804308 1.5707963267948966"/>
      <geometry><cylinder radius="0.026" length="0.1373"/></geometry>
    </collision>
  </link>
  <link name="r_forearm">
    <inertial>
      <mass value="0.525"/>
      <origin xyz="-0.000347 -0.066 -0.00476" rpy="0 0 0"/>
      <inertia ixx="0.000766" ixy="5.66e-06" ixz="1.4e-06" iyy="0.000164" iyz="1.82e-05" izz="0.000699"/>
    </inertial>
    <visual>
      <origin xyz="-4e-05 -0.06867 0" rpy="0 1.570067994804308 -1.5707963267948966"/>
      <geometry><cylinder radius="0.026" length="0.1373"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="-4e-05 -0.06867 0" rpy="0 1.570067994804308 -1.5707963267948966"/>
      <geometry><cylinder radius="0.026" length="0.1373"/></geometry>
    </collision>
  </link>
  <link name="l_wrist_1">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <link name="r_wrist_1">
    <inertial>
      <mass value="0.001"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <link name="l_hand">
    <inertial>
      <mass value="0.213"/>
      <origin xyz="0.07023 -0.00805 -0.007" rpy="0 0 0"/>
      <inertia ixx="0.000157143" ixy="1.278e-05" ixz="4.823e-06" iyy="0.000247995" iyz="-1.8188e-05" izz="0.000380535"/>
    </inertial>
    <visual>
      <origin xyz="0.04802 -5e-05 4e-05" rpy="-1.5707963267948966 0 1.5707963267948966"/>
      <geometry><box size="0.056 0.024 0.096"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="0.04802 -5e-05 4e-05" rpy="-1.5707963267948966 0 1.5707963267948966"/>
      <geometry><box size="0.056 0.024 0.096"/></geometry>
    </collision>
  </link>
  <link name="r_hand">
    <inertial>
      <mass value="0.213"/>
      <origin xyz="0.07023 -0.00805 0.007" rpy="0 0 0"/>
      <inertia ixx="0.000154" ixy="1.26e-05" ixz="-6.08e-06" iyy="0.00025" iyz="1.76e-05" izz="0.000378"/>
    </inertial>
    <visual>
      <origin xyz="0.04802 -5e-05 -4e-05" rpy="-1.5707963267948966 0 1.5707963267948966"/>
      <geometry><box size="0.056 0.024 0.096"/></geometry>
      <material name="icub_dark"/>
    </visual>
    <collision>
      <origin xyz="0.04802 -5e-05 -4e-05" rpy="-1.5707963267948966 0 1.5707963267948966"/>
      <geometry><box size="0.056 0.024 0.096"/></geometry>
    </collision>
  </link>
  <link name="l_hand_dh_frame">
  </link>
  <link name="r_hand_dh_frame">
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 -0.0681 -0.1199" rpy="0 1.5707963267948966 -3.141592653589793"/>
    <parent link="root_link"/>
    <child link="l_hip_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.767945" upper="2.30383" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 0.0681 -0.1199" rpy="0 1.5707963267948966 0"/>
    <parent link="root_link"/>
    <child link="r_hip_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.767945" upper="2.30383" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 3.141592653589793"/>
    <parent link="root_link"/>
    <child link="torso_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.383972" upper="1.46608" effort="36" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 3.141592653589793"/>
    <parent link="l_hip_1"/>
    <child link="l_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.07694" upper="0.296706" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="r_hip_1"/>
    <child link="r_hip_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2.07694" upper="0.296706" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0.032 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="torso_1"/>
    <child link="torso_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.680678" upper="0.680678" effort="80" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_leg_ft_sensor" type="fixed">
    <origin xyz="0 0 0.0665" rpy="0 0 0"/>
    <parent link="l_hip_2"/>
    <child link="l_hip_3"/>
  </joint>
  <joint name="r_leg_ft_sensor" type="fixed">
    <origin xyz="0 0 0.0665" rpy="0 0 0"/>
    <parent link="r_hip_2"/>
    <child link="r_hip_3"/>
  </joint>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 -0.0055 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="torso_2"/>
    <child link="chest"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.02974" upper="1.02974" effort="80" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.0665" rpy="-1.5707963267948966 0 0"/>
    <parent link="l_hip_3"/>
    <child link="l_upper_leg"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.37881" upper="1.37881" effort="40" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_3"/>
    <child link="l_leg_ft"/>
  </joint>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.0665" rpy="-1.5707963267948966 0 0"/>
    <parent link="r_hip_3"/>
    <child link="r_upper_leg"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.37881" upper="1.37881" effort="40" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_3"/>
    <child link="r_leg_ft"/>
  </joint>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0.00525 0.1433 -0.11026" rpy="1.3089969389957472 0 1.5707963267948966"/>
    <parent link="chest"/>
    <child link="l_shoulder_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.65806" upper="0.0872665" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0.00231 0.1933 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="chest"/>
    <child link="neck_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.698132" upper="0.523599" effort="20" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0.00525 0.1433 0.11026" rpy="-1.3089969389957472 0 1.5707963267948966"/>
    <parent link="chest"/>
    <child link="r_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.65806" upper="0.0872665" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 -0.2236 0" rpy="3.141592653589793 0 1.5707963267948966"/>
    <parent link="l_upper_leg"/>
    <child link="l_lower_leg"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.18166" upper="0.401426" effort="30" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 -0.2236 0" rpy="3.141592653589793 0 1.5707963267948966"/>
    <parent link="r_upper_leg"/>
    <child link="r_lower_leg"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.18166" upper="0.401426" effort="30" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="l_shoulder_1"/>
    <child link="l_shoulder_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.80649" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="neck_roll" type="revolute">
    <origin xyz="0.0095 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="neck_1"/>
    <child link="neck_2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.22173" upper="1.0472" effort="20" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="r_shoulder_1"/>
    <child link="r_shoulder_2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.80649" effort="84" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="-0.213 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="l_lower_leg"/>
    <child link="l_ankle_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.733038" upper="0.366519" effort="24" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="-0.213 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="r_lower_leg"/>
    <child link="r_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.733038" upper="0.366519" effort="24" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 1.3089969389957472"/>
    <parent link="l_shoulder_2"/>
    <child link="l_shoulder_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.645772" upper="1.74533" effort="34" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <parent link="neck_2"/>
    <child link="head"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.959931" upper="0.959931" effort="20" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="3.141592653589793 0 1.3089969389957472"/>
    <parent link="r_shoulder_2"/>
    <child link="r_shoulder_3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.645772" upper="1.74533" effort="34" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_1"/>
    <child link="l_foot"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.418879" upper="0.418879" effort="11" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
    <parent link="r_ankle_1"/>
    <child link="r_foot"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.418879" upper="0.418879" effort="11" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_arm_ft_sensor" type="fixed">
    <origin xyz="0.015 0 0.068" rpy="0 0 0"/>
    <parent link="l_shoulder_3"/>
    <child link="l_upper_arm"/>
  </joint>
  <joint name="imu_frame_fixed_joint" type="fixed">
    <origin xyz="0.0185 -0.1108 0.0066" rpy="1.5707963267948966 0 0"/>
    <parent link="head"/>
    <child link="imu_frame"/>
  </joint>
  <joint name="r_arm_ft_sensor" type="fixed">
    <origin xyz="0.015 0 0.068" rpy="0 0 0"/>
    <parent link="r_shoulder_3"/>
    <child link="r_upper_arm"/>
  </joint>
  <joint name="l_sole_joint" type="fixed">
    <origin xyz="-0.041 0 0" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <joint name="r_sole_joint" type="fixed">
    <origin xyz="-0.041 0 0" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
  <joint name="l_arm_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_arm_ft"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0 0.08428" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_elbow_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0959931" upper="1.85005" effort="20" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_arm_ft_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_arm_ft"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 0 0.08428" rpy="3.141592653589793 0 3.141592653589793"/>
    <parent link="r_upper_arm"/>
    <child link="r_elbow_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0959931" upper="1.85005" effort="20" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_wrist_prosup" type="revolute">
    <origin xyz="-0.015 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="l_elbow_1"/>
    <child link="l_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872665" upper="0.872665" effort="0.45" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_wrist_prosup" type="revolute">
    <origin xyz="0.015 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="r_elbow_1"/>
    <child link="r_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872665" upper="0.872665" effort="0.45" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="0 0.1373 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="l_forearm"/>
    <child link="l_wrist_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.13446" upper="0.174533" effort="0.65" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="0 -0.1373 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="r_forearm"/>
    <child link="r_wrist_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.13446" upper="0.174533" effort="0.65" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_wrist_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_wrist_1"/>
    <child link="l_hand"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.436332" upper="0.436332" effort="0.65" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
    <parent link="r_wrist_1"/>
    <child link="r_hand"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.436332" upper="0.436332" effort="0.65" velocity="100"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <joint name="l_hand_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.0625 0 -0.016" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_hand_dh_frame"/>
  </joint>
  <joint name="r_hand_dh_frame_fixed_joint" type="fixed">
    <origin xyz="0.0625 0 0.016" rpy="0 0 0"/>
    <parent link="r_hand"/>
    <child link="r_hand_dh_frame"/>
  </joint>
  <sensor name="l_arm_ft" type="force_torque">
    <parent joint="l_arm_ft_sensor"/>
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
  </sensor>
  <sensor name="r_arm_ft" type="force_torque">
    <parent joint="r_arm_ft_sensor"/>
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
  </sensor>
  <sensor name="l_leg_ft" type="force_torque">
    <parent joint="l_leg_ft_sensor"/>
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
  </sensor>
  <sensor name="r_leg_ft" type="force_torque">
    <parent joint="r_leg_ft_sensor"/>
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
  </sensor>
</robot>
