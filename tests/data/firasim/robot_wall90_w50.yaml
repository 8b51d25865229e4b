# Blue 0 heading -90 degrees, a 0.7125 m run-up at (50, 50) into the side wall y = -0.65.
kind: robot_wall
robot: [0.30, 0.10, -90]
commands:
  - {at: 0.0, wheels: [50, 50]}
  - {at: 1.6, wheels: [0, 0]}
