<!-- The fixed-base iCub without gravity, for checking control laws against closed-form error
     dynamics (tests only). -->
<mujoco model="icub_zero_gravity">
  <include file="../../models/icub_mjcf/icub.xml"/>
  <option gravity="0 0 0"/>
</mujoco>
