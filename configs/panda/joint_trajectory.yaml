# The Panda following a joint-space quintic trajectory in MuJoCo under computed
# torque (model-based control, Siciliano et al. 2009, ch. 8; the RRP course report, sec. 6.2):
#   tau = M(q) (qddot_d + kd (qdot_d - qdot) + kp (q_d - q)) + C(q, qdot) qdot + g(q),
# one RNEA call with the auxiliary acceleration. The error dynamics are
# e'' + kd e' + kp e = 0: kp = wn^2 = 400, kd = 2 wn = 40 (critical, wn = 20 rad/s).
# From the ready pose through two via points and back, rest at each (2 s apart).
#   build/bin/ganglion run configs/panda/joint_trajectory.yaml --deterministic --duration 7
#   build/bin/ganglion plot out/panda/joint_trajectory.csv
ganglion: 1
plugins: [ganglion_mujoco, ganglion_planners, ganglion_controllers, ganglion_actuators]
threads:
  control: {rate_hz: 1000}
components:
  robot:
    type: mujoco.robot
    params: {model: ../models/panda/panda_scene.xml, initial_keyframe: ready}
  planner:
    type: planners.joint_trajectory
    params:
      profile: quintic
      model: ../models/panda/panda.urdf
      waypoints: [0, -0.785398163, 0, -2.35619449, 0, 1.570796327, 0.785398163,
                  0.8, -0.3, -0.5, -1.8, 0.6, 2.2, 1.4,
                  -0.6, 0.2, 0.4, -2.6, -0.5, 1.2, -0.2,
                  0, -0.785398163, 0, -2.35619449, 0, 1.570796327, 0.785398163]
      times: [0, 2, 4, 6]
  controller:
    type: controllers.computed_torque
    params:
      model: ../models/panda/panda.urdf
      kp: [400, 400, 400, 400, 400, 400, 400]
      kd: [40, 40, 40, 40, 40, 40, 40]
  limits:
    type: actuators.limits
    # After a trip: g(q) + hold_kp (q_trip - q) - hold_kd qdot, holding where it tripped.
    # Gains per joint from the ready pose's M_ii for wn = 20 rad/s, critically damped
    # (kp = wn^2 M_ii, kd = 2 wn M_ii); kd dt / M_ii = 0.04, far inside the explicit
    # damping limit of 2 at 1 kHz (the wrist's M_77 is only 0.005 kg*m^2).
    params:
      model: ../models/panda/panda.urdf
      hold_kp: [180, 580, 350, 320, 11, 13, 2]
      hold_kd: [18, 58, 35, 32, 1.1, 1.3, 0.2]
connections:
  - robot.state -> controller.state
  - planner.reference -> controller.reference
  - controller.effort -> limits.command
  - robot.state -> limits.state
  - limits.effort -> robot.effort
record:
  file: out/panda/joint_trajectory.csv
  rate_hz: 250
  ports: [robot.state, planner.reference, limits.effort]
