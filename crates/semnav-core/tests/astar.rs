//! A* against a plain Dijkstra on random grids, and the no-allocation promise of a reused arena.
#![allow(clippy::unwrap_used, clippy::expect_used)]
// A counting global allocator is the only way to prove a search allocates nothing.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell as StdCell;
use std::collections::BinaryHeap;

use proptest::prelude::*;
use semnav_core::astar::{SearchArena, SearchError, DIAGONAL_COST, STRAIGHT_COST};
use semnav_core::geometry::Point2;
use semnav_core::grid::{Cell, CellState, OccupancyGrid};

/// Counts allocations made by the current thread while `COUNTING` is set.
struct CountingAlloc;

thread_local! {
    static COUNTING: StdCell<bool> = const { StdCell::new(false) };
    static ALLOCATIONS: StdCell<usize> = const { StdCell::new(0) };
}

unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

fn random_grid(width: usize, height: usize, density: f64, seed: u64) -> OccupancyGrid {
    let mut state = seed | 1;
    let cells = (0..width * height)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            if ((state % 10_000) as f64) < density * 10_000.0 {
                CellState::Occupied
            } else {
                CellState::Free
            }
        })
        .collect();
    OccupancyGrid::from_cells(width, height, 1.0, Point2::default(), cells).unwrap()
}

/// Textbook Dijkstra with the same moves and costs, no heuristic, no tie-breaking tricks.
fn dijkstra(grid: &OccupancyGrid, start: Cell, goal: Cell) -> Option<u64> {
    let (w, h) = (grid.width() as i64, grid.height() as i64);
    let free = |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && grid.is_free((y * w + x) as usize);
    if !free(start.x as i64, start.y as i64) || !free(goal.x as i64, goal.y as i64) {
        return None;
    }
    let mut dist = vec![u64::MAX; (w * h) as usize];
    let mut heap = BinaryHeap::new();
    let s = start.y as i64 * w + start.x as i64;
    dist[s as usize] = 0;
    heap.push(std::cmp::Reverse((0u64, s)));
    while let Some(std::cmp::Reverse((d, i))) = heap.pop() {
        if d > dist[i as usize] {
            continue;
        }
        let (x, y) = (i % w, i / w);
        if x == goal.x as i64 && y == goal.y as i64 {
            return Some(d);
        }
        for dx in -1..=1 {
            for dy in -1..=1 {
                if (dx, dy) == (0, 0) || !free(x + dx, y + dy) {
                    continue;
                }
                let diagonal = dx != 0 && dy != 0;
                if diagonal && (!free(x + dx, y) || !free(x, y + dy)) {
                    continue;
                }
                let nd = d + if diagonal { DIAGONAL_COST } else { STRAIGHT_COST };
                let n = ((y + dy) * w + x + dx) as usize;
                if nd < dist[n] {
                    dist[n] = nd;
                    heap.push(std::cmp::Reverse((nd, n as i64)));
                }
            }
        }
    }
    None
}

fn check_path(grid: &OccupancyGrid, path: &[usize], start: Cell, goal: Cell) -> u64 {
    let w = grid.width();
    assert_eq!(path.first(), Some(&(start.y * w + start.x)));
    assert_eq!(path.last(), Some(&(goal.y * w + goal.x)));
    let mut cost = 0;
    for pair in path.windows(2) {
        let (a, b) = (grid.cell(pair[0]), grid.cell(pair[1]));
        assert!(grid.is_free(pair[1]));
        let (dx, dy) = (a.x.abs_diff(b.x), a.y.abs_diff(b.y));
        assert!(dx <= 1 && dy <= 1 && dx + dy > 0, "not a move: {a:?} -> {b:?}");
        if dx == 1 && dy == 1 {
            assert!(grid.is_free(grid.index(Cell { x: b.x, y: a.y })), "corner cut");
            assert!(grid.is_free(grid.index(Cell { x: a.x, y: b.y })), "corner cut");
            cost += DIAGONAL_COST;
        } else {
            cost += STRAIGHT_COST;
        }
    }
    cost
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn astar_matches_dijkstra(
        width in 1usize..30, height in 1usize..30, density in 0.0f64..0.45, seed in any::<u64>(),
        sx in 0usize..30, sy in 0usize..30, gx in 0usize..30, gy in 0usize..30,
    ) {
        let grid = random_grid(width, height, density, seed);
        let start = Cell { x: sx % width, y: sy % height };
        let goal = Cell { x: gx % width, y: gy % height };
        let mut arena = SearchArena::new();
        let mut path = Vec::new();
        let found = arena.search(&grid, start, goal, &mut path);
        match (found, dijkstra(&grid, start, goal)) {
            (Ok(stats), Some(best)) => {
                prop_assert_eq!(stats.cost, best);
                prop_assert_eq!(check_path(&grid, &path, start, goal), best);
            }
            (Err(SearchError::StartBlocked), None) => prop_assert!(!grid.is_free(grid.index(start))),
            (Err(SearchError::GoalBlocked), None) => prop_assert!(!grid.is_free(grid.index(goal))),
            (Err(SearchError::Unreachable { .. }), None) => {}
            (a, b) => prop_assert!(false, "A* {:?} but Dijkstra {:?}", a, b),
        }
    }
}

#[test]
fn length_is_exact_octile() {
    let grid = OccupancyGrid::new(10, 10, 1.0, Point2::default(), CellState::Free);
    let mut arena = SearchArena::new();
    let mut path = Vec::new();
    let stats = arena
        .search(&grid, Cell { x: 0, y: 0 }, Cell { x: 9, y: 3 }, &mut path)
        .unwrap();
    assert!((stats.length_cells - (6.0 + 3.0 * std::f64::consts::SQRT_2)).abs() < 1e-12);
    assert_eq!(path.len(), 10);
}

#[test]
fn reused_arena_allocates_nothing() {
    let grid = random_grid(200, 200, 0.25, 7);
    let mut arena = SearchArena::new();
    let mut path = Vec::with_capacity(grid.cells().len());
    let queries: Vec<(Cell, Cell)> = (0..50)
        .map(|k| {
            (
                Cell {
                    x: (k * 37) % 200,
                    y: (k * 11) % 200,
                },
                Cell {
                    x: (k * 53 + 100) % 200,
                    y: (k * 29 + 7) % 200,
                },
            )
        })
        .collect();
    // Warm up: grow the arena and the heap to their working sizes.
    for &(s, g) in &queries {
        let _ = arena.search(&grid, s, g, &mut path);
    }
    COUNTING.with(|c| c.set(true));
    let mut found = 0;
    for &(s, g) in &queries {
        if arena.search(&grid, s, g, &mut path).is_ok() {
            found += 1;
        }
    }
    COUNTING.with(|c| c.set(false));
    assert!(found > 10, "the queries should mostly succeed ({found})");
    assert_eq!(ALLOCATIONS.with(|a| a.get()), 0);
}
