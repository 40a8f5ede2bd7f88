<!-- The Panda (panda.xml, included unchanged) on a floor: the scene mujoco.robot simulates.
     Timestep 1 ms. The floor (collision bit 1) is for reference and for objects added later: the
     robot's only geom, the massless sphere flange_tip (bit 2), does not collide with it, and the
     links carry no geometry, so no contact disturbs a motion. The force/torque sensor pair
     flange_force / flange_torque sits at the flange (site 'flange' of the massless body
     panda_link8, 0.107 m along z of link 7): with nothing attached it reads zero. Keyframe
     'ready': Franka's ready pose (for mujoco.robot's initial_keyframe). Units: m, rad, kg, s. -->
<mujoco model="panda_scene">
  <include file="panda.xml"/>
  <option timestep="0.001"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" contype="1" conaffinity="1"/>
  </worldbody>
  <keyframe>
    <!-- Franka's "ready" pose: q = (0, -pi/4, 0, -3 pi/4, 0, pi/2, pi/4), at rest. -->
    <key name="ready" qpos="0 -0.78539816339744828 0 -2.3561944901923448 0 1.5707963267948966 0.78539816339744828"/>
  </keyframe>
  <sensor>
    <force name="flange_force" site="flange"/>
    <torque name="flange_torque" site="flange"/>
  </sensor>
</mujoco>
