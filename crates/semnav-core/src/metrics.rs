//! Measurements of a path: length, turns, clearance along it (from the distance field), the narrowest
//! passage it goes through, the obstacles near it, and how far it strays from another path.
//!
//! Every number is finite: where a quantity does not exist (no obstacle anywhere, no passage) it is `None`.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::distance::{DistanceField, FAR_SQ};
use crate::geometry::{point_segment_distance, Point2};
use crate::grid::OccupancyGrid;
use crate::scene::Obstacle;

/// Total length of a polyline, metres.
pub fn length_m(waypoints: &[Point2]) -> f64 {
    waypoints.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// Number of turns: places where the heading changes by more than `threshold_deg`. A bend made of
/// several vertices joined by segments shorter than `merge_within_m` is one manoeuvre: its heading
/// changes are summed (with sign) and it counts once, if the sum exceeds the threshold.
pub fn turns(waypoints: &[Point2], threshold_deg: f64, merge_within_m: f64) -> usize {
    let segments: Vec<(f64, f64)> = waypoints
        .windows(2)
        .map(|w| w[1].minus(w[0]))
        .filter(|d| d.norm() > 0.0)
        .map(|d| (d.y.atan2(d.x), d.norm()))
        .collect();
    let mut count = 0;
    let mut bend_rad = 0.0;
    for k in 1..segments.len() {
        let mut delta = segments[k].0 - segments[k - 1].0;
        if delta > std::f64::consts::PI {
            delta -= std::f64::consts::TAU;
        } else if delta < -std::f64::consts::PI {
            delta += std::f64::consts::TAU;
        }
        bend_rad += delta;
        // The bend goes on through the next vertex if the segment to it is short.
        let continues = k + 1 < segments.len() && segments[k].1 < merge_within_m;
        if !continues {
            if bend_rad.abs().to_degrees() > threshold_deg {
                count += 1;
            }
            bend_rad = 0.0;
        }
    }
    count
}

/// Points along a polyline no more than `step_m` apart, both ends included.
pub fn samples(waypoints: &[Point2], step_m: f64) -> Vec<Point2> {
    let mut out = Vec::new();
    if let Some(first) = waypoints.first() {
        out.push(*first);
    }
    for w in waypoints.windows(2) {
        let len = w[0].distance(w[1]);
        let n = (len / step_m).ceil().max(1.0) as usize;
        for k in 1..=n {
            out.push(w[0].plus(w[1].minus(w[0]).scale(k as f64 / n as f64)));
        }
    }
    out
}

/// Minimum and length-weighted mean clearance from the footprint's edge (centre-line clearance less
/// `footprint_radius_m`) along the path, metres, sampled every half cell. `None` when the field has no
/// obstacle at all. Negative values mean the footprint overlaps an occupied cell.
pub fn clearance_m(
    grid: &OccupancyGrid,
    field: &DistanceField,
    waypoints: &[Point2],
    footprint_radius_m: f64,
) -> Option<(f64, f64)> {
    let pts = samples(waypoints, field.resolution_m() / 2.0);
    let clearance = |p: &Point2| {
        let cell = grid.cell_at(*p)?;
        field
            .clearance_m(grid.index(cell))
            .map(|c| c - footprint_radius_m)
    };
    let values: Vec<f64> = pts.iter().map(clearance).collect::<Option<Vec<_>>>()?;
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    // Trapezoidal mean over arc length; a zero-length path has its one value as the mean.
    let mut total = 0.0;
    let mut weighted = 0.0;
    for (k, pair) in pts.windows(2).enumerate() {
        let len = pair[0].distance(pair[1]);
        total += len;
        weighted += len * (values[k] + values[k + 1]) / 2.0;
    }
    let mean = if total > 0.0 { weighted / total } else { min };
    min.is_finite().then_some((min, mean))
}

/// The narrowest gap a path passes through.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Passage {
    /// Free width across the path between occupied cells' edges, metres.
    pub width_m: f64,
    /// Where on the path, world frame.
    pub at_m: [f64; 2],
}

