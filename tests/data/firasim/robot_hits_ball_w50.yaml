# Blue 0 drives at (50, 50) into the resting ball and pushes it; then stops. The ball rolls on
# into the end wall x = 0.75.
kind: robot_hits_ball
robot: [-0.68, -0.30, 0]
ball: {position: [-0.10, -0.30]}
commands:
  - {at: 0.0, wheels: [50, 50]}
  - {at: 1.2, wheels: [0, 0]}
