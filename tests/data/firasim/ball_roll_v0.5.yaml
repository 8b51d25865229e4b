# The ball placed at rest on the floor's left half with a velocity; nothing else moves.
kind: ball_roll
ball: {position: [-0.70, -0.30], velocity: [0.5, 0.0]}