/// Passages wider than this on either side are not measured, metres.
pub const PASSAGE_RAY_CAP_M: f64 = 1.0;

/// The narrowest passage along the path: at samples one cell apart, rays cast both ways perpendicular to
/// the path until they meet an occupied cell (or leave the grid: the arena wall); the width is the sum of
/// both rays. Samples where a ray goes further than [`PASSAGE_RAY_CAP_M`] are skipped; `None` if all are.
pub fn narrowest_passage(
    grid: &OccupancyGrid,
    field: &DistanceField,
    waypoints: &[Point2],
) -> Option<Passage> {
    let res = grid.resolution_m();
    let mut best: Option<Passage> = None;
    for seg in waypoints.windows(2) {
        let d = seg[1].minus(seg[0]);
        let len = d.norm();
        if len == 0.0 {
            continue;
        }
        let normal = Point2::new(-d.y / len, d.x / len);
        for p in samples(&[seg[0], seg[1]], res) {
            let left = ray_to_blocked(grid, field, p, normal);
            let right = ray_to_blocked(grid, field, p, normal.scale(-1.0));
            if let (Some(l), Some(r)) = (left, right) {
                let width_m = l + r;
                if best.is_none_or(|b| width_m < b.width_m) {
                    best = Some(Passage {
                        width_m,
                        at_m: p.into(),
                    });
                }
            }
        }
    }
    best
}

/// Distance from `from` along unit `dir` to the first occupied cell or the grid's edge, metres; `None`
/// beyond [`PASSAGE_RAY_CAP_M`]. Sphere tracing on the distance field: from a point whose cell is `d`
/// cells from the nearest occupied cell's centre, nothing occupied lies within `d - sqrt 2` cells, so the
/// ray jumps that far less a little; near obstacles it creeps a quarter cell at a time, which is also
/// its accuracy.
fn ray_to_blocked(grid: &OccupancyGrid, field: &DistanceField, from: Point2, dir: Point2) -> Option<f64> {
    let res = grid.resolution_m();
    let mut t = 0.0;
    while t <= PASSAGE_RAY_CAP_M {
        let Some(c) = grid.cell_at(from.plus(dir.scale(t))) else {
            return Some(t);
        };
        let d_sq = field.dist_sq_cells(grid.index(c));
        if d_sq == 0 {
            return Some(t);
        }
        let jump_cells = if d_sq == FAR_SQ {
            PASSAGE_RAY_CAP_M / res
        } else {
            (d_sq as f64).sqrt() - 1.5
        };
        t += jump_cells.max(0.25) * res;
    }
    None
}

/// An obstacle close to a path or a goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NearbyObstacle {
    /// Its id.
    pub id: String,
    /// Its label, if any.
    pub label: Option<String>,
    /// `rect`, `circle` or `polygon`.
    pub shape: Cow<'static, str>,
    /// Distance, metres (see the function that produced it for from what).
    pub distance_m: f64,
    /// Length and width of its smallest enclosing rectangle, metres (length >= width).
    pub size_m: [f64; 2],
    /// Length over width (1 for a disc); `None` for a degenerate shape of zero width.
    pub aspect_ratio: Option<f64>,
}

fn nearby(o: &Obstacle, distance_m: f64) -> NearbyObstacle {
    let size_m = o.shape.extent_m();
    NearbyObstacle {
        id: o.id.clone(),
        label: o.label.clone(),
        shape: Cow::Borrowed(o.shape.kind()),
        distance_m,
        size_m,
        aspect_ratio: (size_m[1] > 0.0).then(|| size_m[0] / size_m[1]),
    }
}

