# The RRP robot in MuJoCo (gravity off) under a joint PD law towards a step:
# the plugin test's graph. kd = 2 zeta sqrt(kp I) with I <= 1.6 kg*m^2: zeta >= 0.8.
ganglion: 1
plugins: [ganglion_mujoco, ganglion_controllers, ganglion_planners]
threads:
  control: {rate_hz: 1000}
components:
  robot:
    type: mujoco.robot
    params:
      model: ../../../../configs/models/rrp/rrp_scene.xml
      joints: [joint1, joint2, joint3]
      gravity: [0, 0, 0]
      initial_position: [0, 0, 0.1]
  pd:
    type: controllers.pd
    params: {kp: [100, 100, 100], kd: [20, 20, 20]}
  reference:
    type: planners.step
    params: {initial: [0, 0, 0.1], final: [0.5, -0.3, 0.2], step_time: 0.0}
connections:
  - robot.state -> pd.state
  - reference.reference -> pd.reference
  - pd.effort -> robot.effort
