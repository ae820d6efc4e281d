# The paper's crowded-goal experiment: choose between goals by what surrounds them.
# Two goals about equally far from the start. Goal A (upper right) is crowded: a pebble above it, a
# crate to its right, a cone below it and a small stone at its upper left, each about 8 to 10 cm away;
# it is still reachable from the left. Goal B (lower right) has nothing within 20 cm. The instruction
# asks for the goal that is not crowded, so the right choice is B.
version: 1
name: crowded-goal
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.50, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: pebble
    circle: {center: [0.72, 0.86], radius_m: 0.04}
  - id: crate
    rect: {center: [0.86, 0.72], size: [0.06, 0.10], angle_rad: 0.0}
  - id: cone
    polygon: [[0.66, 0.56], [0.78, 0.56], [0.72, 0.62]]
  - id: stone
    circle: {center: [0.60, 0.82], radius_m: 0.03}
goals:
  - id: A
    position: [0.72, 0.72]
  - id: B
    position: [0.72, 0.25]
mission:
  - instruction: Go to the goal that is not crowded by obstacles.
    expect: {goal: B}
planner:
  buffers_cells: [0, 10]
