# Blue 0 drives straight at (25, 25) rad/s, then brakes with (0, 0).
kind: robot_straight
robot: [-0.65, -0.30, 0]
commands:
  - {at: 0.0, wheels: [25, 25]}
  - {at: 0.896, wheels: [0, 0]}
