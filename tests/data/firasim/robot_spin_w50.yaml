# Blue 0 turns in place at (50, -50) rad/s, then stops.
kind: robot_spin
robot: [0.0, -0.30, 0]
commands:
  - {at: 0.0, wheels: [50, -50]}
  - {at: 1.488, wheels: [0, 0]}
