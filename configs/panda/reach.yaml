# The Panda reaching a Cartesian goal in MuJoCo with operational-space inverse
# dynamics (Khatib 1987, Khatib 1995) and a dynamically consistent null-space
# posture task:
#   tau = J^T (Lambda a* + eta) + P (M (kp_n (q_p - q) - kd_n qdot) + h),
#   a* = a_d + kd (v_d - v) + kp e,   P = I - J^T Jbar^T.
# From Franka's ready pose the flange (0.307, 0, 0.590) m moves in a straight line
# to (0.45, 0.20, 0.45) m while turning 0.4 rad about world z and 0.25 rad about
# world x (quaternion slerp), on a quintic time scaling of 3 s. Task gains: a
# critically damped 10 rad/s error dynamics (kp = wn^2 = 100, kd = 2 wn = 20);
# the posture task holds the ready pose in the null space (wn = 5 rad/s).
#   build/bin/ganglion run configs/panda/reach.yaml --deterministic --duration 4
#   build/bin/ganglion plot out/panda/reach.csv
ganglion: 1
plugins: [ganglion_mujoco, ganglion_kinematics, ganglion_planners, ganglion_controllers,
          ganglion_actuators]
threads:
  control: {rate_hz: 1000}
components:
  robot:
    type: mujoco.robot
    params: {model: ../models/panda/panda_scene.xml, initial_keyframe: ready}
  fk:
    type: kinematics.fk
    params: {model: ../models/panda/panda.urdf, frame: flange}
  planner:
    type: planners.cartesian_path
    params:
      profile: quintic
      positions: [0.45, 0.20, 0.45]
      orientations: [-0.103409711, 0.9738329945, -0.1900144988, -0.06964352679]
      times: [3.0]
  controller:
    type: controllers.opspace_inverse_dynamics
    params:
      model: ../models/panda/panda.urdf
      frame: flange
      task: pose
      kp: [100, 100, 100, 100, 100, 100]
      kd: [20, 20, 20, 20, 20, 20]
      posture: [0, -0.785398163, 0, -2.35619449, 0, 1.570796327, 0.785398163]
      posture_kp: 25
      posture_kd: 10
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
  - robot.state -> fk.state
  - fk.pose -> planner.pose
  - robot.state -> controller.state
  - planner.reference -> controller.reference
  - controller.effort -> limits.command
  - robot.state -> limits.state
  - limits.effort -> robot.effort
record:
  file: out/panda-reach/reach.csv
  rate_hz: 250
  ports: [robot.state, fk.pose, planner.reference, controller.effort, limits.effort]
