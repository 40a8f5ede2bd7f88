<!-- Franka Emika Panda as MJCF, written for ganglion to match panda.urdf exactly: the same
     modified-DH link frames (body i = DH frame i; pos = (a, -sin(alpha) d, cos(alpha) d),
     quat = (cos(alpha/2), sin(alpha/2), 0, 0), w first) and the inertias of Gaz et al. 2019
     (centre of mass in the link frame; the inertia about it as principal moments and the
     principal axes' orientation, computed in double precision from the published full tensor,
     because MuJoCo 2.2's own diagonalisation of fullinertia is only good to ~1e-8). A dynamics
     oracle for the tests: armature, damping and frictionloss are 0, gravity 9.81 m/s^2
     along -z. The links carry no geometry. The flange (0.107 m along z of link 7) is the
     massless body panda_link8 with the site 'flange' (for a force/torque sensor, see
     panda_scene.xml) and the massless sphere flange_tip (radius 0.02 m, collision bit 2), the
     robot's only geom: neither changes the dynamics. Units: m, rad, kg, kg*m^2. -->
<mujoco model="panda">
  <compiler angle="radian" balanceinertia="false"/>
  <option gravity="0 0 -9.81" timestep="0.001"/>
  <default>
    <joint armature="0" damping="0" frictionloss="0" limited="true"/>
  </default>
  <worldbody>
    <body name="panda_link1" pos="0 0 0.33300000000000002" quat="1 0 0 0">
      <joint name="panda_joint1" type="hinge" axis="0 0 1" range="-2.8973 2.8973"/>
      <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684" quat="-0.49386953843305753 -0.50121769234226787 0.5124129327531679 -0.49224657463339222" diaginertia="0.0085245562775429148 0.70343542923385682 0.70713701448860111"/>
      <body name="panda_link2" pos="0 0 0" quat="0.70710678118654757 -0.70710678118654746 0 0">
        <joint name="panda_joint2" type="hinge" axis="0 0 1" range="-1.7628 1.7628"/>
        <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926" quat="-0.20580509425502763 0.95345790472118985 0.032029992774809904 -0.21802836206834003" diaginertia="0.002734250497989513 0.028300106936833842 0.03103264256517662"/>
        <body name="panda_link3" pos="0 -0.316 0" quat="0.70710678118654757 0.70710678118654746 0 0">
          <joint name="panda_joint3" type="hinge" axis="0 0 1" range="-2.8973 2.8973"/>
          <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604" quat="-0.49378178099677855 0.64687682862998674 0.50337486044500412 0.29041981889883661" diaginertia="0.0012463544407238223 0.041479257270665607 0.041501388288610566"/>
          <body name="panda_link4" pos="0.082500000000000004 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
            <joint name="panda_joint4" type="hinge" axis="0 0 1" range="-3.0718 -0.0698"/>
            <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895" quat="0.52805582516622607 -0.0040275810074820641 0.39200371233842191 0.75330864432325484" diaginertia="0.010620083333833182 0.028148276242039767 0.034959640424127046"/>
            <body name="panda_link5" pos="-0.082500000000000004 0.38400000000000001 0" quat="0.70710678118654757 -0.70710678118654746 0 0">
              <joint name="panda_joint5" type="hinge" axis="0 0 1" range="-2.8973 2.8973"/>
              <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946" quat="0.091104973424404587 -0.6472817253524108 0.10835180238847335 0.74899007921421368" diaginertia="0.0080343704726079899 0.02885309126066157 0.036762538266730434"/>
              <body name="panda_link6" pos="0 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
                <joint name="panda_joint6" type="hinge" axis="0 0 1" range="-0.0175 3.7525"/>
                <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555" quat="0.98386767765031324 -0.091781101746886543 -0.14478662523995414 -0.051161072982610967" diaginertia="0.0015978650692349983 0.0043103737041972467 0.0058427612265677586"/>
                <body name="panda_link7" pos="0.087999999999999995 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
                  <joint name="panda_joint7" type="hinge" axis="0 0 1" range="-2.8973 2.8973"/>
                  <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522" quat="0.7539865750842355 -0.091860790197955969 -0.6502405492065817 0.015908110650689776" diaginertia="0.00451802998091931 0.010105477144356223 0.01273449287472448"/>
                  <body name="panda_link8" pos="0 0 0.107">
                    <site name="flange" size="0.01"/>
                    <geom name="flange_tip" type="sphere" size="0.02" mass="0" contype="2" conaffinity="2"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