/// The distance from `o`'s outline to the polyline through `waypoints`, metres.
fn distance_to_path_m(o: &Obstacle, waypoints: &[Point2]) -> f64 {
    match waypoints {
        [single] => o.shape.distance_to_point(*single),
        _ => waypoints
            .windows(2)
            .map(|w| o.shape.distance_to_segment(w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

/// Obstacles whose edge comes within `within_m` of the footprint's edge along the path (centre-line
/// distance less `footprint_radius_m`), nearest first.
pub fn obstacles_near_path(
    obstacles: &[Obstacle],
    waypoints: &[Point2],
    footprint_radius_m: f64,
    within_m: f64,
) -> Vec<NearbyObstacle> {
    let mut out: Vec<NearbyObstacle> = obstacles
        .iter()
        .filter_map(|o| {
            let d = distance_to_path_m(o, waypoints) - footprint_radius_m;
            (d <= within_m).then(|| nearby(o, d))
        })
        .collect();
    out.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
    out
}

/// An obstacle with a keepout of its own, and how far a path keeps from it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeptOut {
    /// The obstacle's id.
    pub id: String,
    /// Its keepout, metres beyond the footprint.
    pub keepout_m: f64,
    /// The path's clearance from it, from the footprint's edge, metres.
    pub clearance_m: f64,
}

/// Each obstacle with a keepout and the clearance of the path through `waypoints` from it, in the
/// scene's order.
pub fn kept_out(obstacles: &[Obstacle], waypoints: &[Point2], footprint_radius_m: f64) -> Vec<KeptOut> {
    obstacles
        .iter()
        .filter_map(|o| {
            o.keepout_m.map(|keepout_m| KeptOut {
                id: o.id.clone(),
                keepout_m,
                clearance_m: distance_to_path_m(o, waypoints) - footprint_radius_m,
            })
        })
        .collect()
}

/// Obstacles whose edge is within `within_m` of `point`, nearest first.
pub fn obstacles_near_point(obstacles: &[Obstacle], point: Point2, within_m: f64) -> Vec<NearbyObstacle> {
    obstacles_near_path(obstacles, &[point], 0.0, within_m)
}

/// The largest distance from a point of `path` to the polyline `reference`, metres (sampled every
/// `step_m`).
pub fn deviation_m(path: &[Point2], reference: &[Point2], step_m: f64) -> f64 {
    let dist = |p: Point2| match reference {
        [] => f64::INFINITY,
        [only] => p.distance(*only),
        _ => reference
            .windows(2)
            .map(|w| point_segment_distance(p, w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    };
    samples(path, step_m).into_iter().map(dist).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turns_and_length() {
        let p = |x, y| Point2::new(x, y);
        let zig = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(1.1, 2.0)];
        assert_eq!(
            turns(&zig, 15.0, 0.0),
            1,
            "90 degrees counts, ~6 degrees does not"
        );
        // A quarter circle in five short facets: four 18-degree changes unmerged, one 90-degree bend merged.
        let arc: Vec<Point2> = (0..=6)
            .map(|k| {
                let a = (k.min(5) as f64) * std::f64::consts::FRAC_PI_2 / 5.0;
                if k == 6 {
                    p(1.0, 2.0)
                } else {
                    p(a.sin(), 1.0 - a.cos())
                }
            })
            .collect();
        let arc = [vec![p(-1.0, 0.0)], arc].concat();
        assert_eq!(
            turns(&arc, 15.0, 0.0),
            4,
            "18-degree changes count, the 9-degree ends do not"
        );
        assert_eq!(turns(&arc, 15.0, 0.5), 1);
        assert!((length_m(&zig[..3]) - 2.0).abs() < 1e-12);
        let s = samples(&[p(0.0, 0.0), p(1.0, 0.0)], 0.3);
        assert_eq!(s.len(), 5);
        assert!(
            (deviation_m(&[p(0.0, 1.0), p(1.0, 1.0)], &[p(0.0, 0.0), p(1.0, 0.0)], 0.1) - 1.0).abs() < 1e-12
        );
    }
}
