//! A* on the 8-connected grid.
//!
//! Costs are integers: a straight move costs [`STRAIGHT_COST`] = 2^32 and a diagonal move
//! [`DIAGONAL_COST`] = round(2^32 * sqrt 2), so sums are exact and the octile heuristic with the same two
//! integers is consistent. Ties on f are broken toward the larger g (deeper nodes), which cuts expansions
//! on open maps. A diagonal move needs both orthogonal neighbours passable (no corner cutting).
//!
//! [`SearchArena`] keeps every buffer between queries: after the first query on a grid of a given size, a
//! search allocates nothing (the caller provides the output path vector). Per-node state is invalidated by
//! a generation counter, not by clearing.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::grid::{Cell, OccupancyGrid};

/// Cost of a move along a row or column.
pub const STRAIGHT_COST: u64 = 1 << 32;
/// Cost of a diagonal move: round(2^32 * sqrt 2).
pub const DIAGONAL_COST: u64 = 6_074_001_000;

/// A grid the search can run on: which cells may be entered.
pub trait Traversable {
    /// Columns.
    fn width(&self) -> usize;
    /// Rows.
    fn height(&self) -> usize;
    /// Whether the cell at row-major `index` may be entered.
    fn passable(&self, index: usize) -> bool;
}

impl Traversable for OccupancyGrid {
    fn width(&self) -> usize {
        OccupancyGrid::width(self)
    }
    fn height(&self) -> usize {
        OccupancyGrid::height(self)
    }
    fn passable(&self, index: usize) -> bool {
        self.is_free(index)
    }
}

/// Why no path was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum SearchError {
    /// The start is outside the grid or not passable.
    #[error("the start cell is blocked")]
    StartBlocked,
    /// The goal is outside the grid or not passable.
    #[error("the goal cell is blocked")]
    GoalBlocked,
    /// Every reachable cell was expanded without meeting the goal.
    #[error("the goal is unreachable ({expansions} cells expanded)")]
    Unreachable {
        /// Cells expanded before giving up.
        expansions: usize,
    },
}

/// What a successful search found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchStats {
    /// Path cost in integer units ([`STRAIGHT_COST`] per straight move).
    pub cost: u64,
    /// Path length in cells (straight moves + sqrt 2 x diagonal moves), exact.
    pub length_cells: f64,
    /// Cells expanded.
    pub expansions: usize,
}

#[derive(Clone, Copy, PartialEq, Eq)]
struct Entry {
    f: u64,
    g: u64,
    index: u32,
}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: smallest f first, then largest g.
        other.f.cmp(&self.f).then(self.g.cmp(&other.g))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Octile distance with the search's integer costs.
pub fn octile_cost(a: Cell, b: Cell) -> u64 {
    let dx = a.x.abs_diff(b.x) as u64;
    let dy = a.y.abs_diff(b.y) as u64;
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    DIAGONAL_COST * lo + STRAIGHT_COST * (hi - lo)
}

/// Reusable state for A* searches on grids of up to a given size.
#[derive(Debug, Default)]
pub struct SearchArena {
    g: Vec<u64>,
    parent: Vec<u32>,
    seen: Vec<u32>,
    generation: u32,
    heap: BinaryHeap<Entry>,
}

impl std::fmt::Debug for Entry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Entry({}, f={}, g={})", self.index, self.f, self.g)
    }
}

impl SearchArena {
    /// An empty arena; it grows to the grid on the first search.
    pub fn new() -> Self {
        Self::default()
    }

    fn prepare(&mut self, cells: usize) {
        if self.g.len() < cells {
            self.g.resize(cells, 0);
            self.parent.resize(cells, 0);
            self.seen.resize(cells, 0);
        }
        if self.generation == u32::MAX {
            self.seen.fill(0);
            self.generation = 0;
        }
        self.generation += 1;
        self.heap.clear();
    }

