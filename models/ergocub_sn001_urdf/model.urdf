<?xml version="1.0"?>
<!--
  Derived by icub-forcesim (models/tools/derive_urdf.py) from icub-tech-iit/ergocub-software urdf/ergoCub/robots/ergoCubSN001/model.urdf, commit 7e8c3d6.
  Licence: BSD 3-Clause (LICENSE in this folder).
  Changes: 114 <gazebo> blocks and 15 non-F/T <sensor> tags removed;
  no mass property needed a repair;
  nothing else. Meshes are referenced, not included.
-->
<robot name="ergoCub">
  <link name="root_link">
    <inertial>
      <mass value="2.823751482824641" />
      <origin xyz="0.0024748962432214403 -1.050794470993344e-4 0.023450368787955644" rpy="0 -0 0" />
      <inertia ixx="0.005630606285299466" ixy="1.4369039688385168e-6" ixz="2.329934099458601e-5" iyy="0.004380033669258687" iyz="1.4098441290533537e-5" izz="0.003616681010808376" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_root_link.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_root_link.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0.02109999999999964 0.050500000000000836 1.942890293094024e-16" rpy="3.958535957527503e-15 3.810968172190701e-15 1.167434911886406e-16" />
    <axis xyz="-5.772831379991284e-17 -1 -1.3843833381666392e-17" />
    <parent link="root_link" />
    <child link="l_hip_1" />
    <limit lower="-0.767944870877505" upper="1.9198621771937625" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hip_1">
    <inertial>
      <mass value="2.231768868859629" />
      <origin xyz="-0.0040154224851623455 0.028247280560774652 -6.811143992383195e-4" rpy="0 -0 0" />
      <inertia ixx="0.002210921814931002" ixy="5.971255499379551e-5" ixz="-1.5432160879022988e-5" iyy="0.002695326128467937" iyz="-5.838535051658118e-6" izz="0.0024610381641843883" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0.021099999999999643 -0.05049999999999917 -2.220446049250313e-16" rpy="3.986223624290839e-15 9.012328668422501e-14 4.978996250550603e-17" />
    <axis xyz="-1.0880513989386065e-16 -1 1.384383338166008e-17" />
    <parent link="root_link" />
    <child link="r_hip_1" />
    <limit lower="-0.767944870877505" upper="1.9198621771937625" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hip_1">
    <inertial>
      <mass value="2.2320852637398954" />
      <origin xyz="-0.004032117730258793 -0.028249385885545365 -6.739019720393702e-4" rpy="0 -0 0" />
      <inertia ixx="0.00221225947743564" ixy="-6.126720536020865e-5" ixz="-1.5035655169601288e-5" iyy="0.002695545891317729" iyz="6.443355522460266e-6" izz="0.0024608876750051726" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="torso_roll" type="revolute">
    <origin xyz="-2.23890229767886e-18 -5.551115123142428e-20 0.060500000000000095" rpy="0 -2.2470258116354473e-44 5.656623812198896e-30" />
    <axis xyz="-1 0 1.4239886692466155e-15" />
    <parent link="root_link" />
    <child link="torso_1" />
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="torso_1">
    <inertial>
      <mass value="2.0645667" />
      <origin xyz="-0.00963997362197503 6.168494736287859e-4 0.08244231288506354" rpy="0 -0 0" />
      <inertia ixx="0.007406085999999999" ixy="0" ixz="0" iyy="0.0059470732999999994" iyz="0" izz="0.0031780111" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_torso_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_torso_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="-7.30886630439206e-17 -4.930380657631324e-32 0.11800000000000001" rpy="3.9719461100401744e-15 2.710505431213761e-20 1.0587911275090697e-22" />
    <axis xyz="1.058791184074231e-22 1 4.336808689942018e-19" />
    <parent link="torso_1" />
    <child link="torso_2" />
    <limit lower="-0.3490658503988659" upper="1.1344640137963142" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="torso_2">
    <inertial>
      <mass value="0.7051627057068411" />
      <origin xyz="0.0015724674776760373 0.0036223466761378907 0.026019504666210766" rpy="0 -0 0" />
      <inertia ixx="0.0012590296877101025" ixy="4.1986239270733835e-6" ixz="-5.398163583772818e-6" iyy="6.675525890436374e-4" iyz="7.014302140884287e-5" izz="0.001145822810927014" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_torso_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_torso_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="7.32502235717738e-17 2.561326957877574e-16 0.0644699999999999" rpy="-3.971868545919581e-15 -4.385099568445115e-23 -3.1763738272196853e-22" />
    <axis xyz="2.084864385226231e-15 -2.114127025714114e-15 -1" />
    <parent link="torso_2" />
    <child link="chest" />
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="chest">
    <inertial>
      <mass value="8.065471632648594" />
      <origin xyz="-0.010721051678060345 -3.482064053382885e-4 0.07611063517438793" rpy="0 -0 0" />
      <inertia ixx="0.048454754024617776" ixy="1.7611941682820642e-4" ixz="-3.124089280569708e-4" iyy="0.044938830524554475" iyz="-1.2962048932614557e-4" izz="0.030687687298016447" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_chest.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_chest.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0.004861512347971912 4.1253975310307907e-16 0.22529999999999994" rpy="-1.541978321110266e-15 -2.0480667158215426e-15 -1.389802281096855e-15" />
    <axis xyz="2.6472211157644926e-18 -1 -7.807858529815144e-16" />
    <parent link="chest" />
    <child link="neck_2" />
    <limit lower="-0.7853981633974483" upper="0.3839724354387525" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="neck_2">
    <inertial>
      <mass value="0.12100314943032965" />
      <origin xyz="-0.006305773955890982 3.0141314376407138e-5 0.006373188453183354" rpy="0 -0 0" />
      <inertia ixx="4.5383766592166864e-5" ixy="-9.375752008423039e-8" ixz="8.622664755132213e-6" iyy="3.848306673536227e-5" iyz="4.870043501244136e-8" izz="3.7535538604448367e-5" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head_neck_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head_neck_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="-0.013518676842610159 0.06704761117227499 0.12351981080941767" rpy="0.2536123238732541 -0.05203160550449479 -0.27527873241387235" />
    <axis xyz="-3.452099717193846e-16 1.0000000000000002 3.0531133177191805e-16" />
    <parent link="chest" />
    <child link="l_shoulder_1" />
    <limit lower="-2.9670597283903604" upper="0.6108652381980153" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_shoulder_1">
    <inertial>
      <mass value="0.7913756606310043" />
      <origin xyz="1.4824275422014796e-4 0.06782971819041986 5.036196460999898e-4" rpy="0 -0 0" />
      <inertia ixx="0.0012090260632276477" ixy="3.837452877706498e-6" ixz="3.4979966648173376e-7" iyy="3.2970130687487713e-4" iyz="1.0257960656819495e-5" izz="0.0011953232413247816" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="-0.013518676842610352 -0.06704761117227452 0.12351981080941783" rpy="-0.25361232387326116 -0.05203160550449495 0.2752787324138702" />
    <axis xyz="-2.445960101127298e-16 1 3.552713678800501e-15" />
    <parent link="chest" />
    <child link="r_shoulder_1" />
    <limit lower="-2.9670597283903604" upper="0.6108652381980153" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_shoulder_1">
    <inertial>
      <mass value="0.7922822880502421" />
      <origin xyz="1.7243569867328445e-4 -0.06784040318161474 4.7600094527533443e-4" rpy="0 -0 0" />
      <inertia ixx="0.0012096539626434014" ixy="-3.680808987116546e-6" ixz="8.229428308001538e-7" iyy="3.3067105254799123e-4" iyz="-1.0172274013350282e-5" izz="0.0011958286331174221" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0.007499999999999977 -0.09330000000000004 -3.885780586188048e-16" rpy="-9.325873406851307e-15 9.520162436160717e-15 -4.718447854656912e-15" />
    <axis xyz="-1.0000000000000007 8.760353553682006e-16 -4.510281037539194e-16" />
    <parent link="r_shoulder_1" />
    <child link="r_shoulder_2" />
    <limit lower="-0.2617993877991494" upper="2.6179938779914944" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_shoulder_2">
    <inertial>
      <mass value="0.4392272062642899" />
      <origin xyz="0.005113618901434032 -2.13348557806331e-4 -0.020425805469504787" rpy="0 -0 0" />
      <inertia ixx="2.9042245268154257e-4" ixy="-9.557527654531481e-7" ixz="-9.749291990105912e-5" iyy="4.271705089556584e-4" iyz="-1.2227717602335833e-6" izz="2.6647274612786855e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_arm_ft_sensor" type="fixed">
    <origin xyz="-0.006850000000000004 -5.551115123125783e-17 -0.054300000000000015" rpy="-2.220446049250312e-16 -2.3592239273284576e-16 1.6098233857064762e-15" />
    <parent link="r_shoulder_2" />
    <child link="r_shoulder_3" />
  </joint>
  <link name="r_shoulder_3">
    <inertial>
      <mass value="0.271466272759966" />
      <origin xyz="-8.31167799586717e-5 -3.0654831449927755e-5 -0.007966545320293866" rpy="0 -0 0" />
      <inertia ixx="7.620284216410257e-5" ixy="-3.654997747197785e-7" ixz="-3.6240077897294374e-8" iyy="7.648716704064904e-5" iyz="-6.051355657868799e-8" izz="1.2740184766279634e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_shoulder_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="-7.979727989493313e-17 5.551115123125783e-17 -0.02249999999999998" rpy="-5.55111512312578e-17 -3.0531133177191805e-16 7.660538869913577e-15" />
    <axis xyz="2.567390744445681e-16 2.775557561562927e-17 1.0000000000000004" />
    <parent link="r_shoulder_3" />
    <child link="r_upper_arm" />
    <limit lower="-0.9075712110370514" upper="1.4311699866353502" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <mass value="1.7722348545631907" />
      <origin xyz="1.4699786491786937e-4 -0.0023354938418406186 -0.05011711267210951" rpy="0 -0 0" />
      <inertia ixx="0.0034219198528275844" ixy="3.081029189714289e-5" ixz="2.5743017599563002e-5" iyy="0.003510878854314856" iyz="-1.0938393403810045e-4" izz="0.0015765483711818404" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_upperarm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_upperarm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0.01000000000000002 0.0015000000000005287 -0.12369999999999992" rpy="-4.1633363423443286e-16 -5.842548667089886e-15 -8.326672684688652e-15" />
    <axis xyz="3.001071613439684e-16 -1.0000000000000027 1.2712053631958044e-14" />
    <parent link="r_upper_arm" />
    <child link="r_forearm" />
    <limit lower="-0.08726646259971647" upper="2.0943951023931953" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_forearm">
    <inertial>
      <mass value="1.4760712424977045" />
      <origin xyz="-0.01830687629472739 -0.002214887320910963 -0.08814943647449926" rpy="0 -0 0" />
      <inertia ixx="0.004018141035792247" ixy="-1.0169837170335636e-6" ixz="-6.092751707960711e-5" iyy="0.004094401103638503" iyz="2.3622606931134418e-5" izz="0.00151761593950533" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_forearm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_forearm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="-0.014999999999999767 -0.0019999999999965323 -0.1943500000000011" rpy="-2.081668171172164e-15 -1.1587952819525071e-14 -2.997602166487915e-15" />
    <axis xyz="5.5788706987414416e-15 -1.2628786905111175e-14 1.000000000000002" />
    <parent link="r_forearm" />
    <child link="r_wrist_1" />
    <limit lower="-1.6057029118347832" upper="1.6057029118347832" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_wrist_1">
    <inertial>
      <mass value="0.12269276206782376" />
      <origin xyz="-1.4544607175177166e-4 1.559247070407055e-4 0.022377800821402394" rpy="0 -0 0" />
      <inertia ixx="4.9948289621641885e-5" ixy="-2.784766720355678e-7" ixz="6.019515820494411e-7" iyy="4.9363344899850536e-5" iyz="-7.101822163237812e-7" izz="5.04085543186966e-5" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_wrist_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_wrist_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_wrist_roll" type="revolute">
    <origin xyz="1.4224732503009818e-16 2.498001805406602e-16 1.3877787807814457e-16" rpy="3.8857805861880484e-16 5.551115123125783e-17 -1.6653345369377353e-16" />
    <axis xyz="0.9999999999999997 -2.480654570646835e-16 -1.873501354054953e-16" />
    <parent link="r_wrist_1" />
    <child link="r_wrist_2" />
    <limit lower="-0.3490658503988659" upper="0.5235987755982988" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_wrist_2">
    <inertial>
      <mass value="0.021188357245777188" />
      <origin xyz="5.05499045400093e-11 7.897372606293362e-4 -0.004696960055006527" rpy="0 -0 0" />
      <inertia ixx="1.5886797233767314e-6" ixy="3.7411538116720276e-13" ixz="-1.6476959268145782e-14" iyy="1.6075566141746972e-6" iyz="7.534291394795915e-8" izz="2.5064167139343093e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_wrist_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_wrist_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="-4.85722573273506e-17 0 2.7755575615628914e-17" rpy="2.2204460492503136e-16 -5.551115123125783e-17 -3.88578058618805e-16" />
    <axis xyz="4.128641872824801e-16 -0.9999999999999998 -8.049116928532385e-16" />
    <parent link="r_wrist_2" />
    <child link="r_hand_palm" />
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_palm">
    <inertial>
      <mass value="0.2020068404688116" />
      <origin xyz="-0.003982157972782507 -0.0021135289059891482 -0.05842371394186491" rpy="0 -0 0" />
      <inertia ixx="1.4279727238409082e-4" ixy="4.3471459905317745e-6" ixz="-1.2099467097336674e-5" iyy="2.1040345151106222e-4" iyz="4.7767131643957866e-6" izz="1.0688011837800253e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_palm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_palm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_index_add" type="revolute">
    <origin xyz="0.022499999999999992 0.0015000000000002234 -0.06859999999999983" rpy="-1.6833790438334957e-15 0.29670597283904 3.141592653589792" />
    <axis xyz="-5.389323627044831e-16 -0.9999999999999999 1.6046911875538946e-15" />
    <parent link="r_hand_palm" />
    <child link="r_hand_index_1" />
    <limit lower="0" upper="0.2617993877991494" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_index_1">
    <inertial>
      <mass value="0.019232477290189804" />
      <origin xyz="-0.008420124408709713 0.003850331678233287 -0.01714942611279774" rpy="0 -0 0" />
      <inertia ixx="2.6266478205033898e-6" ixy="1.0045828131985182e-7" ixz="-4.4428748588513116e-7" iyy="2.811973348231671e-6" iyz="-3.9646985411500977e-8" izz="1.21028376665746e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_middle_prox" type="revolute">
    <origin xyz="0.009599999988882939 0.00150000000000039 -0.1030000000010361" rpy="-1.8596235662471376e-15 -1.0793124727292991e-10 3.1415926535897927" />
    <axis xyz="-0.9999999999999996 -4.562322741819007e-15 1.079337105802658e-10" />
    <parent link="r_hand_palm" />
    <child link="r_hand_middle_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_middle_1">
    <inertial>
      <mass value="0.007486365997467528" />
      <origin xyz="5.610258533731913e-5 0.0011131046827904112 -0.01742880983276912" rpy="0 -0 0" />
      <inertia ixx="1.5923690026243956e-6" ixy="-7.6859949856616e-10" ixz="-9.576514629966624e-9" iyy="1.5225016121802755e-6" iyz="1.1152097367596593e-7" izz="3.177134212214704e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_middle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_middle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_pinkie_prox" type="revolute">
    <origin xyz="-0.035982680943166166 0.002377759579109573 -0.09206828131946371" rpy="4.1095343980510334e-4 -0.08726646259972864 3.1154127148098776" />
    <axis xyz="-0.9999999999999998 4.364801434782878e-15 0" />
    <parent link="r_hand_palm" />
    <child link="r_hand_pinkie_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_pinkie_1">
    <inertial>
      <mass value="0.006357585733638135" />
      <origin xyz="3.616260147435227e-5 0.0012147050941129778 -0.015053109692718447" rpy="0 -0 0" />
      <inertia ixx="1.1594224636752146e-6" ixy="1.9700677724003336e-10" ixz="-5.145341462812334e-9" iyy="1.1056270005627898e-6" iyz="9.04498861481507e-8" izz="2.7294425194037764e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_pinkie_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_pinkie_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_ring_prox" type="revolute">
    <origin xyz="-0.015417755568684424 0.001849813728471178 -0.09788067183717986" rpy="2.019965811910767e-14 -0.08726646270762471 3.11541271480963" />
    <axis xyz="-0.9999999999999997 -2.498435601042699e-13 1.0789123761067998e-10" />
    <parent link="r_hand_palm" />
    <child link="r_hand_ring_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_ring_1">
    <inertial>
      <mass value="0.007486365997467528" />
      <origin xyz="5.6102585337293107e-5 0.0011131045999587252 -0.017428809839565573" rpy="0 -0 0" />
      <inertia ixx="1.5923690066834338e-6" ixy="-7.685995334343241e-10" ixz="-9.576514632814455e-9" iyy="1.5225016134675864e-6" iyz="1.115209689762951e-7" izz="3.177134239925537e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_ring_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_ring_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_thumb_add" type="revolute">
    <origin xyz="0.023374863252664337 0.003000000000000058 -0.03452383847607743" rpy="1.566711369727914e-15 -0.226892802651332 -5.127419028200447e-16" />
    <axis xyz="-1.0793213545134961e-10 2.4089270891491094e-15 0.9999999999999998" />
    <parent link="r_hand_palm" />
    <child link="r_hand_thumb_1" />
    <limit lower="0" upper="1.7453292519943295" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_thumb_1">
    <inertial>
      <mass value="0.02894174189037044" />
      <origin xyz="0.0183756324403817 -4.55521018183358e-5 0.002126473485347669" rpy="0 -0 0" />
      <inertia ixx="2.6227221096875315e-6" ixy="-2.6657118889494294e-7" ixz="3.408188388661989e-7" iyy="7.222316801810369e-6" iyz="1.3067300647554165e-7" izz="5.813428900568859e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_thumb_prox" type="revolute">
    <origin xyz="0.03807465450414745 0.0034691095803254524 -0.00360174479782005" rpy="1.4305744122463542 0.1970305979429557 -1.4222071875138238" />
    <axis xyz="-1.0000000000000009 1.872826893567492e-11 -1.8454855699179262e-11" />
    <parent link="r_hand_thumb_1" />
    <child link="r_hand_thumb_2" />
    <limit lower="0.06335545184739416" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_thumb_2">
    <inertial>
      <mass value="0.00744305878263309" />
      <origin xyz="1.1691406974989604e-5 3.0451621296398446e-4 -0.014894613060785539" rpy="0 -0 0" />
      <inertia ixx="1.2541777770457586e-6" ixy="-1.147684944938736e-9" ixz="-7.057822900434985e-9" iyy="1.1945154819499776e-6" iyz="4.890749006588431e-8" izz="2.963919910151554e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_thumb_dist" type="revolute">
    <origin xyz="1.3877787807814457e-16 -0.003710625528295569 -0.03483505788984404" rpy="-0.06328877395262145 1.9984014443252818e-15 1.3940237852949593e-14" />
    <axis xyz="-1.000000000000002 -2.971595758838737e-14 1.4943549901063601e-15" />
    <parent link="r_hand_thumb_2" />
    <child link="r_hand_thumb_3" />
    <limit lower="0" upper="1.7763961126798287" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_thumb_3">
    <inertial>
      <mass value="0.008481423658381124" />
      <origin xyz="-2.8601851543103015e-5 0.002737889256839321 -0.016935937291633126" rpy="0 -0 0" />
      <inertia ixx="1.7190835267011154e-6" ixy="-7.377621069013283e-10" ixz="3.836261023734183e-9" iyy="1.7235567982762696e-6" iyz="-8.546900549569228e-8" izz="3.326648918925078e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_thumb_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_ring_dist" type="revolute">
    <origin xyz="-1.498102770308707e-11 -0.0015000000002765024 -0.040000000000737446" rpy="-5.828670879282074e-16 1.0789557441936992e-10 2.461919557106285e-13" />
    <axis xyz="-0.9999999999999999 2.4672971998818127e-13 -1.0789569585001324e-10" />
    <parent link="r_hand_ring_1" />
    <child link="r_hand_ring_2" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_ring_2">
    <inertial>
      <mass value="0.007251413355667432" />
      <origin xyz="4.43251343077225e-5 0.00275470906266162 -0.018890876418029168" rpy="0 -0 0" />
      <inertia ixx="1.9331833105730582e-6" ixy="-7.989212176587309e-11" ixz="-7.904608363472145e-9" iyy="1.9365695874997407e-6" iyz="-7.314014027601115e-8" izz="3.168091312615482e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_ring_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_ring_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_pinkie_dist" type="revolute">
    <origin xyz="4.5102810375396984e-17 -0.001514193309379297 -0.03499938883211873" rpy="-0.0012956915198213642 -1.8735013540549517e-16 -2.775557561562892e-16" />
    <axis xyz="-0.9999999999999999 9.036247971209683e-16 -2.4586692098222613e-15" />
    <parent link="r_hand_pinkie_1" />
    <child link="r_hand_pinkie_2" />
    <limit lower="0.04852015320544236" upper="1.7763961126798287" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_pinkie_2">
    <inertial>
      <mass value="0.007240237490764073" />
      <origin xyz="2.1391072559044655e-5 0.0027712863562942003 -0.018930305880602127" rpy="0 -0 0" />
      <inertia ixx="1.925475606102824e-6" ixy="-4.3197295418411515e-10" ixz="-3.753180689187112e-9" iyy="1.929147380651044e-6" iyz="-7.607784499660943e-8" izz="3.1621036318191297e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_pinkie_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_pinkie_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_middle_dist" type="revolute">
    <origin xyz="-1.5434174771566944e-11 -0.0014999999999999736 -0.0399999999989637" rpy="-7.535550930470877e-8 1.0793281546295219e-10 0" />
    <axis xyz="-0.9999999999999998 -2.0695253452753748e-15 -1.0792969296086812e-10" />
    <parent link="r_hand_middle_1" />
    <child link="r_hand_middle_2" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_middle_2">
    <inertial>
      <mass value="0.007251413355667432" />
      <origin xyz="4.432513430769475e-5 0.0027547091926723166 -0.018890876399070666" rpy="0 -0 0" />
      <inertia ixx="1.933183310574237e-6" ixy="-7.989206743982703e-11" ixz="-7.904608363479557e-9" iyy="1.9365732602456635e-6" iyz="-7.313677768867388e-8" izz="3.168054585139121e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_middle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_middle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_index_prox" type="revolute">
    <origin xyz="-0.009192533317427393 5.551115123125783e-17 -0.030713451316238316" rpy="-3.0531133177191805e-16 -2.0816681711721685e-17 0" />
    <axis xyz="-0.9999999999999993 3.434752482434078e-15 -1.672273430841644e-15" />
    <parent link="r_hand_index_1" />
    <child link="r_hand_index_2" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_index_2">
    <inertial>
      <mass value="0.007486365997467528" />
      <origin xyz="5.610258533736423e-5 0.0011131050125119946 -0.01742880980571504" rpy="0 -0 0" />
      <inertia ixx="1.5923689864672536e-6" ixy="-7.685993601390065e-10" ixz="-9.576514618642257e-9" iyy="1.5225016070540494e-6" iyz="1.1152099238402203e-7" izz="3.1771341019039245e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="r_index_dist" type="revolute">
    <origin xyz="4.163336342344337e-17 -0.0014999999999998903 -0.040000000000000036" rpy="1.942890293094024e-16 3.469446951953614e-17 1.665334536937736e-16" />
    <axis xyz="-0.9999999999999993 -2.0122792321330975e-16 -4.510281037539697e-16" />
    <parent link="r_hand_index_2" />
    <child link="r_hand_index_3" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hand_index_3">
    <inertial>
      <mass value="0.007251413355667432" />
      <origin xyz="4.432513430773638e-5 0.0027547026217409343 -0.01889087735725714" rpy="0 -0 0" />
      <inertia ixx="1.9331833106031376e-6" ixy="-7.989481683614064e-11" ixz="-7.904608320181986e-9" iyy="1.9365664798884807e-6" iyz="-7.313734234921826e-8" izz="3.168122388413564e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hand_index_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0.005000000000000011 0.09329999999999987 -3.0531133177191805e-16" rpy="2.6895152771544417e-14 1.790234627208065e-15 -2.3314683517128287e-15" />
    <axis xyz="1 4.891920202255013e-16 3.3029134982598896e-15" />
    <parent link="l_shoulder_1" />
    <child link="l_shoulder_2" />
    <limit lower="-0.2617993877991494" upper="2.6179938779914944" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_shoulder_2">
    <inertial>
      <mass value="0.44093319265387243" />
      <origin xyz="0.007519395712385758 1.8727197477702573e-4 -0.020486062588588566" rpy="0 -0 0" />
      <inertia ixx="2.9145977319834226e-4" ixy="1.1454484909976663e-6" ixz="-9.910474228153797e-5" iyy="4.316468020210048e-4" iyz="1.4378502430788573e-6" izz="2.711572335339609e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_arm_ft_sensor" type="fixed">
    <origin xyz="-0.004349999999999986 -2.7755575615628914e-17 -0.05430000000000004" rpy="2.2204460492503136e-16 6.938893903907228e-18 1.4988010832439621e-15" />
    <parent link="l_shoulder_2" />
    <child link="l_shoulder_3" />
  </joint>
  <link name="l_shoulder_3">
    <inertial>
      <mass value="0.271466272759966" />
      <origin xyz="8.311677995862313e-5 3.065483169523153e-5 -0.007966545320293866" rpy="0 -0 0" />
      <inertia ixx="7.620284216408771e-5" ixy="-3.6549977471418807e-7" ixz="3.624007789477276e-8" iyy="7.648716704064355e-5" iyz="6.05135559486276e-8" izz="1.2740184766278623e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_shoulder_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="4.163336342344337e-17 -5.551115123125783e-17 -0.022499999999999937" rpy="-3.3029134982598486e-15 -3.002459392220658e-14 6.383782391594671e-15" />
    <axis xyz="-3.0080105073437835e-14 3.191891195797326e-15 -0.9999999999999977" />
    <parent link="l_shoulder_3" />
    <child link="l_upper_arm" />
    <limit lower="-0.9075712110370514" upper="1.4311699866353502" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <mass value="1.7708527474969076" />
      <origin xyz="1.3049265136780286e-4 0.0022530185376357925 -0.050065038959805325" rpy="0 -0 0" />
      <inertia ixx="0.003417154867942194" ixy="-2.952452997527239e-5" ixz="2.6752323704214618e-5" iyy="0.0035109035513553296" iyz="1.0388063737032838e-4" izz="0.0015716101936389657" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_upperarm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_upperarm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0.009999999999996342 -0.0014999999999996405 -0.12369999999999956" rpy="-3.1641356201817088e-15 -3.134298376394895e-14 -7.827072323607395e-15" />
    <axis xyz="-4.215378046622413e-16 -0.9999999999999953 6.5780714209038095e-15" />
    <parent link="l_upper_arm" />
    <child link="l_forearm" />
    <limit lower="-0.08726646259971647" upper="2.0943951023931953" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_forearm">
    <inertial>
      <mass value="1.4604487031386884" />
      <origin xyz="-0.018553263328673478 0.0023119252259846124 -0.08919372240797706" rpy="0 -0 0" />
      <inertia ixx="0.003893738896214435" ixy="-3.4642535094897738e-6" ixz="-4.190258302572787e-5" iyy="0.003967428265005762" iyz="-1.2157659778638894e-5" izz="0.0015062007003231051" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_forearm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_forearm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <origin xyz="-0.014999999999992455 0.0020000000000007234 -0.1943500000000013" rpy="-2.775557561562897e-16 -7.741723928589295e-14 -5.551115123125795e-17" />
    <axis xyz="-3.1023794644369224e-14 2.9420910152566676e-15 -0.9999999999999981" />
    <parent link="l_forearm" />
    <child link="l_wrist_1" />
    <limit lower="-1.6057029118347832" upper="1.6057029118347832" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_wrist_1">
    <inertial>
      <mass value="0.1226928" />
      <origin xyz="1.4545073498396788e-4 -1.5595311920038601e-4 0.022377795694245" rpy="0 -0 0" />
      <inertia ixx="4.99469100996649e-5" ixy="-2.787171151199186e-7" ixz="-6.017806812164961e-7" iyy="4.93613984105829e-5" iyz="7.090130898393705e-7" izz="5.040833558305853e-5" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_wrist_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_wrist_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_wrist_roll" type="revolute">
    <origin xyz="2.7755575615628914e-17 1.942890293094024e-16 2.7755575615628914e-17" rpy="3.885780586188047e-16 9.71445146547012e-17 -4.440892098500624e-16" />
    <axis xyz="-1.0000000000000004 4.909267437014364e-16 -2.0122792321330943e-16" />
    <parent link="l_wrist_1" />
    <child link="l_wrist_2" />
    <limit lower="-0.3490658503988659" upper="0.5235987755982988" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_wrist_2">
    <inertial>
      <mass value="0.02118836" />
      <origin xyz="-7.4183919215875535e-9 -7.897157534373368e-4 -0.0046969679508168105" rpy="0 -0 0" />
      <inertia ixx="1.588238425453937e-6" ixy="-2.165272906156668e-11" ixz="7.915941092897307e-11" iyy="1.6073132474088142e-6" iyz="-7.554073452985005e-8" izz="2.5064973929673043e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_wrist_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_wrist_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="-1.214306433183765e-16 -1.6653345369377348e-16 0" rpy="-4.163336342344336e-16 1.0798191507621624e-10 3.330669073875468e-16" />
    <axis xyz="-2.4459601009774425e-16 -1.0000000000000002 -1.3600232051562635e-15" />
    <parent link="l_wrist_2" />
    <child link="l_hand_palm" />
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_palm">
    <inertial>
      <mass value="0.20364988213680776" />
      <origin xyz="-0.003950502224178115 0.0019881930945492288 -0.058015852438740544" rpy="0 -0 0" />
      <inertia ixx="1.461813098502197e-4" ixy="-3.793772344466637e-6" ixz="-1.1466988740793722e-5" iyy="2.145411925003367e-4" iyz="-3.736671542252551e-6" izz="1.0648405292544985e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_palm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_palm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_index_add" type="revolute">
    <origin xyz="0.022500000000000023 -0.0015000000000006952 -0.0685999999999996" rpy="-8.416895217637947e-16 -0.29670597224465534 5.804755322508926e-17" />
    <axis xyz="1.1895336853461886e-15 0.9999999999999999 -1.9812040713213337e-15" />
    <parent link="l_hand_palm" />
    <child link="l_hand_index_1" />
    <limit lower="0" upper="0.2617993877991494" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_index_1">
    <inertial>
      <mass value="0.01923264" />
      <origin xyz="0.008430306749277854 0.0038510231844406384 -0.017148502808541133" rpy="0 -0 0" />
      <inertia ixx="2.6252721263619075e-6" ixy="-9.94793061395749e-8" ixz="4.4747998977494927e-7" iyy="2.8117732161881507e-6" iyz="-3.9466206080886376e-8" izz="1.2100925115556048e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_middle_prox" type="revolute">
    <origin xyz="0.00960000000000016 -0.0015000000000005842 -0.10299999999999959" rpy="5.479728916549446e-4 1.4363510381087963e-15 -8.32667268468867e-16" />
    <axis xyz="-1.0000000000000004 1.6098145522958664e-16 4.176883423103147e-15" />
    <parent link="l_hand_palm" />
    <child link="l_hand_middle_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_middle_1">
    <inertial>
      <mass value="0.007486366" />
      <origin xyz="5.609414423399586e-5 0.0010938363913530202 -0.0174225309754375" rpy="0 -0 0" />
      <inertia ixx="1.5929480475374711e-6" ixy="-9.219821293951626e-10" ixz="-9.505332652309699e-9" iyy="1.5230397093076881e-6" iyz="1.1029328740444945e-7" izz="3.1819719384777893e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_middle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_middle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_pinkie_prox" type="revolute">
    <origin xyz="-0.035982322249527285 -0.0023883158589564635 -0.09206560929209856" rpy="-1.9934591492976922e-5 0.08728175651239228 0.02618761244812705" />
    <axis xyz="-0.9999999998538295 7.644772463726695e-6 -1.529375771042174e-5" />
    <parent link="l_hand_palm" />
    <child link="l_hand_pinkie_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_pinkie_1">
    <inertial>
      <mass value="0.006357586" />
      <origin xyz="3.6554577562467744e-5 0.0012135491682558897 -0.015052861815374408" rpy="0 -0 0" />
      <inertia ixx="1.1595706744459758e-6" ixy="1.817145860874702e-10" ixz="-5.131228041325918e-9" iyy="1.1053210733791516e-6" iyz="9.124017197402374e-8" izz="2.734185829473546e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_pinkie_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_pinkie_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_ring_prox" type="revolute">
    <origin xyz="-0.015417755558120038 -0.0018498137284707894 -0.09788067183884419" rpy="-4.001819369804634e-5 0.08726646259973214 0.026179938779914452" />
    <axis xyz="-1.0000000000000002 4.364549018964596e-17 3.6637359812630166e-15" />
    <parent link="l_hand_palm" />
    <child link="l_hand_ring_1" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_ring_1">
    <inertial>
      <mass value="0.007486366" />
      <origin xyz="5.610953414397422e-5 0.001113903955753115 -0.017428756834488968" rpy="0 -0 0" />
      <inertia ixx="1.5926175322430852e-6" ixy="-7.593027571592815e-10" ixz="-9.630025713700034e-9" iyy="1.522746441882303e-6" iyz="1.1162272723786417e-7" izz="3.177930886696654e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_ring_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_ring_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_thumb_add" type="revolute">
    <origin xyz="0.02337486325639077 -0.0030000000000002525 -0.03452383847355461" rpy="-0.04044970061859103 0.22331918636553513 2.9608435412698353" />
    <axis xyz="9.71445146547012e-16 1.0269562977782698e-15 -1.0000000000000002" />
    <parent link="l_hand_palm" />
    <child link="l_hand_thumb_1" />
    <limit lower="0" upper="1.7453292519943295" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_thumb_1">
    <inertial>
      <mass value="0.029029542280278556" />
      <origin xyz="-0.018039176431428286 -0.0028662725726853466 0.0021177719486905056" rpy="0 -0 0" />
      <inertia ixx="2.7178312304541084e-6" ixy="-3.676108153783739e-7" ixz="-2.7762391665657096e-7" iyy="7.273678916289491e-6" iyz="1.0493561895389714e-7" izz="5.835849245332402e-6" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_thumb_prox" type="revolute">
    <origin xyz="-0.03809319745486384 -0.00325919385934903 -0.003601744797988693" rpy="1.430574412281424 -0.1970305979835069 1.598420226952676" />
    <axis xyz="-0.9999999999999997 -3.108124868589357e-12 1.9784020602320318e-10" />
    <parent link="l_hand_thumb_1" />
    <child link="l_hand_thumb_2" />
    <limit lower="0.06335545184739416" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_thumb_2">
    <inertial>
      <mass value="0.00744305878263309" />
      <origin xyz="1.1691393252494242e-5 3.0451625727886955e-4 -0.014894613059881514" rpy="0 -0 0" />
      <inertia ixx="1.2541777770432416e-6" ixy="-1.1476849159108375e-9" ixz="-7.0578230748606685e-9" iyy="1.1945154816561718e-6" iyz="4.8907492724357073e-8" izz="2.9639199131202374e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_thumb_dist" type="revolute">
    <origin xyz="0 -0.0037106254246525028 -0.03483505790088365" rpy="-0.06328877097738353 7.771561172376096e-16 3.094746681142625e-15" />
    <axis xyz="-0.9999999999999996 4.264304541333322e-12 1.800053762580437e-10" />
    <parent link="l_hand_thumb_2" />
    <child link="l_hand_thumb_3" />
    <limit lower="0" upper="1.7763961126798287" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_thumb_3">
    <inertial>
      <mass value="0.00839103052424309" />
      <origin xyz="-2.8909987974501394e-5 0.0027777675147018788 -0.016956792352400222" rpy="0 -0 0" />
      <inertia ixx="1.71715520426587e-6" ixy="-7.47434022831971e-10" ixz="3.84131989369952e-9" iyy="1.7231655332127887e-6" iyz="-8.612379108859374e-8" izz="3.3107892469762807e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_thumb_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_ring_dist" type="revolute">
    <origin xyz="1.4987329953475292e-11 -0.0015000000002768354 -0.04000000000073728" rpy="-1.2044308636062927e-4 -1.0794291155358238e-10 -2.509104035652854e-13" />
    <axis xyz="-1 -2.617159685310911e-13 1.0794249544288393e-10" />
    <parent link="l_hand_ring_1" />
    <child link="l_hand_ring_2" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_ring_2">
    <inertial>
      <mass value="0.007251413" />
      <origin xyz="4.433654030530642e-5 0.0027546754597598533 -0.01889085949732494" rpy="0 -0 0" />
      <inertia ixx="1.9331168483007796e-6" ixy="-8.964055458821853e-11" ixz="-7.917778264767445e-9" iyy="1.9366717747954655e-6" iyz="-7.299706676136226e-8" izz="3.1694089240456203e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_ring_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_ring_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_pinkie_dist" type="revolute">
    <origin xyz="1.4015903021524778e-11 -0.0014999999962120036 -0.03500000000709719" rpy="-4.438681233740257e-5 -1.0794289073690067e-10 -2.489120021209601e-13" />
    <axis xyz="-0.9999999998538309 7.645451042193251e-6 -1.5293310428212298e-5" />
    <parent link="l_hand_pinkie_1" />
    <child link="l_hand_pinkie_2" />
    <limit lower="0.04852015320544236" upper="1.7763961126798287" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_pinkie_2">
    <inertial>
      <mass value="0.007240237" />
      <origin xyz="2.2378292628411067e-5 0.0027712834790767915 -0.018930353878106154" rpy="0 -0 0" />
      <inertia ixx="1.9251949577353665e-6" ixy="-4.6071411032444134e-10" ixz="-3.7359984605543596e-9" iyy="1.9290048779043837e-6" iyz="-7.606337504739766e-8" izz="3.162424517550918e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_pinkie_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_pinkie_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_middle_dist" type="revolute">
    <origin xyz="1.5440777129116512e-11 -0.001499999999999363 -0.03999999999896309" rpy="0.017535706363213464 -1.0797945176888035e-10 5.917488721252084e-14" />
    <axis xyz="-1 1.952334931070572e-12 1.0795870667149422e-10" />
    <parent link="l_hand_middle_1" />
    <child link="l_hand_middle_2" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_middle_2">
    <inertial>
      <mass value="0.007251413" />
      <origin xyz="4.4316320155644157e-5 0.0027547229469275236 -0.018890877319942878" rpy="0 -0 0" />
      <inertia ixx="1.933060230194342e-6" ixy="-1.5243567957691928e-10" ixz="-7.8198851655833e-9" iyy="1.9366210236852174e-6" iyz="-7.316224558810137e-8" izz="3.1681825706684464e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_middle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_middle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_index_prox" type="revolute">
    <origin xyz="0.00919253334679343 0 -0.030713451309624218" rpy="-3.0531133177191815e-16 -7.023611484080483e-10 -7.771561172376096e-16" />
    <axis xyz="-1 8.326672684688522e-17 7.023654435833748e-10" />
    <parent link="l_hand_index_1" />
    <child link="l_hand_index_2" />
    <limit lower="0.10035643198967395" upper="1.710422666954443" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_index_2">
    <inertial>
      <mass value="0.007486366" />
      <origin xyz="5.6100110941745274e-5 0.001113133191428639 -0.01742880406449937" rpy="0 -0 0" />
      <inertia ixx="1.5919421212473372e-6" ixy="-8.197016561018782e-10" ixz="-9.495218356033137e-9" iyy="1.5224880972680802e-6" iyz="1.1144592625272454e-7" izz="3.1764737598732553e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="l_index_dist" type="revolute">
    <origin xyz="-1.3877787807814457e-17 -0.001500000000000029 -0.03999999999999987" rpy="-7.482326172536535e-8 1.8041124150158794e-16 -6.106226635438361e-16" />
    <axis xyz="-1 -2.359224176539984e-16 4.163337069211178e-17" />
    <parent link="l_hand_index_2" />
    <child link="l_hand_index_3" />
    <limit lower="0" upper="1.7165313193364231" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hand_index_3">
    <inertial>
      <mass value="0.007251413" />
      <origin xyz="4.431356673249148e-5 0.0027546711855188366 -0.018890916917498335" rpy="0 -0 0" />
      <inertia ixx="1.932816895772585e-6" ixy="-1.721386036062205e-10" ixz="-7.819556637146551e-9" iyy="1.9363709956455972e-6" iyz="-7.306511833741725e-8" izz="3.169078614257433e-7" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hand_index_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.5 0.5 0.5 1" />
      </material>
    </collision>
  </link>
  <joint name="neck_roll" type="revolute">
    <origin xyz="8.673617379884035e-19 6.416192023745373e-17 0.009499999999999786" rpy="-1.7364294099408703e-15 -2.980403162017727e-16 1.580860396783509e-15" />
    <axis xyz="1 -1.6820355477448088e-15 -3.806893332301044e-15" />
    <parent link="neck_2" />
    <child link="neck_3" />
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="neck_3">
    <inertial>
      <mass value="0.17811376821431446" />
      <origin xyz="7.590511663558711e-4 -4.0916906938460536e-5 0.036035516549226765" rpy="0 -0 0" />
      <inertia ixx="9.70548692219775e-5" ixy="1.7629468835177367e-7" ixz="6.130672988864901e-6" iyy="1.0759851740143377e-4" iyz="-2.503969674072287e-7" izz="3.626415440724103e-5" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head_neck_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head_neck_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="-1.43982048506075e-16 -4.1419339784385294e-17 0.06914999999999999" rpy="1.2720090288173385e-15 -3.1687776687987536e-15 3.715432083235576e-16" />
    <axis xyz="3.1628618281392715e-15 1.6479574685948862e-15 0.9999999999999998" />
    <parent link="neck_3" />
    <child link="head" />
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="head">
    <inertial>
      <mass value="1.972127893184972" />
      <origin xyz="-0.01620091412622722 -0.002268813231724542 0.03500744217497026" rpy="0 -0 0" />
      <inertia ixx="0.007991907355842523" ixy="1.8186740348760937e-4" ixz="-1.9244538977657914e-4" iyy="0.009883124315185845" iyz="-3.994074771344834e-5" izz="0.00786000669468763" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_head.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="camera_tilt" type="revolute">
    <origin xyz="0.06250999999999993 -3.0000000001105853e-5 0.07639250000000064" rpy="9.166950960511526e-15 2.595819949100105e-4 1.9343583275079285e-15" />
    <axis xyz="-3.1332662159460226e-17 -1 -1.3036401662462866e-15" />
    <parent link="head" />
    <child link="realsense" />
    <limit lower="-0.5235987755982988" upper="0.5235987755982988" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="realsense">
    <inertial>
      <mass value="0.0973042045264468" />
      <origin xyz="-0.01566548310600667 0.004519995218644514 0.002745610154123612" rpy="0 -0 0" />
      <inertia ixx="1.3363140922191058e-4" ixy="4.7877399688365374e-5" ixz="2.5482221369268495e-5" iyy="1.8708641575714753e-4" iyz="-7.171072206331662e-6" izz="2.963329027014652e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_realsense.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_realsense.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="-0.047250000000000625 -0.033099999999999824 -0.009000000000000091" rpy="-2.73316156054826e-16 2.504641391024977e-16 -3.1036377681447894e-15" />
    <axis xyz="-1 -3.3813287685016297e-16 -7.120227705451219e-17" />
    <parent link="r_hip_1" />
    <child link="r_hip_2" />
    <limit lower="-0.3490658503988659" upper="1.9373154697137058" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_hip_2">
    <inertial>
      <mass value="1.8425374083524118" />
      <origin xyz="-0.004338858395569037 -4.276785411407025e-5 -0.03711583728304848" rpy="0 -0 0" />
      <inertia ixx="0.003120303249647105" ixy="2.3735315120274186e-6" ixz="0.0010124685247925123" iyy="0.005459166113270065" iyz="-1.8523984061140002e-6" izz="0.003419002844852166" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_leg_ft_sensor" type="fixed">
    <origin xyz="0.036699999999999976 -5.551115123125783e-17 -0.08969999999999992" rpy="-1.3775953441385743e-15 5.490828022886651e-16 1.6105578736269433e-15" />
    <parent link="r_hip_2" />
    <child link="r_hip_3" />
  </joint>
  <link name="r_hip_3">
    <inertial>
      <mass value="2.147900058066585" />
      <origin xyz="0.0051510124501743006 0.012832092744145235 -0.05168842502826221" rpy="0 -0 0" />
      <inertia ixx="0.007193177523135792" ixy="3.498727117566612e-5" ixz="2.4096738440560362e-5" iyy="0.008149001665389528" iyz="-1.2572783372468582e-4" izz="0.0057278283877820494" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_hip_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="-2.8622937353617317e-16 0.014999999999999777 -0.07269999999999871" rpy="-3.94514163379533e-15 7.430123072146451e-16 1.2193157749540276e-6" />
    <axis xyz="-2.3953050207433507e-20 1.4749328491810949e-15 -1" />
    <parent link="r_hip_3" />
    <child link="r_upper_leg" />
    <limit lower="-1.413716694115407" upper="1.413716694115407" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_upper_leg">
    <inertial>
      <mass value="2.784923431729287" />
      <origin xyz="0.008517474024287675 -0.014468465702474021 -0.12674960557185616" rpy="0 -0 0" />
      <inertia ixx="0.01186013252999811" ixy="5.455450241372543e-5" ixz="5.393573740676933e-4" iyy="0.01210913335208505" iyz="-4.0331041015476653e-4" izz="0.0022609706907693243" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_upper_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_upper_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0.01060000963260985 0.007899987075259289 -0.17970000000000058" rpy="6.892643261935339e-14 -6.650159361880639e-14 -1.2193157700904425e-6" />
    <axis xyz="1.2193157766326317e-6 -0.9999999999992566 4.719551160658923e-15" />
    <parent link="r_upper_leg" />
    <child link="r_lower_leg" />
    <limit lower="-1.8325957145940461" upper="0.12217304763960307" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_lower_leg">
    <inertial>
      <mass value="3.7621532589747924" />
      <origin xyz="0.0012157689164458522 -0.006184734585333342 -0.21372759879868175" rpy="0 -0 0" />
      <inertia ixx="0.04644215616821937" ixy="3.7269274872175814e-5" ixz="-8.519885904633137e-4" iyy="0.047738936736850285" iyz="-0.0018042981721195497" izz="0.004839671863500647" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_lower_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_lower_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="-5.936223734792634e-15 -0.03190000000000005 -0.3210000000000002" rpy="-2.9932805576414174e-15 -2.0242047360524565e-14 8.880636788937802e-17" />
    <axis xyz="-3.505264366441263e-17 1 -1.331317022347139e-16" />
    <parent link="r_lower_leg" />
    <child link="r_ankle_1" />
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_ankle_1">
    <inertial>
      <mass value="0.3481278950635556" />
      <origin xyz="-0.0013672309746954776 -6.60186959019704e-4 -0.014087432401547305" rpy="0 -0 0" />
      <inertia ixx="2.473401259521522e-4" ixy="8.99187320178455e-6" ixz="-1.033697569192024e-5" iyy="5.75349339563699e-4" iyz="5.5239266965789845e-5" izz="4.6267603893513845e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_ankle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_ankle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="-0.052750000000001546 0.018200000000000008 -0.0349999999999977" rpy="-1.0176053241861382e-24 3.8838282931741325e-14 -9.278622199115707e-23" />
    <axis xyz="-1 -1.628246671334752e-16 2.560295622560413e-15" />
    <parent link="r_ankle_1" />
    <child link="r_ankle_2" />
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="r_ankle_2">
    <inertial>
      <mass value="1.5418216247038539" />
      <origin xyz="0.04052646811695935 -8.642493098851012e-5 -0.023871143533700234" rpy="0 -0 0" />
      <inertia ixx="0.002144088293229702" ixy="2.3071453411493782e-5" ixz="0.0013223759105869606" iyy="0.009438348902378931" iyz="-3.077717707147486e-5" izz="0.009024460701602049" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_ankle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_ankle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="r_foot_front_ft_sensor" type="fixed">
    <origin xyz="0.13525000000000004 0 -0.04789999999999994" rpy="2.66139136471374e-17 -9.20811369242055e-17 -1.4551888385804406e-15" />
    <parent link="r_ankle_2" />
    <child link="r_foot_front" />
  </joint>
  <link name="r_foot_front">
    <inertial>
      <mass value="0.22110467939552797" />
      <origin xyz="5.879202911245884e-4 -3.747924692820703e-9 -0.02000061661590058" rpy="0 -0 0" />
      <inertia ixx="1.912506447891574e-4" ixy="2.357895453228089e-19" ixz="-3.4706466956949253e-9" iyy="2.6091266876367765e-4" iyz="5.375663344600725e-18" izz="4.500881026346283e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_foot_front.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 0.51 0 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0193" rpy="0 -0 0" />
      <geometry>
        <box size="0.117 0.1 0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="r_foot_rear_ft_sensor" type="fixed">
    <origin xyz="0.016 0 -0.04789999999999983" rpy="2.661391364712478e-17 -9.208113692419957e-17 -1.566211141042955e-15" />
    <parent link="r_ankle_2" />
    <child link="r_foot_rear" />
  </joint>
  <link name="r_foot_rear">
    <inertial>
      <mass value="0.22110467939552797" />
      <origin xyz="5.879202911244878e-4 -3.747924665065128e-9 -0.020000616615901023" rpy="0 -0 0" />
      <inertia ixx="1.9125064478893547e-4" ixy="2.3192252624427304e-19" ixz="-3.4706466752314563e-9" iyy="2.609126687634939e-4" iyz="5.375663150730269e-18" izz="4.5008810263463014e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_r_foot_rear.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 0.51 0 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0193" rpy="0 -0 0" />
      <geometry>
        <box size="0.117 0.1 0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="-0.04725000000000078 0.033100000000000004 -0.009000000000000119" rpy="7.584245024416732e-16 1.5745686587446743e-30 1.1102230246251548e-16" />
    <axis xyz="1 -6.123233995736708e-17 6.3201403498236e-16" />
    <parent link="l_hip_1" />
    <child link="l_hip_2" />
    <limit lower="-0.3490658503988659" upper="1.9373154697137058" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_hip_2">
    <inertial>
      <mass value="1.8338392164825101" />
      <origin xyz="-0.004125697068299468 3.917475804632309e-5 -0.03750964603556273" rpy="0 -0 0" />
      <inertia ixx="0.003159514595905926" ixy="-1.6542815235215681e-6" ixz="9.977368607484037e-4" iyy="0.005488243677251951" iyz="-2.1904093887368695e-6" izz="0.0033984945726571185" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_leg_ft_sensor" type="fixed">
    <origin xyz="0.03669999999999985 -1.3877787807814457e-17 -0.08970000000000003" rpy="-1.1075796462727634e-15 -2.3847605106274887e-30 2.775557561562846e-16" />
    <parent link="l_hip_2" />
    <child link="l_hip_3" />
  </joint>
  <link name="l_hip_3">
    <inertial>
      <mass value="2.147524084050246" />
      <origin xyz="0.005176125839593024 -0.01282881302682233 -0.05174852447453404" rpy="0 -0 0" />
      <inertia ixx="0.007242161971060034" ixy="-3.321392954197042e-5" ixz="2.505985505401264e-5" iyy="0.008197962692605146" iyz="1.2474874840596051e-4" izz="0.005727458772759987" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_hip_3.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="-8.448103328007051e-16 -0.014999999999999944 -0.07269999999999993" rpy="3.011883887564833e-16 1.143142903721238e-14 -2.2204460492502608e-16" />
    <axis xyz="-8.622588011769357e-16 1.593666547307703e-16 1" />
    <parent link="l_hip_3" />
    <child link="l_upper_leg" />
    <limit lower="-1.413716694115407" upper="1.413716694115407" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_upper_leg">
    <inertial>
      <mass value="2.784923431765453" />
      <origin xyz="0.008503494694160183 0.014484874736048647 -0.12674659802303312" rpy="0 -0 0" />
      <inertia ixx="0.011852293952284196" ixy="-4.907145319317264e-5" ixz="5.393933817879138e-4" iyy="0.012109807149567942" iyz="3.9208918647670385e-4" izz="0.002253627916731084" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_upper_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_upper_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <origin xyz="0.010600000000000822 -0.007900000000000185 -0.17969999999999958" rpy="1.970486418692682e-16 -1.1419428146632273e-14 2.8602839935211434e-15" />
    <axis xyz="-2.608937546411318e-16 -1 5.166588955193111e-17" />
    <parent link="l_upper_leg" />
    <child link="l_lower_leg" />
    <limit lower="-1.8325957145940461" upper="0.12217304763960307" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_lower_leg">
    <inertial>
      <mass value="3.767581145212888" />
      <origin xyz="0.0014201768088090358 0.006186333743956739 -0.21383298861124922" rpy="0 -0 0" />
      <inertia ixx="0.04647110900067475" ixy="-2.1189289797886653e-5" ixz="-8.110710215722959e-4" iyy="0.04776726641499918" iyz="0.0018123762001582078" izz="0.004840491251955261" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_lower_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_lower_leg.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="-4.468647674116255e-15 0.03189999999999981 -0.3209999999999995" rpy="-1.9704864186927032e-16 -8.673617379880112e-19 -1.8683953730959558e-16" />
    <axis xyz="-2.389602037081462e-16 1 1.4538275231733847e-16" />
    <parent link="l_lower_leg" />
    <child link="l_ankle_1" />
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_ankle_1">
    <inertial>
      <mass value="0.3481278951519182" />
      <origin xyz="-0.0013852125067176195 6.601869600093568e-4 -0.014087432474324535" rpy="0 -0 0" />
      <inertia ixx="2.473401268224257e-4" ixy="-8.882076128769303e-6" ixz="-7.868443555728613e-6" iyy="5.753321096553087e-4" iyz="-5.523926679103168e-5" izz="4.6265880787367867e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_ankle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_ankle_1.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="-0.052750000000000324 -0.01819999999999991 -0.03499999999999959" rpy="3.340196646750626e-19 1.1217589357404033e-14 -2.3665827156630354e-30" />
    <axis xyz="1 -4.05028482201375e-16 -1.2496691978128869e-15" />
    <parent link="l_ankle_1" />
    <child link="l_ankle_2" />
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="1e+9" velocity="1e+9" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="l_ankle_2">
    <inertial>
      <mass value="1.5418216247038539" />
      <origin xyz="0.0405224005088543 -9.790751646740482e-5 -0.02387114353368558" rpy="0 -0 0" />
      <inertia ixx="0.00213706133623208" ixy="1.9973294407387216e-5" ixz="0.0013251325687512008" iyy="0.00943819778520643" iyz="-1.5070602593015444e-5" izz="0.00901728262743037" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_ankle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_ankle_2.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </collision>
  </link>
  <joint name="l_foot_front_ft_sensor" type="fixed">
    <origin xyz="0.13524999999999998 -5.551115123125783e-17 -0.047899999999999165" rpy="-8.751425667295598e-31 1.9428902930939912e-16 -9.788946385468152e-16" />
    <parent link="l_ankle_2" />
    <child link="l_foot_front" />
  </joint>
  <link name="l_foot_front">
    <inertial>
      <mass value="0.22110467939552797" />
      <origin xyz="5.879202911245329e-4 -3.747924692820703e-9 -0.02000061661590158" rpy="0 -0 0" />
      <inertia ixx="1.9125064478898706e-4" ixy="2.0351856158593786e-19" ixz="-3.470646686211968e-9" iyy="2.6091266876353844e-4" iyz="9.784057075164868e-21" izz="4.5008810263460987e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_foot_front.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 0.51 0 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0193" rpy="0 -0 0" />
      <geometry>
        <box size="0.117 0.1 0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="l_foot_rear_ft_sensor" type="fixed">
    <origin xyz="0.015999999999999986 -4.163336342344337e-17 -0.04789999999999994" rpy="-1.0970096963229695e-30 1.942890293093975e-16 2.0306083615826833e-17" />
    <parent link="l_ankle_2" />
    <child link="l_foot_rear" />
  </joint>
  <link name="l_foot_rear">
    <inertial>
      <mass value="0.22110467939552797" />
      <origin xyz="5.879202911244826e-4 -3.7479246789429155e-9 -0.020000616615901134" rpy="0 -0 0" />
      <inertia ixx="1.912506447889398e-4" ixy="2.0351856158593786e-19" ixz="-3.470646677571385e-9" iyy="2.6091266876349345e-4" iyz="9.784057075164868e-21" izz="4.50088102634634e-4" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0" />
      <geometry>
        <mesh filename="package://ergoCub/meshes/simmechanics/sim_ecub_1-1_l_foot_rear.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="">
        <color rgba="1 0.51 0 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0193" rpy="0 -0 0" />
      <geometry>
        <box size="0.117 0.1 0.006" />
      </geometry>
    </collision>
  </link>
  <link name="head_imu_0" />
  <joint name="head_imu_0_fixed_joint" type="fixed">
    <origin xyz="-0.004299999999999899 -0.005500000000001061 0.03823450000000106" rpy="-3.141592653589788 -9.688477917552238e-15 1.5707963267948986" />
    <parent link="head" />
    <child link="head_imu_0" />
  </joint>
  <link name="realsense_imu_0" />
  <joint name="realsense_imu_0_fixed_joint" type="fixed">
    <origin xyz="0.007515481871156526 0.010000000000000002 1.7352099479506222e-8" rpy="-1.5707963267948966 3.7596758519972983e-16 -1.5707963267948966" />
    <parent link="realsense" />
    <child link="realsense_imu_0" />
  </joint>
  <link name="l_arm_ft" />
  <joint name="l_arm_ft_fixed_joint" type="fixed">
    <origin xyz="-0.004349999999999996 -2.7755575615628914e-17 -0.054300000000000015" rpy="3.141592653589793 2.498001805406602e-16 -1.5707963267948952" />
    <parent link="l_shoulder_2" />
    <child link="l_arm_ft" />
  </joint>
  <link name="l_foot_front_ft" />
  <joint name="l_foot_front_ft_fixed_joint" type="fixed">
    <origin xyz="0.13525 -4.163336342344337e-17 -0.047899999999999054" rpy="-4.259189482954547e-17 -7.513330770412076e-17 -2.0943951023931966" />
    <parent link="l_ankle_2" />
    <child link="l_foot_front_ft" />
  </joint>
  <link name="l_foot_rear_ft" />
  <joint name="l_foot_rear_ft_fixed_joint" type="fixed">
    <origin xyz="0.015999999999999993 -2.7755575615628914e-17 -0.04789999999999983" rpy="-4.259189482954531e-17 -7.513330770412153e-17 -2.0943951023931957" />
    <parent link="l_ankle_2" />
    <child link="l_foot_rear_ft" />
  </joint>
  <link name="l_leg_ft" />
  <joint name="l_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0.03669999999999986 -1.3877787807814457e-17 -0.08969999999999997" rpy="-3.1415926535897927 -1.4675346083959194e-15 2.617993877991494" />
    <parent link="l_hip_2" />
    <child link="l_leg_ft" />
  </joint>
  <link name="r_arm_ft" />
  <joint name="r_arm_ft_fixed_joint" type="fixed">
    <origin xyz="-0.006849999999999986 -2.7755575615628914e-17 -0.05429999999999999" rpy="3.141592653589793 1.6653345369377348e-16 1.5707963267948981" />
    <parent link="r_shoulder_2" />
    <child link="r_arm_ft" />
  </joint>
  <link name="r_foot_front_ft" />
  <joint name="r_foot_front_ft_fixed_joint" type="fixed">
    <origin xyz="0.13525 1.3877787807814457e-17 -0.04789999999999983" rpy="-4.2591894829555776e-17 -7.513330770412949e-17 -2.094395102393197" />
    <parent link="r_ankle_2" />
    <child link="r_foot_front_ft" />
  </joint>
  <link name="r_foot_rear_ft" />
  <joint name="r_foot_rear_ft_fixed_joint" type="fixed">
    <origin xyz="0.016 1.3877787807814457e-17 -0.04789999999999994" rpy="-4.2591894829543154e-17 -7.513330770412949e-17 -2.0943951023931966" />
    <parent link="r_ankle_2" />
    <child link="r_foot_rear_ft" />
  </joint>
  <link name="r_leg_ft" />
  <joint name="r_leg_ft_fixed_joint" type="fixed">
    <origin xyz="0.03669999999999999 0 -0.08969999999999997" rpy="-3.1415926535897927 -8.654368135774127e-16 -2.6179938779914935" />
    <parent link="r_hip_2" />
    <child link="r_leg_ft" />
  </joint>
  <link name="realsense_depth_frame" />
  <joint name="realsense_depth_frame_fixed_joint" type="fixed">
    <origin xyz="0.007515481871156526 0.010000000000000002 1.7352099479506222e-8" rpy="-1.5707963267948966 3.7596758519972983e-16 -1.5707963267948966" />
    <parent link="realsense" />
    <child link="realsense_depth_frame" />
  </joint>
  <link name="imu_frame" />
  <joint name="imu_frame_fixed_joint" type="fixed">
    <origin xyz="-0.004299999999999899 -0.005500000000001061 0.03823450000000106" rpy="-3.141592653589788 -9.688477917552238e-15 1.5707963267948986" />
    <parent link="head" />
    <child link="imu_frame" />
  </joint>
  <link name="realsense_rgb_frame" />
  <joint name="realsense_rgb_frame_fixed_joint" type="fixed">
    <origin xyz="0.007515481871156526 -0.011499999999999996 1.7352099701550827e-8" rpy="-1.5707963267948966 3.7596758519972983e-16 -1.5707963267948966" />
    <parent link="realsense" />
    <child link="realsense_rgb_frame" />
  </joint>
  <link name="head_laser_frame" />
  <joint name="head_laser_frame_fixed_joint" type="fixed">
    <origin xyz="5.000000000061726e-5 -1.938549701738834e-15 0.13480249990363524" rpy="9.721954681893984e-15 5.33156930061495e-15 3.167605067133685e-15" />
    <parent link="head" />
    <child link="head_laser_frame" />
  </joint>
  <link name="l_hand_index_skin_0" />
  <joint name="l_hand_index_skin_0_fixed_joint" type="fixed">
    <origin xyz="-1.3877787807814457e-17 -0.002433918058236534 -0.03140545777888892" rpy="-5.286130912234566e-16 1.2225055986691187 -1.570796326794897" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_0" />
  </joint>
  <link name="l_hand_index_skin_1" />
  <joint name="l_hand_index_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.0031311476143919548 -0.033280418005286916" rpy="-5.049308804587452e-16 1.2200949024613605 -1.570796326794897" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_1" />
  </joint>
  <link name="l_hand_index_skin_10" />
  <joint name="l_hand_index_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.003300000000000025 -0.004081940988398508 -0.03776668459795801" rpy="-3.1415926535897913 1.5049109712528748 1.5707963267948997" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_10" />
  </joint>
  <link name="l_hand_index_skin_11" />
  <joint name="l_hand_index_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000113 -0.0031311476143919548 -0.033280418005286916" rpy="-5.049308804587451e-16 1.2200949024613599 -1.570796326794897" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_11" />
  </joint>
  <link name="l_hand_index_skin_2" />
  <joint name="l_hand_index_skin_2_fixed_joint" type="fixed">
    <origin xyz="-6.938893903907228e-18 -0.003758241653579991 -0.035192049408458936" rpy="-6.620570360759466e-16 1.3056813328515076 -1.5707963267948972" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_2" />
  </joint>
  <link name="l_hand_index_skin_3" />
  <joint name="l_hand_index_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.004081940988398425 -0.03776668459795801" rpy="-3.1415926535897913 1.5049109712528748 1.5707963267948997" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_3" />
  </joint>
  <link name="l_hand_index_skin_4" />
  <joint name="l_hand_index_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276338 -0.001192320688661208 -0.03799999999999998" rpy="3.1415926535897922 1.2994442229713599 2.7771555423255903" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_4" />
  </joint>
  <link name="l_hand_index_skin_5" />
  <joint name="l_hand_index_skin_5_fixed_joint" type="fixed">
    <origin xyz="1.3877787807814457e-17 -0.0034840921633512434 -0.03982136611863335" rpy="-3.1415926535897927 1.088751329798359 1.5707963267948972" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_5" />
  </joint>
  <link name="l_hand_index_skin_6" />
  <joint name="l_hand_index_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999696 -0.001828801718873424 -0.04176963440415199" rpy="3.141592653589793 0.7788155893137823 2.5320677565812" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_6" />
  </joint>
  <link name="l_hand_index_skin_7" />
  <joint name="l_hand_index_skin_7_fixed_joint" type="fixed">
    <origin xyz="-6.938893903907228e-18 -2.9018466437888413e-4 -0.043259640911881" rpy="-3.141592653589793 0.6209480183022732 1.571212482632116" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_7" />
  </joint>
  <link name="l_hand_index_skin_8" />
  <joint name="l_hand_index_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.003300000000000025 -0.0018288017188733685 -0.041769634404151934" rpy="-3.1415926535897927 0.7788155893137829 0.6095248970085935" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_8" />
  </joint>
  <link name="l_hand_index_skin_9" />
  <joint name="l_hand_index_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525942276387 -0.001192320688661208 -0.03799999999999998" rpy="-3.141592653589792 1.2994442229713608 0.36443711126420336" />
    <parent link="l_hand_index_3" />
    <child link="l_hand_index_skin_9" />
  </joint>
  <link name="l_hand_middle_skin_0" />
  <joint name="l_hand_middle_skin_0_fixed_joint" type="fixed">
    <origin xyz="0 -0.002433918058236506 -0.03140545777888887" rpy="1.626501819149097e-16 1.22250559866912 -1.5707963267948966" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_0" />
  </joint>
  <link name="l_hand_middle_skin_1" />
  <joint name="l_hand_middle_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000043 -0.003131147614391927 -0.033280418005286805" rpy="1.615778817467984e-16 1.2200949024613614 -1.5707963267948966" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_1" />
  </joint>
  <link name="l_hand_middle_skin_10" />
  <joint name="l_hand_middle_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.003299999999999973 -0.004081940988398425 -0.037766684597957956" rpy="3.1415926535897922 1.5049109712528765 1.5707963267948972" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_10" />
  </joint>
  <link name="l_hand_middle_skin_11" />
  <joint name="l_hand_middle_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.003299999999999994 -0.0031311476143918715 -0.033280418005286805" rpy="1.615778817467984e-16 1.2200949024613614 -1.5707963267948966" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_11" />
  </joint>
  <link name="l_hand_middle_skin_2" />
  <joint name="l_hand_middle_skin_2_fixed_joint" type="fixed">
    <origin xyz="-6.938893903907228e-18 -0.0037582416535799634 -0.035192049408458936" rpy="2.118582515443029e-16 1.305681332851508 -1.5707963267948966" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_2" />
  </joint>
  <link name="l_hand_middle_skin_3" />
  <joint name="l_hand_middle_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000113 -0.004081940988398369 -0.03776668459795801" rpy="3.1415926535897922 1.5049109712528765 1.5707963267948968" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_3" />
  </joint>
  <link name="l_hand_middle_skin_4" />
  <joint name="l_hand_middle_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276356 -0.0011923206886611804 -0.03799999999999998" rpy="3.1415926535897922 1.2994442229713614 2.7771555423255903" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_4" />
  </joint>
  <link name="l_hand_middle_skin_5" />
  <joint name="l_hand_middle_skin_5_fixed_joint" type="fixed">
    <origin xyz="1.0408340855860843e-17 -0.0034840921633511046 -0.03982136611863335" rpy="3.141592653589793 1.0887513297983595 1.570796326794897" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_5" />
  </joint>
  <link name="l_hand_middle_skin_6" />
  <joint name="l_hand_middle_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.003300000000000008 -0.0018288017188733685 -0.04176963440415188" rpy="3.1415926535897927 0.7788155893137828 2.5320677565811995" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_6" />
  </joint>
  <link name="l_hand_middle_skin_7" />
  <joint name="l_hand_middle_skin_7_fixed_joint" type="fixed">
    <origin xyz="-3.469446951953614e-18 -2.9018466437885637e-4 -0.04325964091188095" rpy="3.141592653589793 0.6209480183022731 1.571212482632116" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_7" />
  </joint>
  <link name="l_hand_middle_skin_8" />
  <joint name="l_hand_middle_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.003299999999999994 -0.0018288017188733963 -0.041769634404151934" rpy="-3.141592653589793 0.7788155893137828 0.6095248970085932" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_8" />
  </joint>
  <link name="l_hand_middle_skin_9" />
  <joint name="l_hand_middle_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.0059295259422763695 -0.001192320688661208 -0.03799999999999998" rpy="-3.1415926535897922 1.2994442229713608 0.3644371112642029" />
    <parent link="l_hand_middle_2" />
    <child link="l_hand_middle_skin_9" />
  </joint>
  <link name="l_hand_pinkie_skin_0" />
  <joint name="l_hand_pinkie_skin_0_fixed_joint" type="fixed">
    <origin xyz="1.1364587082021704e-6 -0.0024339180633243807 -0.03140545776518122" rpy="4.4810406990145916e-5 1.222505598463966 -1.5707618523704918" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_0" />
  </joint>
  <link name="l_hand_pinkie_skin_1" />
  <joint name="l_hand_pinkie_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.003301159802142385 -0.003131172849448638 -0.033280367523160825" rpy="4.451498643578038e-5 1.2200949022586114 -1.5707621667995164" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_1" />
  </joint>
  <link name="l_hand_pinkie_skin_10" />
  <joint name="l_hand_pinkie_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.003298778855785424 -0.004081915763448796 -0.037766735051979805" rpy="3.14136036390978 1.5049109693635563 1.5705568956520668" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_10" />
  </joint>
  <link name="l_hand_pinkie_skin_11" />
  <joint name="l_hand_pinkie_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.003298840196892895 -0.0031311223894700813 -0.033280468459722046" rpy="4.4514986435780384e-5 1.2200949022586114 -1.5707621667995162" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_11" />
  </joint>
  <link name="l_hand_pinkie_skin_2" />
  <joint name="l_hand_pinkie_skin_2_fixed_joint" type="fixed">
    <origin xyz="1.1842435866243894e-6 -0.0037582416586290635 -0.0351920493944633" rpy="5.8367315429754e-5 1.305681332537708 -1.570747644146057" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_2" />
  </joint>
  <link name="l_hand_pinkie_skin_3" />
  <joint name="l_hand_pinkie_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0033012211432498564 -0.00408196622342738 -0.03776663411541853" rpy="3.14136036390978 1.5049109693635563 1.5705568956520668" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_3" />
  </joint>
  <link name="l_hand_pinkie_skin_4" />
  <joint name="l_hand_pinkie_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005930772745783179 -0.0011923660276871306 -0.037999909302654955" rpy="3.141572315440389 1.2994585118923023 2.7771283028717044" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_4" />
  </joint>
  <link name="l_hand_pinkie_skin_5" />
  <joint name="l_hand_pinkie_skin_5_fixed_joint" type="fixed">
    <origin xyz="1.2571376604118834e-6 -0.003484092168408337 -0.03982136610406428" rpy="3.1415596646367674 1.0887513294579219 1.570759451523612" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_5" />
  </joint>
  <link name="l_hand_pinkie_skin_6" />
  <joint name="l_hand_pinkie_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0033012995883024976 -0.00182882695396816 -0.04176958392088087" rpy="3.1415803523625088 0.7788281285900823 2.532051470238895" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_6" />
  </joint>
  <link name="l_hand_pinkie_skin_7" />
  <joint name="l_hand_pinkie_skin_7_fixed_joint" type="fixed">
    <origin xyz="1.3341394995113054e-6 -2.901846695293475e-4 -0.04325964089653633" rpy="3.141573850067606 0.6209480244661378 1.571193897169884" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_7" />
  </joint>
  <link name="l_hand_pinkie_skin_8" />
  <joint name="l_hand_pinkie_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.003298700410732769 -0.0018287764939896034 -0.041769684857442146" rpy="3.1415803529363586 0.7788030498279591 0.6095086111791652" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_8" />
  </joint>
  <link name="l_hand_pinkie_skin_9" />
  <joint name="l_hand_pinkie_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005928279137036092 -0.0011922753598834768 -0.0380000906680969" rpy="3.14157231834453 1.2994299338602708 0.36440987468608" />
    <parent link="l_hand_pinkie_2" />
    <child link="l_hand_pinkie_skin_9" />
  </joint>
  <link name="l_hand_ring_skin_0" />
  <joint name="l_hand_ring_skin_0_fixed_joint" type="fixed">
    <origin xyz="6.938893903907228e-18 -0.0024339180582365616 -0.03140545777888881" rpy="5.692756367021836e-16 1.222505598669119 -1.5707963267948966" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_0" />
  </joint>
  <link name="l_hand_ring_skin_1" />
  <joint name="l_hand_ring_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000095 -0.0031311476143919548 -0.033280418005286805" rpy="5.655225861137946e-16 1.2200949024613605 -1.5707963267948966" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_1" />
  </joint>
  <link name="l_hand_ring_skin_10" />
  <joint name="l_hand_ring_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000043 -0.004081940988398369 -0.037766684597957956" rpy="3.141592653589791 1.5049109712528765 1.5707963267948966" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_10" />
  </joint>
  <link name="l_hand_ring_skin_11" />
  <joint name="l_hand_ring_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999887 -0.003131147614391927 -0.03328041800528686" rpy="5.655225861137945e-16 1.2200949024613605 -1.5707963267948966" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_11" />
  </joint>
  <link name="l_hand_ring_skin_2" />
  <joint name="l_hand_ring_skin_2_fixed_joint" type="fixed">
    <origin xyz="-5.204170427930421e-18 -0.003758241653579991 -0.03519204940845888" rpy="6.885393175189842e-16 1.305681332851508 -1.5707963267948963" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_2" />
  </joint>
  <link name="l_hand_ring_skin_3" />
  <joint name="l_hand_ring_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.003300000000000008 -0.004081940988398397 -0.037766684597957956" rpy="3.141592653589791 1.5049109712528765 1.5707963267948968" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_3" />
  </joint>
  <link name="l_hand_ring_skin_4" />
  <joint name="l_hand_ring_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276373 -0.0011923206886612359 -0.03799999999999992" rpy="3.141592653589792 1.299444222971361 2.7771555423255903" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_4" />
  </joint>
  <link name="l_hand_ring_skin_5" />
  <joint name="l_hand_ring_skin_5_fixed_joint" type="fixed">
    <origin xyz="6.938893903907228e-18 -0.00348409216335116 -0.03982136611863335" rpy="3.1415926535897927 1.088751329798359 1.5707963267948968" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_5" />
  </joint>
  <link name="l_hand_ring_skin_6" />
  <joint name="l_hand_ring_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.003299999999999994 -0.0018288017188733685 -0.041769634404151934" rpy="3.1415926535897927 0.7788155893137829 2.5320677565811995" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_6" />
  </joint>
  <link name="l_hand_ring_skin_7" />
  <joint name="l_hand_ring_skin_7_fixed_joint" type="fixed">
    <origin xyz="1.9081958235744878e-17 -2.9018466437888413e-4 -0.04325964091188089" rpy="3.141592653589793 0.6209480183022733 1.5712124826321159" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_7" />
  </joint>
  <link name="l_hand_ring_skin_8" />
  <joint name="l_hand_ring_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999852 -0.0018288017188733685 -0.041769634404151934" rpy="-3.141592653589793 0.7788155893137823 0.6095248970085929" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_8" />
  </joint>
  <link name="l_hand_ring_skin_9" />
  <joint name="l_hand_ring_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525942276356 -0.0011923206886611804 -0.03799999999999992" rpy="-3.1415926535897927 1.2994442229713594 0.3644371112642026" />
    <parent link="l_hand_ring_2" />
    <child link="l_hand_ring_skin_9" />
  </joint>
  <link name="l_sole" />
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0.059629999999999996 -1.3877787807814457e-17 -0.024299999999999877" rpy="0 1.5094274020956558e-31 0" />
    <parent link="l_foot_rear" />
    <child link="l_sole" />
  </joint>
  <link name="l_hand_thumb_skin_0" />
  <joint name="l_hand_thumb_skin_0_fixed_joint" type="fixed">
    <origin xyz="-2.2125551391027898e-11 -0.002433587294553452 -0.026405457778888853" rpy="-1.1609482034540493e-11 -1.2225055986691151 1.5707963268683354" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_0" />
  </joint>
  <link name="l_hand_thumb_skin_1" />
  <joint name="l_hand_thumb_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.003299999977533996 -0.0031308168507229173 -0.028280418005880898" rpy="3.141592653571252 -0.6108652381980162 -1.570796327023918" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_1" />
  </joint>
  <link name="l_hand_thumb_skin_10" />
  <joint name="l_hand_thumb_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.003300000023277627 -0.004081610224701271 -0.03276668459736391" rpy="3.1415926535743104 -1.5049109712528579 -1.5707963267955443" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_10" />
  </joint>
  <link name="l_hand_thumb_skin_11" />
  <joint name="l_hand_thumb_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.003300000022465971 -0.0031308168506947176 -0.02828041800469284" rpy="-1.1627790682026587e-11 -1.220094902461357 1.5707963268688572" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_11" />
  </joint>
  <link name="l_hand_thumb_skin_2" />
  <joint name="l_hand_thumb_skin_2_fixed_joint" type="fixed">
    <origin xyz="-2.2812751687695254e-11 -0.0037579108898968816 -0.030192049408458887" rpy="-1.0975528579504133e-11 -1.305681332851502 1.5707963268508718" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_2" />
  </joint>
  <link name="l_hand_thumb_skin_3" />
  <joint name="l_hand_thumb_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0032999999767223676 -0.004081610224729415 -0.03276668459855195" rpy="3.141592653571252 -0.6108652381980161 -1.570796327023918" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_3" />
  </joint>
  <link name="l_hand_thumb_skin_4" />
  <joint name="l_hand_thumb_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525918969086 -0.0011919899250033839 -0.03300000000106727" rpy="1.570796323948815 -1.507507555817487 -1.5707963239587988" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_4" />
  </joint>
  <link name="l_hand_thumb_skin_5" />
  <joint name="l_hand_thumb_skin_5_fixed_joint" type="fixed">
    <origin xyz="-2.364491935580304e-11 -0.0034837613996680783 -0.034821366118633304" rpy="3.141592653576766 -1.0887513297983578 -1.57079632687865" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_5" />
  </joint>
  <link name="l_hand_thumb_skin_6" />
  <joint name="l_hand_thumb_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0032999999760114918 -0.0018284709552043588 -0.03676963440474591" rpy="-4.620360040236946e-16 -0.7657426237199224 -1.5707963267949006" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_6" />
  </joint>
  <link name="l_hand_thumb_skin_7" />
  <joint name="l_hand_thumb_skin_7_fixed_joint" type="fixed">
    <origin xyz="-2.4250157437677444e-11 -2.898539006957468e-4 -0.038259640911880916" rpy="-3.1415628662062685 -0.620948017682013 -1.5704313693095489" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_7" />
  </joint>
  <link name="l_hand_thumb_skin_8" />
  <joint name="l_hand_thumb_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000239885308 -0.0018284709551761869 -0.036769634403557905" rpy="3.071469777395219 -0.7763161157147594 -2.432155397543958" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_8" />
  </joint>
  <link name="l_hand_thumb_skin_9" />
  <joint name="l_hand_thumb_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525965583604 -0.0011919899249527854 -0.032999999998932564" rpy="2.9258803345668243 -1.2928372761145006 -2.5531132071417293" />
    <parent link="l_hand_thumb_3" />
    <child link="l_hand_thumb_skin_9" />
  </joint>
  <link name="r_hand_index_skin_0" />
  <joint name="r_hand_index_skin_0_fixed_joint" type="fixed">
    <origin xyz="3.469446951953614e-17 -0.002433928982192385 -0.03140545693228214" rpy="2.8463754567347765e-16 1.2225052508328904 -1.5707963267948963" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_0" />
  </joint>
  <link name="r_hand_index_skin_1" />
  <joint name="r_hand_index_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.0031311591905268388 -0.033280416916158295" rpy="2.4236659217065896e-16 1.2200945546251307 -1.5707963267948963" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_1" />
  </joint>
  <link name="r_hand_index_skin_10" />
  <joint name="r_hand_index_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999696 -0.0040819541250192715 -0.03776668317810877" rpy="3.1415926535897922 1.5049113190891115 1.5707963267948952" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_10" />
  </joint>
  <link name="r_hand_index_skin_11" />
  <joint name="r_hand_index_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000043 -0.0031311591905267833 -0.033280416916158295" rpy="2.4236659217065896e-16 1.2200945546251307 -1.5707963267948963" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_11" />
  </joint>
  <link name="r_hand_index_skin_2" />
  <joint name="r_hand_index_skin_2_fixed_joint" type="fixed">
    <origin xyz="6.938893903907228e-18 -0.003758253894649538 -0.03519204810120419" rpy="3.177869701880381e-16 1.3056809850152777 -1.5707963267948961" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_2" />
  </joint>
  <link name="r_hand_index_skin_3" />
  <joint name="r_hand_index_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000043 -0.004081954125019299 -0.03776668317810877" rpy="3.1415926535897922 1.5049113190891115 1.5707963267948952" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_3" />
  </joint>
  <link name="r_hand_index_skin_4" />
  <joint name="r_hand_index_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276359 -0.0011923339064377758 -0.03799999958526529" rpy="-3.1415914410880514 1.299444346948154 2.777156710461142" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_4" />
  </joint>
  <link name="r_hand_index_skin_5" />
  <joint name="r_hand_index_skin_5_fixed_joint" type="fixed">
    <origin xyz="6.938893903907228e-18 -0.003484106014664784 -0.03982136490673749" rpy="3.141592653589793 1.0887516776345891 1.5707963267948963" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_5" />
  </joint>
  <link name="r_hand_index_skin_6" />
  <joint name="r_hand_index_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000043 -0.0018288162478654058 -0.04176963376802595" rpy="-3.141592252887904 0.7788157884423246 2.5320680380490246" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_6" />
  </joint>
  <link name="r_hand_index_skin_7" />
  <joint name="r_hand_index_skin_7_fixed_joint" type="fixed">
    <origin xyz="-2.7755575615628914e-17 -2.901997116492028e-4 -0.04325964081094158" rpy="-3.1415926534118155 0.6209483661384732 1.5712124827356644" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_7" />
  </joint>
  <link name="r_hand_index_skin_8" />
  <joint name="r_hand_index_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999835 -0.0018288162478654058 -0.04176963376802595" rpy="3.141592252887904 0.7788157884423246 0.6095246155407682" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_8" />
  </joint>
  <link name="r_hand_index_skin_9" />
  <joint name="r_hand_index_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525942276352 -0.0011923339064378036 -0.03799999958526534" rpy="3.1415914410880514 1.2994443469481536 0.36443594312865046" />
    <parent link="r_hand_index_3" />
    <child link="r_hand_index_skin_9" />
  </joint>
  <link name="r_hand_middle_skin_0" />
  <joint name="r_hand_middle_skin_0_fixed_joint" type="fixed">
    <origin xyz="-2.0816681711721685e-17 -0.002433918058236506 -0.03140545777888887" rpy="-2.4397527287236403e-16 1.2225055986691193 -1.570796326794897" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_0" />
  </joint>
  <link name="r_hand_middle_skin_1" />
  <joint name="r_hand_middle_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.003299999999999987 -0.0031311476143918993 -0.033280418005286916" rpy="-2.4236682262019717e-16 1.2200949024613599 -1.5707963267948972" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_1" />
  </joint>
  <link name="r_hand_middle_skin_10" />
  <joint name="r_hand_middle_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000113 -0.004081940988398369 -0.03776668459795801" rpy="-3.141592653589792 1.5049109712528799 1.5707963267948983" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_10" />
  </joint>
  <link name="r_hand_middle_skin_11" />
  <joint name="r_hand_middle_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.003300000000000025 -0.0031311476143918715 -0.03328041800528686" rpy="-2.4236682262019727e-16 1.2200949024613594 -1.5707963267948972" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_11" />
  </joint>
  <link name="r_hand_middle_skin_2" />
  <joint name="r_hand_middle_skin_2_fixed_joint" type="fixed">
    <origin xyz="-4.5102810375396984e-17 -0.003758241653579991 -0.035192049408458936" rpy="-3.177873773164535e-16 1.3056813328515076 -1.5707963267948972" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_2" />
  </joint>
  <link name="r_hand_middle_skin_3" />
  <joint name="r_hand_middle_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.003299999999999942 -0.004081940988398425 -0.03776668459795801" rpy="-3.141592653589792 1.5049109712528799 1.5707963267948986" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_3" />
  </joint>
  <link name="r_hand_middle_skin_4" />
  <joint name="r_hand_middle_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276321 -0.001192320688661208 -0.03799999999999998" rpy="-3.141592653589792 1.2994442229713614 2.7771555423255876" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_4" />
  </joint>
  <link name="r_hand_middle_skin_5" />
  <joint name="r_hand_middle_skin_5_fixed_joint" type="fixed">
    <origin xyz="-2.42861286636753e-17 -0.0034840921633511046 -0.03982136611863335" rpy="-3.141592653589793 1.08875132979836 1.5707963267948968" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_5" />
  </joint>
  <link name="r_hand_middle_skin_6" />
  <joint name="r_hand_middle_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999766 -0.0018288017188733963 -0.041769634404151934" rpy="-3.1415926535897927 0.778815589313783 2.532067756581199" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_6" />
  </joint>
  <link name="r_hand_middle_skin_7" />
  <joint name="r_hand_middle_skin_7_fixed_joint" type="fixed">
    <origin xyz="-5.204170427930421e-17 -2.9018466437888413e-4 -0.04325964091188089" rpy="-3.141592653589793 0.6209480183022739 1.5712124826321157" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_7" />
  </joint>
  <link name="r_hand_middle_skin_8" />
  <joint name="r_hand_middle_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000217 -0.0018288017188733408 -0.04176963440415199" rpy="3.1415926535897927 0.778815589313783 0.6095248970085936" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_8" />
  </joint>
  <link name="r_hand_middle_skin_9" />
  <joint name="r_hand_middle_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.00592952594227638 -0.0011923206886611526 -0.03799999999999998" rpy="3.141592653589792 1.299444222971361 0.3644371112642049" />
    <parent link="r_hand_middle_2" />
    <child link="r_hand_middle_skin_9" />
  </joint>
  <link name="r_hand_pinkie_skin_0" />
  <joint name="r_hand_pinkie_skin_0_fixed_joint" type="fixed">
    <origin xyz="0 -0.0024339180582408637 -0.03140545777888881" rpy="2.6430654561173425e-16 1.2225055986691284 -1.5707963267948966" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_0" />
  </joint>
  <link name="r_hand_pinkie_skin_1" />
  <joint name="r_hand_pinkie_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000113 -0.0031311476143962846 -0.03328041800528675" rpy="1.8177511696515236e-16 1.2200949024613699 -1.5707963267948966" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_1" />
  </joint>
  <link name="r_hand_pinkie_skin_10" />
  <joint name="r_hand_pinkie_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999974 -0.004081940988402782 -0.037766684597957845" rpy="3.1415926535897922 1.5049109712528714 1.5707963267948974" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_10" />
  </joint>
  <link name="r_hand_pinkie_skin_11" />
  <joint name="r_hand_pinkie_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999904 -0.0031311476143963124 -0.033280418005286805" rpy="1.8177511696515236e-16 1.2200949024613699 -1.5707963267948966" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_11" />
  </joint>
  <link name="r_hand_pinkie_skin_2" />
  <joint name="r_hand_pinkie_skin_2_fixed_joint" type="fixed">
    <origin xyz="0 -0.003758241653584321 -0.03519204940845877" rpy="3.17787377316464e-16 1.3056813328515169 -1.5707963267948966" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_2" />
  </joint>
  <link name="r_hand_pinkie_skin_3" />
  <joint name="r_hand_pinkie_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.003300000000000018 -0.004081940988402699 -0.0377666845979579" rpy="3.1415926535897922 1.5049109712528714 1.5707963267948977" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_3" />
  </joint>
  <link name="r_hand_pinkie_skin_4" />
  <joint name="r_hand_pinkie_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276366 -0.0011923206886655102 -0.03799999999999981" rpy="3.1415926535897625 1.2994442229713585 2.777155542325558" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_4" />
  </joint>
  <link name="r_hand_pinkie_skin_5" />
  <joint name="r_hand_pinkie_skin_5_fixed_joint" type="fixed">
    <origin xyz="1.3877787807814457e-17 -0.00348409216335549 -0.03982136611863324" rpy="3.141592653589793 1.0887513297983513 1.5707963267948968" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_5" />
  </joint>
  <link name="r_hand_pinkie_skin_6" />
  <joint name="r_hand_pinkie_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0033000000000000043 -0.0018288017188776429 -0.04176963440415177" rpy="3.1415926535897833 0.778815589313778 2.532067756581192" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_6" />
  </joint>
  <link name="r_hand_pinkie_skin_7" />
  <joint name="r_hand_pinkie_skin_7_fixed_joint" type="fixed">
    <origin xyz="-6.938893903907228e-18 -2.901846643830752e-4 -0.04325964091188084" rpy="3.141592653589793 0.620948018302265 1.5712124826321159" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_7" />
  </joint>
  <link name="r_hand_pinkie_skin_8" />
  <joint name="r_hand_pinkie_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999904 -0.0018288017188776429 -0.04176963440415177" rpy="-3.1415926535897833 0.7788155893137778 0.6095248970086008" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_8" />
  </joint>
  <link name="r_hand_pinkie_skin_9" />
  <joint name="r_hand_pinkie_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525942276352 -0.0011923206886654825 -0.03799999999999981" rpy="-3.141592653589763 1.299444222971359 0.3644371112642355" />
    <parent link="r_hand_pinkie_2" />
    <child link="r_hand_pinkie_skin_9" />
  </joint>
  <link name="r_hand_ring_skin_0" />
  <joint name="r_hand_ring_skin_0_fixed_joint" type="fixed">
    <origin xyz="3.469446951953614e-18 -0.0024339182743748355 -0.03140545776213821" rpy="1.4231890647798227e-16 1.222505591786931 -1.5707963267948966" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_0" />
  </joint>
  <link name="r_hand_ring_skin_1" />
  <joint name="r_hand_ring_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.0031311478434340456 -0.03328041798373782" rpy="1.4138064386867392e-16 1.2200948955791715 -1.5707963267948966" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_1" />
  </joint>
  <link name="r_hand_ring_skin_10" />
  <joint name="r_hand_ring_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000113 -0.004081941248315957 -0.03776668456986537" rpy="3.1415926535897927 1.5049109781350702 1.5707963267948977" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_10" />
  </joint>
  <link name="r_hand_ring_skin_11" />
  <joint name="r_hand_ring_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.0033000000000000026 -0.0031311478434340456 -0.033280417983737876" rpy="1.4138064386867392e-16 1.2200948955791715 -1.5707963267948966" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_11" />
  </joint>
  <link name="r_hand_ring_skin_2" />
  <joint name="r_hand_ring_skin_2_fixed_joint" type="fixed">
    <origin xyz="1.214306433183765e-17 -0.0037582418957782804 -0.035192049382594015" rpy="1.324114038587985e-16 1.305681325969319 -1.5707963267948966" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_2" />
  </joint>
  <link name="r_hand_ring_skin_3" />
  <joint name="r_hand_ring_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.003299999999999987 -0.004081941248315901 -0.03776668456986537" rpy="3.1415926535897927 1.5049109781350702 1.5707963267948974" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_3" />
  </joint>
  <link name="r_hand_ring_skin_4" />
  <joint name="r_hand_ring_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276352 -0.0011923209501843446 -0.03799999999179421" rpy="-3.1415926295995895 1.2994442254243346 2.777155565437974" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_4" />
  </joint>
  <link name="r_hand_ring_skin_5" />
  <joint name="r_hand_ring_skin_5_fixed_joint" type="fixed">
    <origin xyz="-1.214306433183765e-17 -0.0034840924374092974 -0.03982136609465514" rpy="3.141592653589793 1.0887513366805477 1.570796326794897" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_5" />
  </joint>
  <link name="r_hand_ring_skin_6" />
  <joint name="r_hand_ring_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.0018288020063398913 -0.04176963439156578" rpy="-3.141592645661621 0.7788155932536848 2.53206776215024" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_6" />
  </joint>
  <link name="r_hand_ring_skin_7" />
  <joint name="r_hand_ring_skin_7_fixed_joint" type="fixed">
    <origin xyz="3.469446951953614e-18 -2.901849620998431e-4 -0.04325964090988388" rpy="-3.141592653586272 0.6209480251844615 1.5712124826341647" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_7" />
  </joint>
  <link name="r_hand_ring_skin_8" />
  <joint name="r_hand_ring_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999956 -0.0018288020063398913 -0.04176963439156589" rpy="3.141592645661621 0.7788155932536843 0.6095248914395535" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_8" />
  </joint>
  <link name="r_hand_ring_skin_9" />
  <joint name="r_hand_ring_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.0059295259422763695 -0.0011923209501843723 -0.03799999999179421" rpy="3.141592629599589 1.2994442254243332 0.36443708815181947" />
    <parent link="r_hand_ring_2" />
    <child link="r_hand_ring_skin_9" />
  </joint>
  <link name="r_sole" />
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0.05963 -1.3877787807814457e-17 -0.02429999999999999" rpy="0 3.1371750050201436e-30 0" />
    <parent link="r_foot_rear" />
    <child link="r_sole" />
  </joint>
  <link name="r_hand_thumb_skin_0" />
  <joint name="r_hand_thumb_skin_0_fixed_joint" type="fixed">
    <origin xyz="-5.551115123125783e-17 -0.002433587294553591 -0.026405457778889127" rpy="2.765053092553465e-15 -1.22250559866914 1.5707963267948857" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_0" />
  </joint>
  <link name="r_hand_thumb_skin_1" />
  <joint name="r_hand_thumb_skin_1_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999696 -0.0031308168507089285 -0.02828041800528714" rpy="3.1415926535897922 -0.6108652381980179 -1.5707963267949114" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_1" />
  </joint>
  <link name="r_hand_thumb_skin_10" />
  <joint name="r_hand_thumb_skin_10_fixed_joint" type="fixed">
    <origin xyz="-0.003300000000000053 -0.004081610224715565 -0.032766684597958284" rpy="3.141592653589779 -1.5049109712529725 -1.570796326794926" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_10" />
  </joint>
  <link name="r_hand_thumb_skin_11" />
  <joint name="r_hand_thumb_skin_11_fixed_joint" type="fixed">
    <origin xyz="-0.003300000000000053 -0.0031308168507090395 -0.02828041800528719" rpy="2.908401871442372e-15 -1.2200949024613812 1.5707963267948855" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_11" />
  </joint>
  <link name="r_hand_thumb_skin_2" />
  <joint name="r_hand_thumb_skin_2_fixed_joint" type="fixed">
    <origin xyz="0 -0.0037579108898970204 -0.03019204940845916" rpy="3.389732024708853e-15 -1.3056813328515338 1.5707963267948863" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_2" />
  </joint>
  <link name="r_hand_thumb_skin_3" />
  <joint name="r_hand_thumb_skin_3_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.004081610224715454 -0.032766684597958305" rpy="3.1415926535897922 -0.6108652381980177 -1.5707963267949112" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_3" />
  </joint>
  <link name="r_hand_thumb_skin_4" />
  <joint name="r_hand_thumb_skin_4_fixed_joint" type="fixed">
    <origin xyz="0.005929525942276387 -0.0011919899249781263 -0.03300000000000026" rpy="1.5707963267948817 -1.507507552842365 -1.5707963267949265" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_4" />
  </joint>
  <link name="r_hand_thumb_skin_5" />
  <joint name="r_hand_thumb_skin_5_fixed_joint" type="fixed">
    <origin xyz="-5.551115123125783e-17 -0.003483761399668245 -0.034821366118633644" rpy="3.1415926535897913 -1.088751329798369 -1.5707963267949128" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_5" />
  </joint>
  <link name="r_hand_thumb_skin_6" />
  <joint name="r_hand_thumb_skin_6_fixed_joint" type="fixed">
    <origin xyz="0.0032999999999999974 -0.0018284709551903977 -0.036769634404152235" rpy="-1.3861080081060772e-15 -0.7657426207446857 -1.5707963267949117" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_6" />
  </joint>
  <link name="r_hand_thumb_skin_7" />
  <joint name="r_hand_thumb_skin_7_fixed_joint" type="fixed">
    <origin xyz="-2.7755575615628914e-17 -2.898539006959133e-4 -0.038259640911881256" rpy="-3.1415628661866624 -0.6209480176820894 -1.570431369087355" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_7" />
  </joint>
  <link name="r_hand_thumb_skin_8" />
  <joint name="r_hand_thumb_skin_8_fixed_joint" type="fixed">
    <origin xyz="-0.0032999999999999974 -0.0018284709551905087 -0.03676963440415227" rpy="3.071469774250236 -0.7763161153414891 -2.432155392931655" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_8" />
  </joint>
  <link name="r_hand_thumb_skin_9" />
  <joint name="r_hand_thumb_skin_9_fixed_joint" type="fixed">
    <origin xyz="-0.005929525942276387 -0.0011919899249783206 -0.03300000000000024" rpy="2.9258803249384773 -1.2928372753400146 -2.553113197096302" />
    <parent link="r_hand_thumb_3" />
    <child link="r_hand_thumb_skin_9" />
  </joint>
  <sensor name="l_arm_ft" type="force_torque">
    <parent joint="l_arm_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="3.14159 1.94289e-16 -1.5708 " xyz="-3.46945e-18 0 0" />
  </sensor>
  <sensor name="l_foot_front_ft" type="force_torque">
    <parent joint="l_foot_front_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>parent_to_child</measure_direction>
    </force_torque>
    <origin rpy="1.25667e-16 2.20112e-17 -2.0944 " xyz="0 0 0" />
  </sensor>
  <sensor name="l_foot_rear_ft" type="force_torque">
    <parent joint="l_foot_rear_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>parent_to_child</measure_direction>
    </force_torque>
    <origin rpy="1.25667e-16 2.20112e-17 -2.0944 " xyz="0 0 0" />
  </sensor>
  <sensor name="l_leg_ft" type="force_torque">
    <parent joint="l_leg_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="3.14159 -2.02132e-15 2.61799 " xyz="5.20417e-18 0 0" />
  </sensor>
  <sensor name="r_arm_ft" type="force_torque">
    <parent joint="r_arm_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="-3.14159 -2.77556e-17 1.5708 " xyz="0 0 0" />
  </sensor>
  <sensor name="r_foot_front_ft" type="force_torque">
    <parent joint="r_foot_front_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>parent_to_child</measure_direction>
    </force_torque>
    <origin rpy="-1.0903e-16 -1.44222e-16 -2.0944 " xyz="0 1.38778e-17 1.11022e-16" />
  </sensor>
  <sensor name="r_foot_rear_ft" type="force_torque">
    <parent joint="r_foot_rear_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>parent_to_child</measure_direction>
    </force_torque>
    <origin rpy="-1.0903e-16 -1.44222e-16 -2.0944 " xyz="3.46945e-18 0 0" />
  </sensor>
  <sensor name="r_leg_ft" type="force_torque">
    <parent joint="r_leg_ft_sensor" />
    <force_torque>
      <frame>sensor</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
    <origin rpy="3.14159 2.98881e-16 -2.61799 " xyz="1.21431e-17 2.77556e-17 5.55112e-17" />
  </sensor>
  <link name="waist_imu_0" />
  <joint name="waist_imu_0_fixed_joint" type="fixed">
    <origin xyz="0.0606 -0.00639428 0.01745" rpy="1.5708 -0.000105208 -1.5708" />
    <parent link="torso_1" />
    <child link="waist_imu_0" />
    <dynamics damping="0.1" />
  </joint>
  <link name="base_link" />
  <joint name="base_link_fixed_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 0 0" />
    <parent link="root_link" />
    <child link="base_link" />
  </joint>
</robot>
