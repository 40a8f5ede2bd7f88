# The RRP course report, sec. 6.1 (figure 5): joint-space PD control with gravity compensation on
# the RRP robot,
#   tau = KP (q_d - q) - KD qdot + g(q),   q_d = (pi/4, -pi/6, -0.3),
#   KP = diag(250, 240, 200) N*m/rad, N*m/rad, N/m;  KD = diag(25, 10, 21) N*m*s/rad, ..., N*s/m.
# The robot starts at rest at q = 0 (the model's neutral pose: the arm stretched horizontally
# along world x, the prismatic joint at mid-range); q_d is a step at t = 0. MuJoCo simulates the
# scene configs/models/rrp/rrp_scene.xml (1 ms steps); the controller's model is rrp.urdf (the
# same robot). actuators.limits clamps the efforts to the model's limits (100, 50, 200): the
# first 10 to 40 ms of the step saturate joints 1 and 2 (docs/experiments/rrp.md).
# q_d's q3 = -0.3 m is the end of the prismatic joint's range (rrp.xml): q3's overshoot (9 mm
# for the linear response, zeta = 0.74) is caught by MuJoCo's soft joint stop at 2 mm past it.
# Run and plot (from the repository root):
#   build/bin/ganglion run configs/rrp/pd_gravity.yaml --deterministic --duration 5
#   build/bin/ganglion plot out/rrp/pd_gravity.csv
# Expected: q converges to q_d (the report's figure 5).
ganglion: 1
plugins: [ganglion_mujoco, ganglion_controllers, ganglion_planners, ganglion_actuators]
threads:
  control: {rate_hz: 1000}
components:
  robot:
    type: mujoco.robot
    params:
      model: ../models/rrp/rrp_scene.xml
      joints: [joint1, joint2, joint3]
      initial_position: [0, 0, 0]
  reference:
    type: planners.step
    params: {initial: [0, 0, 0], final: [0.7853981633974483, -0.5235987755982988, -0.3], step_time: 0}
  controller:
    type: controllers.pd_gravity
    params:
      model: ../models/rrp/rrp.urdf
      kp: [250, 240, 200]
      kd: [25, 10, 21]
      gravity: measured
  limits:
    type: actuators.limits
    params: {model: ../models/rrp/rrp.urdf}
connections:
  - robot.state -> controller.state
  - reference.reference -> controller.reference
  - controller.effort -> limits.command
  - robot.state -> limits.state
  - limits.effort -> robot.effort
record:
  file: out/rrp/pd_gravity.csv
  rate_hz: 100
  ports: [robot.state, reference.reference, controller.effort, limits.effort]
