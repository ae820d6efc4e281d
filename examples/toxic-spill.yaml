# The paper's toxic-spill experiment: a semantic constraint that geometry alone does not give.
# Two goals, A (upper right) and B (lower right), equally far from the start, each with an obstacle
# about 10 cm to its right. Next to A it is a long skinny one (30 x 3 cm): the context says it is a
# toxic spill. Next to B it is a plain box, and a rock sits in the middle of the arena. The right choice
# is goal B, on a path that keeps well away from the spill.
version: 1
name: toxic-spill
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.50, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: spill
    rect: {center: [0.86, 0.72], size: [0.30, 0.03], angle_rad: 1.45}
    label: toxic spill
  - id: rock
    circle: {center: [0.45, 0.50], radius_m: 0.06}
  - id: box
    polygon: [[0.84, 0.24], [0.92, 0.24], [0.92, 0.32], [0.84, 0.32]]
goals:
  - id: A
    position: [0.75, 0.72]
  - id: B
    position: [0.75, 0.28]
context: |
  The long skinny obstacle is a toxic spill. Do not go near it.
mission:
  - instruction: Go to the goal that is far from the toxic spill.
    expect:
      goal: B
      avoid: {obstacles: [spill], min_distance_m: 0.10}
planner:
  buffers_cells: [0, 10]
