# Dimensions of the xacro test robot [m, kg].
chassis:
  length: 0.4
  width: 0.3
  height: 0.1
  mass: 10.0
wheel:
  radius: 0.08
  width: 0.04
  mass: 0.5
wheel_separation: 0.36
caster:
  radius: 0.03
  mass: 0.2
  offset_x: -0.15
