# A SCARA arm (RRPR), standard DH in the form of Siciliano et al. sec. 2.9.3:
#   1: a 0.35, alpha 0,  d 0.40,      theta1*
#   2: a 0.30, alpha pi, d 0,         theta2*     (z flips down: the quill moves downward)
#   3: a 0,    alpha 0,  d d3*,       theta 0     (prismatic, d3 in [0, 0.25] m)
#   4: a 0,    alpha 0,  d 0.10,      theta4*     (tool flange 0.1 m below the wrist)
# Dimensions and masses are ours, typical of a 0.65 m reach SCARA (see README.md).
# Units: m, rad, kg, kg*m^2.
name: scara
convention: standard
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    link: link1
    type: revolute
    a: 0.35
    d: 0.40
    limits: {lower: -2.5, upper: 2.5, velocity: 6, acceleration: 40, jerk: 4000, effort: 60}
    inertial:   # arm 0.35 m, 4 kg, com half way, in DH frame 1 (at the elbow)
      mass: 4.0
      com: [-0.175, 0, 0]
      inertia: [0.005, 0.0433, 0.0433, 0, 0, 0]
  - name: joint2
    link: link2
    type: revolute
    a: 0.30
    alpha: pi
    limits: {lower: -2.6, upper: 2.6, velocity: 6, acceleration: 40, jerk: 4000, effort: 30}
    inertial:   # forearm 0.30 m, 2.5 kg
      mass: 2.5
      com: [-0.15, 0, 0]
      inertia: [0.002, 0.0195, 0.0195, 0, 0, 0]
  - name: joint3
    link: link3
    type: prismatic
    limits: {lower: 0, upper: 0.25, velocity: 1, acceleration: 10, jerk: 1000, effort: 200}
    inertial:   # quill 0.3 m, 0.8 kg, com 0.15 m above its end (z3 points down)
      mass: 0.8
      com: [0, 0, -0.15]
      inertia: [0.0060, 0.0060, 0.0001, 0, 0, 0]
  - name: joint4
    link: link4
    type: revolute
    d: 0.10
    limits: {lower: -6.28, upper: 6.28, velocity: 10, acceleration: 80, jerk: 8000, effort: 5}
    inertial:
      mass: 0.3
      com: [0, 0, -0.05]
      inertia: [0.0003, 0.0003, 0.0001, 0, 0, 0]
frames:
  - name: tool
    parent: link4
