# The RRP course report, sec. 6.1 (figure 8): joint-space PD control with gravity compensation on
# the RRP robot when q_d is not constant,
#   tau = KP (q_d - q) + KD (qdot_d - qdot) + g(q),
#   KP = diag(250, 240, 200) N*m/rad, N*m/rad, N/m;  KD = diag(25, 10, 21) N*m*s/rad, ..., N*s/m,
# with q_d(t) the trajectory of sec. 6.2 (inverse_dynamics.yaml: quintics through the via points
# (pi/4, -pi/6, 0.1), (pi/2, pi/4, -0.3), (pi/6, -pi/3, 0.1), (pi/4, -pi/6, 0.2) at t = 0, 1.5,
# 3, 5 s, at rest at each). The report does not give its moving q_d; this one lets figure 8 be set
# beside figure 10. PD + g has no feed-forward of B(q) qdd_d + C qdot_d, so it lags the moving
# reference and catches up when it stops. The robot starts at rest on the first via point.
# actuators.limits clamps to the model's effort limits (100, 50, 200): never reached here.
# Run and plot (from the repository root):
#   build/bin/ganglion run configs/rrp/pd_gravity_moving.yaml --deterministic --duration 6
#   build/bin/ganglion plot out/rrp/pd_gravity_moving.csv
# Expected: q follows q_d with a visible error while it moves (the report's figure 8).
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
  file: out/rrp/pd_gravity_moving.csv
  rate_hz: 100
  ports: [robot.state, reference.reference, controller.effort, limits.effort]
