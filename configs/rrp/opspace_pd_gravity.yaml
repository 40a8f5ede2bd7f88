# The RRP course report, sec. 6.4 (figure 19): operational-space PD control with gravity
# compensation on the RRP robot,   tau = J^T(q) (KP e + KD (v_d - J qdot)) + g(q),
# e = (p_d - p; log(R_d R^T)), J the geometric Jacobian of the end effector 'tool', base axes.
# Goal: the pose of q_d = (pi/3, -pi/2, -0.1) under OUR model (configs/models/rrp/README.md:
# d0 0.5, a1 0.5, a2 0.4, l3 0.2 m): p_d = (0.59641, -0.1, 0.73301) m in the base frame, i.e.
# (x0, y0, z0) = (0.59641, 0.23301, 0.1) in the report's frame 0, R_d = Rx(pi/2) Rz(q1 + q2 = -pi/6).
# The report's chi_d = (0.4, 0.2, 0.3, 0, 0, -0.6) belongs to its own (unstated) dimensions and
# does not apply. A step at t = 0: the reference is the constant goal (a path of two equal
# waypoints).
# Gains: the report's KP = diag(1700, 3000, 1600, 100, 1, 4), KD = diag(150, 180, 160, 19, 0, 8)
# are written for its task coordinates in frame 0 (its chi_d: z0 = l3 + d3, rotation about z0).
# Frame 0 is Tz(d0) Rx(pi/2) from our base, so base x = x0, base y = -z0, base z = y0 (and
# likewise for rotations); the diagonal gains, per axis, move with their axes:
#   KP = diag(1700, 1600, 3000, 100, 4, 1),  KD = diag(150, 160, 180, 19, 8, 0)  (base x y z rx ry rz)
# N/m and N*m/rad; N*s/m and N*m*s/rad. The arm's orientation only turns about base -y (all joint
# axes), so the rx and rz rows of J are zero: those gains act on errors that stay zero and add no
# torque; the goal is a pose the arm can take, so the orientation rows do not fight the position
# rows (task: pose, all six of the report's gains).
# The robot starts at rest at q0 = (pi/4, -pi/6, 0.1) (sec. 6.2's first via point): the same
# elbow branch as q_d (q2 < 0), away from the stretched singularity q2 = 0 of q = 0. The step is
# large for these stiffnesses (KP e ~ 700 N at the start): actuators.limits clamps the efforts to
# the model's limits (100, 50, 200) for the first ~20 ms (docs/experiments/rrp.md).
# Run and plot (from the repository root):
#   build/bin/ganglion run configs/rrp/opspace_pd_gravity.yaml --deterministic --duration 5
#   build/bin/ganglion plot out/rrp/opspace_pd_gravity.csv
# Expected: the end effector converges to the goal pose (the report's figure 19).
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
      positions: [0.59641016151377557, -0.1, 0.73301270189221923,
                  0.59641016151377557, -0.1, 0.73301270189221923]
      orientations: [0.68301270189221941, 0.6830127018922193, 0.18301270189221933, -0.18301270189221935,
                     0.68301270189221941, 0.6830127018922193, 0.18301270189221933, -0.18301270189221935]
      times: [0, 1]
  fk:
    type: kinematics.fk
    params: {model: ../models/rrp/rrp.urdf, frame: tool}
  controller:
    type: controllers.opspace_pd_gravity
    params:
      model: ../models/rrp/rrp.urdf
      frame: tool
      task: pose
      kp: [1700, 1600, 3000, 100, 4, 1]
      kd: [150, 160, 180, 19, 8, 0]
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
  file: out/rrp/opspace_pd_gravity.csv
  rate_hz: 100
  ports: [robot.state, fk.pose, reference.reference, controller.effort, limits.effort]
