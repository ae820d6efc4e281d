//! The checks of a scenario file that its types cannot express, each problem tied to a key path.

use std::collections::HashMap;

use super::lines::LineIndex;
use super::wire::{FootprintFile, ScenarioFile};
use super::{ParseOptions, Problem, ProblemKind, FORMAT_VERSION};
use crate::limits;
use crate::scene::Arena;

struct Checker<'a> {
    index: &'a LineIndex,
    problems: Vec<Problem>,
}

impl Checker<'_> {
    fn report(&mut self, key: impl Into<String>, kind: ProblemKind) {
        let key = key.into();
        let pos = self.index.find(&key);
        self.problems.push(Problem {
            line: pos.map(|p| p.line),
            column: pos.map(|p| p.column),
            key,
            kind,
        });
    }

    /// Every value finite; returns whether they all were.
    fn finite(&mut self, key: &str, values: &[f64]) -> bool {
        match values.iter().find(|v| !v.is_finite()) {
            Some(&v) => {
                self.report(key, ProblemKind::NotFinite(v));
                false
            }
            None => true,
        }
    }

    fn positive(&mut self, key: &str, values: &[f64]) {
        if self.finite(key, values) {
            if let Some(&v) = values.iter().find(|v| **v <= 0.0) {
                self.report(key, ProblemKind::NotPositive(v));
            }
        }
    }

    fn non_negative(&mut self, key: &str, value: f64) {
        if self.finite(key, &[value]) && value < 0.0 {
            self.report(key, ProblemKind::Negative(value));
        }
    }

    /// At most `limit` of `what`, the limit named `limit_name`.
    fn at_most(
        &mut self,
        key: &str,
        what: &'static str,
        found: usize,
        limit: usize,
        limit_name: &'static str,
    ) {
        if found > limit {
            let kind = ProblemKind::TooMany {
                what,
                found,
                limit,
                limit_name,
            };
            self.report(key, kind);
        }
    }

    /// Ids unique and not empty within one list; the list's items are at `list[i]`.
    fn unique_ids<'s>(&mut self, list: &str, ids: impl Iterator<Item = &'s str>) {
        let mut seen: HashMap<&str, usize> = HashMap::new();
        for (i, id) in ids.enumerate() {
            let key = format!("{list}[{i}].id");
            if id.is_empty() {
                self.report(key, ProblemKind::EmptyId);
                continue;
            }
            match seen.get(id) {
                Some(&first) => {
                    let first_line = self
                        .index
                        .find(&format!("{list}[{first}].id"))
                        .map_or(0, |p| p.line);
                    self.report(
                        key,
                        ProblemKind::DuplicateId {
                            id: id.to_string(),
                            first_line,
                        },
                    );
                }
                None => {
                    seen.insert(id, i);
                }
            }
        }
    }
}

