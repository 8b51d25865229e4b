robot:
  wheel_radius: 1e-300
