# Course 2 of the paper's obstacle courses: two obstacles, staggered.
# Same start and goal as course 1 (left edge facing +x, goal G on the right edge). A round rock sits just
# above the direct line in the left half and a small crate just below it in the right half. The tightest
# path (buffer 0) weaves under the rock and over the crate; the gap between them is too narrow for the
# 10-cell buffer, whose path goes the long way round, under both.
version: 1
name: course-2
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.50, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: rock
    circle: {center: [0.36, 0.66], radius_m: 0.10}
  - id: crate
    rect: {center: [0.60, 0.43], size: [0.08, 0.08], angle_rad: 0.0}
goals:
  - id: G
    position: [0.90, 0.50]
mission:
  - instruction: Go to goal G.
    expect: {goal: G}
planner:
  buffers_cells: [0, 10]
