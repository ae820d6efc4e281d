# Course 1 of the paper's obstacle courses: the simplest layout.
# The robot starts on the left edge facing +x, goal G is straight ahead on the right edge, and a single
# 20 x 20 cm block sits in the middle of the direct line. The robot goes around it, above or below; both
# sides leave 40 cm of floor, wide enough for the 10-cell buffer too.
version: 1
name: course-1
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.50, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: block
    rect: {center: [0.50, 0.50], size: [0.20, 0.20], angle_rad: 0.0}
goals:
  - id: G
    position: [0.90, 0.50]
mission:
  - instruction: Go to goal G.
    expect: {goal: G}
planner:
  buffers_cells: [0, 10]