pub(super) fn validate(f: &ScenarioFile, options: &ParseOptions, index: &LineIndex) -> Vec<Problem> {
    let mut c = Checker {
        index,
        problems: Vec::new(),
    };
    if f.version != FORMAT_VERSION {
        c.report("version", ProblemKind::UnsupportedVersion(f.version));
    }

    c.positive("arena.size_m", &f.arena.size_m);
    c.positive("arena.resolution_m", &[f.arena.resolution_m]);
    let arena = Arena {
        size_m: f.arena.size_m,
        resolution_m: f.arena.resolution_m,
    };
    let arena_ok = arena
        .size_m
        .iter()
        .chain([&arena.resolution_m])
        .all(|v| v.is_finite() && *v > 0.0);
    if arena_ok {
        // The sides as the grid is built, each rounded up to a whole cell, before anything is allocated.
        let (cols, rows) = arena.grid_dims();
        if let Err(e) = limits::grid_cells(cols, rows, options.max_grid_cells) {
            c.report("arena.resolution_m", ProblemKind::GridTooLarge(e));
        }
    }

    let [x, y, heading] = f.robot.pose;
    if c.finite("robot.pose", &[x, y, heading]) && arena_ok && !arena.contains([x, y].into()) {
        let [w, h] = arena.size_m;
        c.report("robot.pose", ProblemKind::PoseOutsideArena { x, y, w, h });
    }
    match f.robot.footprint {
        FootprintFile::Circle { radius_m } => c.positive("robot.footprint.circle.radius_m", &[radius_m]),
        FootprintFile::Rect { length_m, width_m } => {
            c.positive("robot.footprint.rect.length_m", &[length_m]);
            c.positive("robot.footprint.rect.width_m", &[width_m]);
        }
    }

    c.at_most(
        "obstacles",
        "obstacles",
        f.obstacles.len(),
        options.max_obstacles,
        "max_obstacles",
    );
    c.unique_ids("obstacles", f.obstacles.iter().map(|o| o.id.as_str()));
    for (i, o) in f.obstacles.iter().enumerate() {
        let at = format!("obstacles[{i}]");
        let kinds = o.shape_kinds();
        if kinds.len() != 1 {
            c.report(at.clone(), ProblemKind::ShapeCount(kinds));
        }
        if let Some(k) = o.keepout_m {
            let key = format!("{at}.keepout_m");
            c.non_negative(&key, k);
            // A keepout the arena cannot hold shuts every path; its cells would not fit a grid.
            let diagonal_m = arena.size_m[0].hypot(arena.size_m[1]);
            if k.is_finite() && diagonal_m.is_finite() && k > diagonal_m {
                c.report(
                    key,
                    ProblemKind::BeyondArena {
                        found_m: k,
                        diagonal_m,
                    },
                );
            }
        }
        if let Some(r) = &o.rect {
            c.finite(&format!("{at}.rect.center"), &r.center);
            c.positive(&format!("{at}.rect.size"), &r.size);
            c.finite(&format!("{at}.rect.angle_rad"), &[r.angle_rad]);
        }
        if let Some(circle) = &o.circle {
            c.finite(&format!("{at}.circle.center"), &circle.center);
            c.positive(&format!("{at}.circle.radius_m"), &[circle.radius_m]);
        }
        if let Some(poly) = &o.polygon {
            let key = format!("{at}.polygon");
            if poly.len() < 3 {
                c.report(key.clone(), ProblemKind::TooFewVertices(poly.len()));
            }
            let limit = options.max_polygon_vertices;
            c.at_most(&key, "vertices", poly.len(), limit, "max_polygon_vertices");
            let flat: Vec<f64> = poly.iter().flatten().copied().collect();
            c.finite(&key, &flat);
        }
    }

    let mut keepouts: Vec<f64> = f.obstacles.iter().filter_map(|o| o.keepout_m).collect();
    keepouts.sort_by(f64::total_cmp);
    keepouts.dedup();
    let limit = options.max_keepouts;
    c.at_most(
        "obstacles",
        "distinct keepout_m values",
        keepouts.len(),
        limit,
        "max_keepouts",
    );

    c.unique_ids("goals", f.goals.iter().map(|g| g.id.as_str()));
    for (i, g) in f.goals.iter().enumerate() {
        c.finite(&format!("goals[{i}].position"), &g.position);
    }

    let known_goals = f
        .goals
        .iter()
        .map(|g| g.id.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    for (i, stage) in f.mission.iter().enumerate() {
        let Some(e) = &stage.expect else { continue };
        let at = format!("mission[{i}].expect");
        if !f.goals.iter().any(|g| g.id == e.goal) {
            c.report(
                format!("{at}.goal"),
                ProblemKind::UnknownGoal {
                    id: e.goal.clone(),
                    known: known_goals.clone(),
                },
            );
        }
        if let Some(a) = &e.avoid {
            for (j, id) in a.obstacles.iter().enumerate() {
                if !f.obstacles.iter().any(|o| &o.id == id) {
                    c.report(
                        format!("{at}.avoid.obstacles[{j}]"),
                        ProblemKind::UnknownObstacle(id.clone()),
                    );
                }
            }
            c.positive(&format!("{at}.avoid.min_distance_m"), &[a.min_distance_m]);
        }
    }

    if let Some(p) = &f.planner {
        if let Some(b) = &p.buffers_cells {
            if b.is_empty() {
                c.report("planner.buffers_cells", ProblemKind::Empty);
            }
            let mut sorted = b.clone();
            sorted.sort_unstable();
            if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
                c.report("planner.buffers_cells", ProblemKind::Repeated(w[0].to_string()));
            }
            let limit = options.max_buffer_cells;
            if let Some(&found) = sorted.last().filter(|&&b| b > limit) {
                c.report(
                    "planner.buffers_cells",
                    ProblemKind::BufferTooLarge { found, limit },
                );
            }
        }
        if let Some(v) = p.goal_tolerance_m {
            c.positive("planner.goal_tolerance_m", &[v]);
            // A tolerance the arena cannot hold makes every goal reached where the robot stands.
            let diagonal_m = arena.size_m[0].hypot(arena.size_m[1]);
            if arena_ok && v.is_finite() && v > diagonal_m {
                c.report(
                    "planner.goal_tolerance_m",
                    ProblemKind::BeyondArena {
                        found_m: v,
                        diagonal_m,
                    },
                );
            }
        }
        if let Some(v) = p.turn_threshold_deg {
            c.positive("planner.turn_threshold_deg", &[v]);
        }
        if let Some(v) = p.near_path_m {
            c.non_negative("planner.near_path_m", v);
        }
        if let Some(v) = p.near_goal_m {
            c.non_negative("planner.near_goal_m", v);
        }
    }
    c.problems
}
