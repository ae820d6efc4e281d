//! A* on the 8-connected grid.
//!
//! Costs are integers: a straight move costs [`STRAIGHT_COST`] = 2^32 and a diagonal move
//! [`DIAGONAL_COST`] = round(2^32 * sqrt 2), so sums are exact and the octile heuristic with the same two
//! integers is consistent, so f never decreases from one expansion to the next and a radix heap serves as
//! the exact open list. Ties on f go to the cell pushed last (deeper), which cuts expansions on open maps. A diagonal move needs both orthogonal neighbours passable (no corner cutting).
//!
//! [`SearchArena`] keeps every buffer between queries: after the first query on a grid of a given size, a
//! search allocates nothing (the caller provides the output path vector). Per-node state is invalidated by
//! a generation counter, not by clearing.

use std::cmp::Reverse;

use radix_heap::RadixHeapMap;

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

/// Per-cell search state, kept together so a relaxation touches one cache line.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    /// Best known cost from the start (valid when `seen` is the current generation).
    g: u64,
    /// Row-major index of the predecessor on that best path.
    parent: u32,
    /// `2 * generation` once the search of that generation reached this cell, `2 * generation + 1`
    /// once it expanded it (closed: with a consistent heuristic its g is then final).
    seen: u32,
}

/// Octile distance with the search's integer costs.
pub fn octile_cost(a: Cell, b: Cell) -> u64 {
    let dx = a.x.abs_diff(b.x) as u64;
    let dy = a.y.abs_diff(b.y) as u64;
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    DIAGONAL_COST * lo + STRAIGHT_COST * (hi - lo)
}

/// Reusable state for A* searches on grids of up to a given size.
#[derive(Default)]
pub struct SearchArena {
    nodes: Vec<Node>,
    generation: u32,
    /// The open list: a radix heap keyed on f, exact for the monotone pops of a consistent heuristic;
    /// among equal f the last pushed (deepest) cell comes first.
    open: RadixHeapMap<Reverse<u64>, u32>,
}

impl std::fmt::Debug for SearchArena {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SearchArena")
            .field("cells", &self.nodes.len())
            .field("generation", &self.generation)
            .finish()
    }
}

impl SearchArena {
    /// An empty arena; it grows to the grid on the first search.
    pub fn new() -> Self {
        Self::default()
    }

    fn prepare(&mut self, cells: usize) {
        if self.nodes.len() < cells {
            self.nodes.resize(cells, Node::default());
        }
        if self.generation >= u32::MAX / 2 - 1 {
            self.nodes.iter_mut().for_each(|n| n.seen = 0);
            self.generation = 0;
        }
        self.generation += 1;
        self.open.clear();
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
        let open = 2 * self.generation;
        let closed = open + 1;
        let start_index = start.y * w + start.x;
        let goal_index = goal.y * w + goal.x;
        self.nodes[start_index] = Node {
            g: 0,
            parent: start_index as u32,
            seen: open,
        };
        let h_start = octile_cost(start, goal);
        self.open.push(Reverse(h_start), start_index as u32);
        let mut expansions = 0usize;

        while let Some((_, index)) = self.open.pop() {
            let i = index as usize;
            let node = &mut self.nodes[i];
            if node.seen == closed {
                continue; // a duplicate entry: the cell was expanded with its best g already
            }
            node.seen = closed;
            let g = node.g;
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
                self.relax(n, Cell { x: nx, y: ny }, g + step, index, open, goal);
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

    /// Offer cell `n` (at `cell`) a path of cost `g` through `parent`.
    #[inline(always)]
    fn relax(&mut self, n: usize, cell: Cell, g: u64, parent: u32, open: u32, goal: Cell) {
        let node = &mut self.nodes[n];
        let closed = open + 1;
        if node.seen == closed || (node.seen == open && g >= node.g) {
            return;
        }
        *node = Node {
            g,
            parent,
            seen: open,
        };
        self.open.push(Reverse(g + octile_cost(cell, goal)), n as u32);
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
            let prev = self.nodes[at].parent as usize;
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
