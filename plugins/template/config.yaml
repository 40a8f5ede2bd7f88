# The template's graph: the RRP arm of configs/models/rrp, simulated by MuJoCo, starts stretched
# out horizontally at q = 0 and is pulled to a posture by controllers.my_spring_damper (with
# gravity compensation from the arm's URDF); actuators.limits clamps the efforts to the model's
# limits and holds the arm if the controller faults. From this folder, with the plugin built in
# ./build (README.md):
#   ganglion run config.yaml --plugin-path build --deterministic --duration 3 \
#       --record robot.state=state.csv
#   ganglion plot state.csv
# Model paths are relative to this file and point into the ganglion source tree: in a copy of
# this folder elsewhere, point them at that tree's configs/models or at your robot's files.
ganglion: 1
plugins: [ganglion_mujoco, ganglion_actuators, my_controllers]
threads:
  control: {rate_hz: 1000}  # = the scene's 1 ms timestep
components:
  robot:
    type: mujoco.robot
    params:
      model: ../../configs/models/rrp/rrp_scene.xml
      joints: [joint1, joint2, joint3]  # in the URDF's joint order
  controller:
    type: controllers.my_spring_damper
    params:
      model: ../../configs/models/rrp/rrp.urdf
      stiffness: 100
      damping: 20
      posture: [0.6, -0.8, 0.1]
  limits:
    type: actuators.limits
    params: {model: ../../configs/models/rrp/rrp.urdf}
connections:
  - robot.state -> controller.state
  - controller.effort -> limits.command
  - robot.state -> limits.state
  - limits.effort -> robot.effort
