# Franka Emika Panda as a modified (Craig) DH table.
# Kinematics and limits: Franka 'control parameters' documentation; inertial parameters:
# Gaz et al., IEEE RA-L 2019 (com and inertia in DH link frame i; the identified sigmoid joint
# friction tau_f = -A/(1+exp(-alpha s)) + A/(1+exp(-alpha (qdot + s))) per joint as `drive`).
# See README.md.
# Units: m, rad, kg, kg*m^2; limits rad, rad/s, rad/s^2, rad/s^3, N*m.
name: panda
convention: modified
gravity: [0, 0, -9.81]
joints:
  - name: panda_joint1
    link: panda_link1
    type: revolute
    a: 0
    alpha: 0
    d: 0.333
    theta: 0
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175, acceleration: 15, jerk: 7500, effort: 87}
    inertial:
      mass: 4.970684
      com: [0.003875, 0.002081, -0.04762]
      inertia: [0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.54615, sigmoid_offset: 0.039533, sigmoid_steepness: 5.1181}  # Gaz et al. 2019
  - name: panda_joint2
    link: panda_link2
    type: revolute
    a: 0
    alpha: -pi/2
    d: 0
    theta: 0
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.175, acceleration: 7.5, jerk: 3750, effort: 87}
    inertial:
      mass: 0.646926
      com: [-0.003141, -0.02872, 0.003495]
      inertia: [0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.87224, sigmoid_offset: 0.025882, sigmoid_steepness: 9.0657}  # Gaz et al. 2019
  - name: panda_joint3
    link: panda_link3
    type: revolute
    a: 0
    alpha: pi/2
    d: 0.316
    theta: 0
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175, acceleration: 10, jerk: 5000, effort: 87}
    inertial:
      mass: 3.228604
      com: [0.027518, 0.039252, -0.066502]
      inertia: [0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.64068, sigmoid_offset: -0.04607, sigmoid_steepness: 10.136}  # Gaz et al. 2019
  - name: panda_joint4
    link: panda_link4
    type: revolute
    a: 0.0825
    alpha: pi/2
    d: 0
    theta: 0
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.175, acceleration: 12.5, jerk: 6250, effort: 87}
    inertial:
      mass: 3.587895
      com: [-0.05317, 0.104419, 0.027454]
      inertia: [0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 1.2794, sigmoid_offset: 0.036194, sigmoid_steepness: 5.5903}  # Gaz et al. 2019
  - name: panda_joint5
    link: panda_link5
    type: revolute
    a: -0.0825
    alpha: -pi/2
    d: 0.384
    theta: 0
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61, acceleration: 15, jerk: 7500, effort: 12}
    inertial:
      mass: 1.225946
      com: [-0.011953, 0.041065, -0.038437]
      inertia: [0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.83904, sigmoid_offset: 0.026226, sigmoid_steepness: 8.3469}  # Gaz et al. 2019
  - name: panda_joint6
    link: panda_link6
    type: revolute
    a: 0
    alpha: pi/2
    d: 0
    theta: 0
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.61, acceleration: 20, jerk: 10000, effort: 12}
    inertial:
      mass: 1.666555
      com: [0.060149, -0.014117, -0.010517]
      inertia: [0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.30301, sigmoid_offset: -0.021047, sigmoid_steepness: 17.133}  # Gaz et al. 2019
  - name: panda_joint7
    link: panda_link7
    type: revolute
    a: 0.088
    alpha: pi/2
    d: 0
    theta: 0
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61, acceleration: 20, jerk: 10000, effort: 12}
    inertial:
      mass: 0.735522
      com: [0.010517, -0.004252, 0.061597]
      inertia: [0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741]  # ixx iyy izz ixy ixz iyz
    drive: {sigmoid_amplitude: 0.56489, sigmoid_offset: 0.0035526, sigmoid_steepness: 10.336}  # Gaz et al. 2019
frames:
  - name: panda_link8   # the flange
    parent: panda_link7
    dh: {a: 0, alpha: 0, d: 0.107, theta: 0}
  - name: flange
    parent: panda_link7
    dh: {a: 0, alpha: 0, d: 0.107, theta: 0}
