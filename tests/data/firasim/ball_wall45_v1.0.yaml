# At 45 degrees into the side wall y = -0.65: v = (1, -1) / sqrt 2.
kind: ball_wall
ball: {position: [-0.35, -0.25], velocity: [0.70710678, -0.70710678]}
