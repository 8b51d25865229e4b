dt: 0.001
substeps: 1
robot:
  mass: 0.05
  motor_torque: 10
  traction_coefficient: 2
  wheel_inertia: 0
