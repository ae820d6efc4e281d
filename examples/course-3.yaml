# Course 3 of the paper's obstacle courses: three obstacles forming a winding path.
# Same start and goal as courses 1 and 2. Three walls alternate from the top edge, the bottom edge and the
# top edge again, so the robot has to zig-zag: down under the first wall, up over the second, down under
# the third, then up to goal G. Every gap is about 0.20 m wide: wide enough for the footprint with buffer
# 0, too narrow for the 10-cell buffer, so only the tightest path reaches G here (deliberately: the
# hardest course leaves no room for a safety margin).
version: 1
name: course-3
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.50, 0.0]
  footprint: {circle: {radius_m: 0.06}}   # Bittle's inscribed radius; its body is about 20 x 11 cm
obstacles:
  - id: wall_left
    rect: {center: [0.25, 0.66], size: [0.04, 0.68], angle_rad: 0.0}
  - id: wall_middle
    rect: {center: [0.50, 0.34], size: [0.68, 0.04], angle_rad: 1.51}
  - id: wall_right
    polygon: [[0.73, 1.0], [0.77, 1.0], [0.775, 0.32], [0.745, 0.32]]
goals:
  - id: G
    position: [0.90, 0.50]
mission:
  - instruction: Go to goal G.
    expect: {goal: G}
planner:
  buffers_cells: [0, 10]
