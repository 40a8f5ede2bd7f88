# The RRP course report, sec. 6.5 (figure 21): operational-space inverse dynamics on the RRP
# robot,
#   tau = J^T (Lambda a* + eta),   a* = a_d + KD (v_d - v) + KP (p_d - p),
# for the position of the end effector 'tool' (task: position). The report writes a 6-D task with
# 6 gains, but a 6-D pose task on a 3-joint arm is singular (J is 6x3; Lambda = (J B^-1 J^T)^-1
# does not exist): the arm controls its 3-D position, and its orientation follows from q1 + q2.
# With 3 task rows and 3 joints there is no null space (the posture task has nothing to act on).
# Reference: the Cartesian path through the positions of the report's sec. 6.2 via points under OUR
# model (configs/models/rrp/README.md), base frame, arriving at t = 0, 1.5, 3, 5 s:
#   q = (pi/4, -pi/6,  0.1) -> p = ( 0.73992, -0.3, 0.95708) m
#   q = (pi/2,  pi/4, -0.3) -> p = (-0.28284,  0.1, 1.28284) m
#   q = (pi/6, -pi/3,  0.1) -> p = ( 0.77942, -0.3, 0.55)    m
#   q = (pi/4, -pi/6,  0.2) -> p = ( 0.73992, -0.4, 0.95708) m
# straight lines between them, a quintic in the path parameter per segment (at rest at each via
# point). The orientations given are the via points' (unused by task: position). The arm keeps
# its elbow branch (q2 < 0) all along, so it reaches the second via point's position with
# q2 = -pi/4, not the via point's q2 = pi/4: only positions are tracked.
# Gains: the report's first three rows, KP = diag(900, 3000, 1600) 1/s^2, KD = diag(49, 100, 160)
# 1/s, are for its frame-0 coordinates (x0, y0, z0); frame 0 is Tz(d0) Rx(pi/2) from our base
# (base x = x0, base y = -z0, base z = y0), so per base axis x y z:
#   KP = diag(900, 1600, 3000),  KD = diag(49, 160, 100).
# The robot starts at rest on the first via point. actuators.limits clamps to the model's effort
# limits (100, 50, 200).
# Run and plot (from the repository root):
#   build/bin/ganglion run configs/rrp/opspace_inverse_dynamics.yaml --deterministic --duration 6
#   build/bin/ganglion plot out/rrp/opspace_inverse_dynamics.csv
# Expected: the end effector follows the path and rests on the last via point (the report's
# figure 21).
ganglion: 1
plugins: [ganglion_mujoco, ganglion_controllers, ganglion_planners, ganglion_kinematics,
          ganglion_actuators]
threads:
  control: {rate_hz: 1000}
components:
  robot:
    type: mujoco.robot
    params:
      model: ../models/rrp/rrp_scene.xml
      joints: [joint1, joint2, joint3]
      initial_position: [0.7853981633974483, -0.5235987755982988, 0.1]
  reference:
    type: planners.cartesian_path
    params:
      profile: quintic
      positions: [0.73992372110890114, -0.30000000000000004, 0.95708100863428203,
                  -0.28284271247461895, 0.099999999999999978, 1.2828427124746191,
                  0.77942286340599487, -0.30000000000000004, 0.55000000000000004,
                  0.73992372110890114, -0.40000000000000002, 0.95708100863428203]
      orientations: [0.70105738464997791, 0.7010573846499778, -0.092295955641257255, 0.092295955641257282,
                     0.27059805007309856, 0.27059805007309851, -0.65328148243818818, 0.65328148243818829,
                     0.68301270189221941, 0.6830127018922193, 0.1830127018922193, -0.18301270189221933,
                     0.70105738464997791, 0.7010573846499778, -0.092295955641257255, 0.092295955641257282]
      times: [0, 1.5, 3, 5]
  fk:
    type: kinematics.fk
    params: {model: ../models/rrp/rrp.urdf, frame: tool}
  controller:
    type: controllers.opspace_inverse_dynamics
    params:
      model: ../models/rrp/rrp.urdf
      frame: tool
      task: position
      kp: [900, 1600, 3000]
      kd: [49, 160, 100]
  limits:
    type: actuators.limits
    params: {model: ../models/rrp/rrp.urdf}
connections:
  - robot.state -> controller.state
  - robot.state -> fk.state
  - reference.reference -> controller.reference
  - controller.effort -> limits.command
  - robot.state -> limits.state
  - limits.effort -> robot.effort
record:
  file: out/rrp/opspace_inverse_dynamics.csv
  rate_hz: 100
  ports: [robot.state, fk.pose, reference.reference, controller.effort, limits.effort]
