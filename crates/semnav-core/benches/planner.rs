//! Planner benchmarks: A* on Moving AI maps against the `pathfinding` crate's `astar` on the same
//! queries (the baseline), the distance transform on 1024 x 1024, and full candidate sets on the
//! paper-size arena (`examples/toxic-spill.yaml`) and on a 20 m warehouse at 1 cm
//! (`examples/warehouse.yaml`).
//!
//! Run with `cargo bench -p semnav-core --bench planner`. After criterion's own report, a summary table
//! (every query of each map once per planner, in this same process) prints the mean time per query,
//! expansions per query and the speed ratio to the baseline; a name filter skips the summary.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::cell::Cell as StdCell;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use criterion::{criterion_group, Criterion, Throughput};
use semnav_core::astar::{octile_cost, SearchArena, DIAGONAL_COST, STRAIGHT_COST};
use semnav_core::candidates::plan_candidates;
use semnav_core::distance::{Border, DistanceField};
use semnav_core::grid::{Cell, OccupancyGrid};
use semnav_core::movingai::{self, Query};
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{PlannerConfig, Scene};

#[path = "support/median.rs"]
mod median;
use median::median_of;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/movingai")
}

fn load(name: &str) -> (OccupancyGrid, Vec<Query>) {
    let dir = data_dir();
    let grid = movingai::load_map(
        &dir.join(format!("{name}.map")),
        semnav_core::limits::MAX_GRID_CELLS,
    )
    .unwrap();
    let queries = movingai::load_scen(&dir.join(format!("{name}.map.scen")), &grid).unwrap();
    (grid, queries)
}

/// All queries with the project's A*; returns total expansions.
fn run_ours(
    grid: &OccupancyGrid,
    queries: &[Query],
    arena: &mut SearchArena,
    path: &mut Vec<usize>,
) -> usize {
    let mut expansions = 0;
    for q in queries {
        let stats = arena.search(grid, q.start, q.goal, path).unwrap();
        expansions += stats.expansions;
        black_box(stats.cost);
    }
    expansions
}

/// All queries with `pathfinding::astar`, same moves, costs and heuristic; returns total expansions.
fn run_baseline(grid: &OccupancyGrid, queries: &[Query]) -> usize {
    let (w, h) = (grid.width() as i64, grid.height() as i64);
    let free = |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && grid.is_free((y * w + x) as usize);
    let expansions = StdCell::new(0usize);
    for q in queries {
        let goal = (q.goal.x as i64, q.goal.y as i64);
        let successors = |&(x, y): &(i64, i64)| {
            expansions.set(expansions.get() + 1);
            let (l, r, d, u) = (free(x - 1, y), free(x + 1, y), free(x, y - 1), free(x, y + 1));
            let s = STRAIGHT_COST;
            let g = DIAGONAL_COST;
            [
                l.then_some(((x - 1, y), s)),
                r.then_some(((x + 1, y), s)),
                d.then_some(((x, y - 1), s)),
                u.then_some(((x, y + 1), s)),
                (l && d && free(x - 1, y - 1)).then_some(((x - 1, y - 1), g)),
                (r && d && free(x + 1, y - 1)).then_some(((x + 1, y - 1), g)),
                (l && u && free(x - 1, y + 1)).then_some(((x - 1, y + 1), g)),
                (r && u && free(x + 1, y + 1)).then_some(((x + 1, y + 1), g)),
            ]
            .into_iter()
            .flatten()
        };
        let heuristic = |&(x, y): &(i64, i64)| {
            octile_cost(
                Cell {
                    x: x as usize,
                    y: y as usize,
                },
                Cell {
                    x: goal.0 as usize,
                    y: goal.1 as usize,
                },
            )
        };
        let found = pathfinding::prelude::astar(
            &(q.start.x as i64, q.start.y as i64),
            successors,
            heuristic,
            |p| *p == goal,
        );
        black_box(found.map(|f| f.1).unwrap());
    }
    expansions.get()
}

/// An example scenario's scene and planner settings.
fn example(name: &str) -> (Scene, PlannerConfig) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/{name}.yaml"));
    let s = scenario::load(&path, &ParseOptions::default()).unwrap();
    (s.scene, s.planner)
}

fn candidate_set(scene: &Scene, config: &PlannerConfig) -> usize {
    let mut planner = Planner::new(scene);
    let set = plan_candidates(
        &mut planner,
        scene,
        config,
        scene.robot.pose.position,
        &scene.goals,
    );
    set.candidates.len()
}

