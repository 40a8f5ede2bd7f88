# The RRP course report, sec. 6.2 (figure 10): joint-space inverse dynamics (computed torque)
# on the RRP robot,
#   tau = B(q) y + C(q, qdot) qdot + g(q),   y = qdd_d + KD (qdot_d - qdot) + KP (q_d - q),
# through the report's via points (its table is transposed: one column per time):
#   t = 0 s:   q = (pi/4, -pi/6,  0.1)
#   t = 1.5 s: q = (pi/2,  pi/4, -0.3)
#   t = 3 s:   q = (pi/6, -pi/3,  0.1)
#   t = 5 s:   q = (pi/4, -pi/6,  0.2)
# KP = diag(240, 240, 200), KD = diag(20, 10, 21), used as the report uses them in its scheme: gains
# of the auxiliary acceleration y, 1/s^2 and 1/s (controllers.computed_torque takes acceleration
# gains), so each joint's error obeys e'' + KD e' + KP e = 0 (joint 2: zeta = 10 / (2 sqrt 240)
# = 0.32, underdamped, but an exact model leaves nothing to correct). The report does not say how it
# interpolates; here a quintic per segment, at rest at every via point. The robot starts at rest
# on the first via point. MuJoCo simulates configs/models/rrp/rrp_scene.xml (1 ms steps); the
# controller's model rrp.urdf is the same robot, so the tracking error stays tiny.
# actuators.limits clamps to the model's effort limits (100, 50, 200): never reached here.
# Run and plot (from the repository root):
#   build/bin/ganglion run configs/rrp/inverse_dynamics.yaml --deterministic --duration 6
#   build/bin/ganglion plot out/rrp/inverse_dynamics.csv
# Expected: q follows the reference through the via points (the report's figure 10).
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
      initial_position: [0.7853981633974483, -0.5235987755982988, 0.1]
  reference:
    type: planners.joint_trajectory
    params:
      model: ../models/rrp/rrp.urdf
      profile: quintic
      waypoints: [0.7853981633974483, -0.5235987755982988, 0.1,
                  1.5707963267948966, 0.7853981633974483, -0.3,
                  0.5235987755982988, -1.0471975511965976, 0.1,
                  0.7853981633974483, -0.5235987755982988, 0.2]
      times: [0, 1.5, 3, 5]
  controller:
    type: controllers.computed_torque
    params:
      model: ../models/rrp/rrp.urdf
      kp: [240, 240, 200]
      kd: [20, 10, 21]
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
  file: out/rrp/inverse_dynamics.csv
  rate_hz: 100
  ports: [robot.state, reference.reference, controller.effort, limits.effort]
