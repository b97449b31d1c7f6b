<mujoco model="icub crawling scene">
  <!-- Free-floating iCub on hands and knees on the floor (thesis Fig. 4.5, crawling): the scene of
       scene_floating.xml with a keyframe "crawl" that puts the robot about 5 mm above the floor in
       that posture: torso pitched forward by 65 degrees, arms vertical (shoulder pitch -1.134 rad),
       elbows nearly straight (0.3 rad), thighs leaning back by about 25 degrees (hip pitch 0.7 rad)
       and shanks raised toward the feet (knee -1.6 rad), so that only the hands and the knees (the
       thighs' ends) touch. About 60 % of the weight rests on the knees. -->
  <include file="icub_floating.xml"/>

  <statistic center="0 0 0.5" extent="1.2"/>
  <!-- Room for 700 constraint rows (the standing robot needs 73) and 200 contacts; MuJoCo sizes
       its stack from njmax (about 5 njmax^2 numbers, zeroed whenever mjData is made). -->
  <size njmax="700" nconmax="200"/>
  <visual>
    <global offwidth="1920" offheight="1080" azimuth="150" elevation="-20"/>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <!-- Software OpenGL (llvmpipe): no multisampling, 16 slices per round surface instead of 28
         (about 1.3x the frame rate, no visible difference at 640 x 480). -->
    <quality shadowsize="1024" offsamples="0" numslices="16" numstacks="8"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
      markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0"/>
  </asset>

  <worldbody>
    <light pos="0 0 2.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" size="0 0 0.05" type="plane" material="groundplane"/>
  </worldbody>

  <keyframe>
    <!-- free joint (position, quaternion w x y z), then the joints in the model's order: left leg, right leg,
         torso, left arm, neck, right arm. -->
    <key name="crawl" qpos="0 0 0.305 0 0.5373 0 0.8434
                            0.7 0.15 0 -1.6 0.35 0   0.7 0.15 0 -1.6 0.35 0
                            0 0 0
                            -1.134 0.2 0 0.3 0 0 0
                            -0.4 0 0
                            -1.134 0.2 0 0.3 0 0 0"/>
  </keyframe>
</mujoco>