/// The queries in a fixed spread-out order (a stride coprime with their number), so that any prefix
/// samples every length bucket of the file, which is sorted by length.
fn spread(queries: Vec<Query>) -> Vec<Query> {
    let n = queries.len();
    let stride = (1..n)
        .rev()
        .find(|s| gcd(*s, n) == 1 && *s <= n * 5 / 8)
        .unwrap_or(1);
    (0..n).map(|k| queries[(k * stride) % n]).collect()
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Time per query: each iteration runs the next query, cycling through the spread-out order, for both
/// planners alike, so each estimate is the mean over a sample of all buckets (the summary below runs
/// every query once).
fn bench_astar(c: &mut Criterion) {
    for name in ["Berlin_0_512", "maze512-8-0"] {
        let (grid, queries) = load(name);
        let queries = spread(queries);
        let mut group = c.benchmark_group(format!("astar/{name}"));
        group.throughput(Throughput::Elements(1));
        group.sample_size(10);
        let mut arena = SearchArena::new();
        let mut path = Vec::new();
        let mut next = 0usize;
        group.bench_function("semnav", |b| {
            b.iter_custom(|iters| {
                let started = Instant::now();
                for _ in 0..iters {
                    run_ours(
                        &grid,
                        std::slice::from_ref(&queries[next % queries.len()]),
                        &mut arena,
                        &mut path,
                    );
                    next += 1;
                }
                started.elapsed()
            })
        });
        let mut next = 0usize;
        group.bench_function("pathfinding", |b| {
            b.iter_custom(|iters| {
                let started = Instant::now();
                for _ in 0..iters {
                    run_baseline(&grid, std::slice::from_ref(&queries[next % queries.len()]));
                    next += 1;
                }
                started.elapsed()
            })
        });
        group.finish();
    }
}

fn bench_edt(c: &mut Criterion) {
    let (grid, _) = load("Berlin_0_1024");
    c.bench_function("edt/Berlin_0_1024", |b| {
        b.iter(|| DistanceField::new(black_box(&grid), Border::Open))
    });
}

/// `scene` with a keepout of `keepout_m` on the obstacles whose id starts with `prefix`.
fn kept_out(scene: &Scene, prefix: &str, keepout_m: f64) -> Scene {
    let mut s = scene.clone();
    for o in s.obstacles.iter_mut().filter(|o| o.id.starts_with(prefix)) {
        o.keepout_m = Some(keepout_m);
    }
    s
}

/// Candidate sets, and the same with a keepout larger than every buffer on some obstacles (the spill;
/// the warehouse's pillars) beside them.
fn bench_candidates(c: &mut Criterion) {
    let (paper, paper_config) = example("toxic-spill");
    let paper_kept = kept_out(&paper, "spill", 0.15);
    c.bench_function("candidates/paper-arena-1m-1cm", |b| {
        b.iter(|| candidate_set(&paper, &paper_config))
    });
    c.bench_function("candidates/paper-arena-1m-1cm-keepout", |b| {
        b.iter(|| candidate_set(&paper_kept, &paper_config))
    });
    let (wh, wh_config) = example("warehouse");
    let wh_kept = kept_out(&wh, "pillar", 0.30);
    let mut group = c.benchmark_group("candidates");
    group.sample_size(10);
    group.bench_function("warehouse-20m-1cm", |b| b.iter(|| candidate_set(&wh, &wh_config)));
    group.bench_function("warehouse-20m-1cm-keepout", |b| {
        b.iter(|| candidate_set(&wh_kept, &wh_config))
    });
    group.finish();
}

/// The summary table: both planners on every query of each map, once each, in this process.
fn summary() {
    println!("\nsummary: every query once per planner, this process");
    println!(
        "{:<14} {:>7} {:>14} {:>16} {:>11} {:>11} {:>7}",
        "map", "queries", "semnav/query", "baseline/query", "exp semnav", "exp base", "ratio"
    );
    for name in ["Berlin_0_512", "maze512-8-0"] {
        let (grid, queries) = load(name);
        let mut arena = SearchArena::new();
        let mut path = Vec::new();
        let n = queries.len() as f64;
        let started = Instant::now();
        let ours_exp = run_ours(&grid, &queries, &mut arena, &mut path);
        let ours = started.elapsed();
        let started = Instant::now();
        let base_exp = run_baseline(&grid, &queries);
        let base = started.elapsed();
        println!(
            "{:<14} {:>7} {:>11.1} us {:>13.1} us {:>11.0} {:>11.0} {:>6.2}x",
            name,
            queries.len(),
            ours.as_secs_f64() * 1e6 / n,
            base.as_secs_f64() * 1e6 / n,
            ours_exp as f64 / n,
            base_exp as f64 / n,
            base.as_secs_f64() / ours.as_secs_f64()
        );
    }
    let (grid, _) = load("Berlin_0_1024");
    let edt = median_of(11, || {
        black_box(DistanceField::new(&grid, Border::Open));
    });
    println!("edt 1024x1024: {:.2} ms", edt.as_secs_f64() * 1e3);
    // The paper's arena and a large one: the example, what it is, its side, how many runs, how many
    // decimals.
    for (name, arena, side, runs, decimals) in [
        ("toxic-spill", "paper arena", "1 m", 101, 3),
        ("warehouse", "warehouse", "20 m", 5, 1),
    ] {
        let (scenario, config) = example(name);
        let t = median_of(runs, || {
            black_box(candidate_set(&scenario, &config));
        });
        println!(
            "candidates {arena} ({side} at 1 cm, {} candidates): {:.*} ms",
            candidate_set(&scenario, &config),
            decimals,
            t.as_secs_f64() * 1e3
        );
    }
}

criterion_group!(benches, bench_astar, bench_edt, bench_candidates);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    // A name filter (`cargo bench --bench planner -- edt`) runs just those benchmarks, without the summary.
    let filtered = std::env::args().skip(1).any(|a| !a.starts_with('-'));
    if !filtered {
        summary();
    }
}
