<mujoco model="icub scene with a table">
  <!-- scene.xml (iCub on its pole) and a table under the left hand, its top at 0.70 m: lowering
       the hand onto it (shoulder pitch -0.6 rad, then the elbow from 0.8 rad) brings the palm down
       nearly vertically (thesis Fig. 6.4). It is beside the legs, so the video still shows them. -->
  <include file="scene.xml"/>

  <asset>
    <material name="table" rgba="0.55 0.4 0.25 1"/>
  </asset>

  <worldbody>
    <body name="table" pos="0.35 0.19 0.33">
      <geom name="table_top" type="box" size="0.10 0.11 0.33" material="table"/>
    </body>
  </worldbody>
</mujoco>
