<mujoco model="ergocub_sn001 scene">
  <!-- The robot on its pole (root_link welded to the world) above the floor. -->
  <include file="ergocub_sn001.xml"/>

  <statistic center="0.1 0 0.55" extent="1.0"/>
  <!-- Room for 700 constraint rows  and 200 contacts; MuJoCo sizes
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
</mujoco>
