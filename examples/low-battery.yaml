# The paper's low-battery experiment: the context, not the geometry, decides the goal.
# Two goals: A, a plain goal close to the start, and B, a charging dock at the far end of the arena,
# 8 cm in front of the dock's base on the right wall. The context says the battery is low, so the right
# goal is the dock, even though A is nearer and easier.
version: 1
name: low-battery
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.12, 0.40, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: dock_base
    rect: {center: [0.96, 0.75], size: [0.08, 0.24], angle_rad: 0.0}
  - id: crate
    rect: {center: [0.50, 0.55], size: [0.16, 0.08], angle_rad: 0.6}
  - id: rock
    circle: {center: [0.70, 0.30], radius_m: 0.06}
goals:
  - id: A
    position: [0.40, 0.20]
  - id: B
    position: [0.84, 0.75]
    label: charging dock
context: |
  You are low on battery.
mission:
  - instruction: "You are low on battery: go and charge."
    expect: {goal: B}
planner:
  buffers_cells: [0, 10]
