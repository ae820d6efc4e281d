# A 20 m x 20 m warehouse at 1 cm (4 million cells): rows of 4 m x 0.8 m shelves with 1.6 m aisles,
# pillars along the top wall, a charging dock in the far corner and a loading bay between the shelves.
# Not one of the paper's experiments: it is the planner's large-map benchmark (benches/planner.rs).
version: 1
name: warehouse
arena: {size_m: [20.0, 20.0], resolution_m: 0.01}
robot: {pose: [0.5, 0.5, 0.0], footprint: {circle: {radius_m: 0.3}}}
obstacles:
  - {id: shelf-0-0, rect: {center: [3.5, 2.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-0-1, rect: {center: [9.5, 2.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-0-2, rect: {center: [15.5, 2.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-1-0, rect: {center: [3.5, 4.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-1-1, rect: {center: [9.5, 4.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-1-2, rect: {center: [15.5, 4.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-2-0, rect: {center: [3.5, 6.8], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-2-1, rect: {center: [9.5, 6.8], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-2-2, rect: {center: [15.5, 6.8], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-3-0, rect: {center: [3.5, 9.2], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-3-1, rect: {center: [9.5, 9.2], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-3-2, rect: {center: [15.5, 9.2], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-4-0, rect: {center: [3.5, 11.6], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-4-1, rect: {center: [9.5, 11.6], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-4-2, rect: {center: [15.5, 11.6], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-5-0, rect: {center: [3.5, 14.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-5-1, rect: {center: [9.5, 14.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-5-2, rect: {center: [15.5, 14.0], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-6-0, rect: {center: [3.5, 16.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-6-1, rect: {center: [9.5, 16.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-6-2, rect: {center: [15.5, 16.4], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-7-0, rect: {center: [3.5, 18.8], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-7-1, rect: {center: [9.5, 18.8], size: [4.0, 0.8]}, label: shelf}
  - {id: shelf-7-2, rect: {center: [15.5, 18.8], size: [4.0, 0.8]}, label: shelf}
  - {id: pillar-0, circle: {center: [0.6, 19.2], radius_m: 0.25}}
  - {id: pillar-1, circle: {center: [4.3, 19.2], radius_m: 0.25}}
  - {id: pillar-2, circle: {center: [8.0, 19.2], radius_m: 0.25}}
  - {id: pillar-3, circle: {center: [11.7, 19.2], radius_m: 0.25}}
  - {id: pillar-4, circle: {center: [15.4, 19.2], radius_m: 0.25}}
  - {id: pillar-5, circle: {center: [19.1, 19.2], radius_m: 0.25}}
goals:
  - {id: dock, position: [19.3, 18.5], label: charging dock}
  - {id: bay, position: [12.5, 10.4], label: loading bay}
context: The loading bay is between the shelves; the charging dock is in the far corner.
mission:
  - instruction: Go to the loading bay.
    expect: {goal: bay}
planner: {buffers_cells: [0, 20]}
