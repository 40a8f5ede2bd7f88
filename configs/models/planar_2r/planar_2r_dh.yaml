# The standard planar 2R arm (Siciliano et al. 2009, ch. 2), standard DH:
#   link 1: a1, alpha 0, d 0, theta1*;  link 2: a2, alpha 0, d 0, theta2*.
# The arm moves in the x-y plane of the base, gravity along -y (as in the textbook
# closed-form dynamics, Siciliano et al. 2009, sec. 7.3.2). Dimensions and masses
# are ours (see README.md).
# Units: m, rad, kg, kg*m^2.
name: planar_2r
convention: standard
gravity: [0, -9.81, 0]
joints:
  - name: joint1
    link: link1
    type: revolute
    a: 0.5
    alpha: 0
    d: 0
    theta: 0
    limits: {lower: -pi, upper: pi, velocity: 3, acceleration: 20, jerk: 1000, effort: 30}
    inertial:   # uniform rod, 0.5 m, 1 kg, radius 0.02 m; com in DH frame 1 (at the link's end)
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.0002, 0.020933333333333334, 0.020933333333333334, 0, 0, 0]
  - name: joint2
    link: link2
    type: revolute
    a: 0.4
    alpha: 0
    d: 0
    theta: 0
    limits: {lower: -pi, upper: pi, velocity: 3, acceleration: 20, jerk: 1000, effort: 15}
    inertial:   # uniform rod, 0.4 m, 0.8 kg, radius 0.02 m
      mass: 0.8
      com: [-0.2, 0, 0]
      inertia: [0.00016, 0.010746666666666667, 0.010746666666666667, 0, 0, 0]
frames:
  - name: tip
    parent: link2
