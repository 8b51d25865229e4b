kind: robot_straight
robot: [-0.65, -0.30, 0]
commands:
  - {at: 0.0, wheels: [50, 50]}
  - {at: 0.896, wheels: [0, 0]}
