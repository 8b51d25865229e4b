kind: ball_roll
ball: {position: [-0.70, -0.30], velocity: [1.0, 0.0]}
