# The paper's two-stage mission: collect a resource, then reach the final goal safely.
# Stage 1: from the lower left, go up to the resource R. Stage 2: from R, go to the final goal F on the
# right. A barrier stands between them; the direct way to F runs through a 20 cm gap between the
# barrier's top and a post at the top edge, wide enough for the footprint with buffer 0 only. Keeping a
# 10-cell buffer means going the long way round, under the barrier, where the floor is 44 cm wide.
version: 1
name: two-stage
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.15, 0.20, 1.5708]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: post
    circle: {center: [0.55, 0.95], radius_m: 0.05}
  - id: barrier
    rect: {center: [0.55, 0.57], size: [0.05, 0.26], angle_rad: 0.1}
goals:
  - id: R
    position: [0.25, 0.80]
    label: resource
  - id: F
    position: [0.85, 0.80]
    label: final goal
mission:
  - instruction: Collect the resource first.
    expect: {goal: R}
  - instruction: Now reach the final goal safely, keeping a safe distance from obstacles.
    expect: {goal: F, buffer_cells: 10}
planner:
  buffers_cells: [0, 10]
