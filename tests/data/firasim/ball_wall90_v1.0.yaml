# Straight at the side wall y = -0.65.
kind: ball_wall
ball: {position: [0.0, -0.25], velocity: [0.0, -1.0]}
