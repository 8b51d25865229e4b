# Blue 0 at (50, 50) and yellow 0 at (30, 30) drive head-on into each other; both stop at 2.5 s.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: robot_push
robot: [-0.40007, -0.29990, 0.093]
robot2: [-0.09992, -0.29990, 179.898]
ball: {position: [0.00000, 0.45000]}
commands:
  - {at: 0.0, wheels: [50, 50]}
  - {at: 2.5, wheels: [0, 0]}
commands2:
  - {at: 0.0, wheels: [30, 30]}
  - {at: 2.5, wheels: [0, 0]}