    /// Shortest 8-connected path from `start` to `goal` on `map`, written to `path` as row-major cell
    /// indices from start to goal inclusive (`path` is cleared first).
    pub fn search<T: Traversable>(
        &mut self,
        map: &T,
        start: Cell,
        goal: Cell,
        path: &mut Vec<usize>,
    ) -> Result<SearchStats, SearchError> {
        path.clear();
        let (w, h) = (map.width(), map.height());
        let inside = |c: Cell| c.x < w && c.y < h;
        if !inside(start) || !map.passable(start.y * w + start.x) {
            return Err(SearchError::StartBlocked);
        }
        if !inside(goal) || !map.passable(goal.y * w + goal.x) {
            return Err(SearchError::GoalBlocked);
        }
        self.prepare(w * h);
        let generation = self.generation;
        let start_index = start.y * w + start.x;
        let goal_index = goal.y * w + goal.x;
        self.g[start_index] = 0;
        self.seen[start_index] = generation;
        self.parent[start_index] = start_index as u32;
        self.heap.push(Entry {
            f: octile_cost(start, goal),
            g: 0,
            index: start_index as u32,
        });
        let mut expansions = 0usize;

        while let Some(Entry { g, index, .. }) = self.heap.pop() {
            let i = index as usize;
            if g > self.g[i] {
                continue; // stale entry: a cheaper one was already expanded
            }
            if i == goal_index {
                return Ok(self.finish(i, start_index, w, g, expansions, path));
            }
            expansions += 1;
            let (x, y) = (i % w, i / w);
            let left = x > 0 && map.passable(i - 1);
            let right = x + 1 < w && map.passable(i + 1);
            let down = y > 0 && map.passable(i - w);
            let up = y + 1 < h && map.passable(i + w);
            let mut relax = |n: usize, nx: usize, ny: usize, step: u64| {
                let ng = g + step;
                if self.seen[n] != generation || ng < self.g[n] {
                    self.seen[n] = generation;
                    self.g[n] = ng;
                    self.parent[n] = index;
                    let f = ng + octile_cost(Cell { x: nx, y: ny }, goal);
                    self.heap.push(Entry {
                        f,
                        g: ng,
                        index: n as u32,
                    });
                }
            };
            if left {
                relax(i - 1, x - 1, y, STRAIGHT_COST);
            }
            if right {
                relax(i + 1, x + 1, y, STRAIGHT_COST);
            }
            if down {
                relax(i - w, x, y - 1, STRAIGHT_COST);
            }
            if up {
                relax(i + w, x, y + 1, STRAIGHT_COST);
            }
            if left && down && map.passable(i - w - 1) {
                relax(i - w - 1, x - 1, y - 1, DIAGONAL_COST);
            }
            if right && down && map.passable(i - w + 1) {
                relax(i - w + 1, x + 1, y - 1, DIAGONAL_COST);
            }
            if left && up && map.passable(i + w - 1) {
                relax(i + w - 1, x - 1, y + 1, DIAGONAL_COST);
            }
            if right && up && map.passable(i + w + 1) {
                relax(i + w + 1, x + 1, y + 1, DIAGONAL_COST);
            }
        }
        Err(SearchError::Unreachable { expansions })
    }

    fn finish(
        &self,
        goal: usize,
        start: usize,
        width: usize,
        cost: u64,
        expansions: usize,
        path: &mut Vec<usize>,
    ) -> SearchStats {
        let mut at = goal;
        path.push(at);
        let mut diagonals = 0u64;
        while at != start {
            let prev = self.parent[at] as usize;
            if at % width != prev % width && at / width != prev / width {
                diagonals += 1;
            }
            at = prev;
            path.push(at);
        }
        path.reverse();
        let straights = path.len() as u64 - 1 - diagonals;
        SearchStats {
            cost,
            length_cells: straights as f64 + diagonals as f64 * std::f64::consts::SQRT_2,
            expansions,
        }
    }
}
