//! Collision checking of any polyline (a planned path, or waypoints a language model proposed) against
//! the scene's real obstacle shapes and the arena walls, with the robot's footprint.
//!
//! Motion model: the robot turns in place at the start and at every waypoint, sweeping the disc of its
//! circumscribed radius, and walks straight between them facing the segment, sweeping its footprint
//! along it (a capsule for a circular footprint, a rectangle for a rectangular one). The tests are exact
//! geometry, not a grid, so a rasterization's conservative cells never cause a false collision.

use serde::{Deserialize, Serialize};

use crate::geometry::{point_in_polygon, point_segment_distance, segments_intersect, Point2, Shape};
use crate::scene::{Arena, Footprint, Pose2, Scene};

/// What a collision hit.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Hit {
    /// An obstacle, by id.
    Obstacle {
        /// The obstacle's id.
        id: String,
    },
    /// The arena's edge.
    ArenaEdge,
}

impl std::fmt::Display for Hit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Hit::Obstacle { id } => write!(f, "obstacle '{id}'"),
            Hit::ArenaEdge => f.write_str("the arena edge"),
        }
    }
}

/// The first collision along a polyline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Collision {
    /// Segment index: 0 is from the robot's position to the first waypoint.
    pub segment: usize,
    /// What was hit.
    pub hit: Hit,
    /// The robot's position when the footprint first touches it (to within a quarter of `step_m`).
    pub at_m: Point2,
}

/// The robot's outline placed at one position and heading, or swept along a segment.
enum Swept {
    Disc { center: Point2, radius_m: f64 },
    Capsule { a: Point2, b: Point2, radius_m: f64 },
    Polygon(Vec<Point2>),
}

fn oriented_rect(center: Point2, dir: Point2, length_m: f64, width_m: f64) -> Vec<Point2> {
    let u = dir;
    let v = Point2::new(-dir.y, dir.x);
    let (hl, hw) = (length_m / 2.0, width_m / 2.0);
    [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
        .iter()
        .map(|&(l, w)| center.plus(u.scale(l)).plus(v.scale(w)))
        .collect()
}

impl Swept {
    fn along(footprint: Footprint, a: Point2, b: Point2) -> Swept {
        match footprint {
            Footprint::Circle { radius_m } => Swept::Capsule { a, b, radius_m },
            Footprint::Rect { length_m, width_m } => {
                let d = b.minus(a);
                let len = d.norm();
                if len == 0.0 {
                    return Swept::Disc {
                        center: a,
                        radius_m: footprint.circumscribed_radius_m(),
                    };
                }
                let mid = a.plus(d.scale(0.5));
                Swept::Polygon(oriented_rect(mid, d.scale(1.0 / len), len + length_m, width_m))
            }
        }
    }

    /// The footprint standing at `p` facing `dir` (unit).
    fn at(footprint: Footprint, p: Point2, dir: Point2) -> Swept {
        match footprint {
            Footprint::Circle { radius_m } => Swept::Disc { center: p, radius_m },
            Footprint::Rect { length_m, width_m } => Swept::Polygon(oriented_rect(p, dir, length_m, width_m)),
        }
    }

    fn hits(&self, shape: &Shape) -> bool {
        match self {
            Swept::Disc { center, radius_m } => shape.distance_to_point(*center) < *radius_m,
            Swept::Capsule { a, b, radius_m } => shape.distance_to_segment(*a, *b) < *radius_m,
            Swept::Polygon(poly) => polygon_hits(poly, shape),
        }
    }

    fn leaves(&self, arena: &Arena) -> bool {
        let outside = |p: Point2, margin: f64| {
            p.x - margin < 0.0
                || p.y - margin < 0.0
                || p.x + margin > arena.size_m[0]
                || p.y + margin > arena.size_m[1]
        };
        match self {
            Swept::Disc { center, radius_m } => outside(*center, *radius_m),
            Swept::Capsule { a, b, radius_m } => outside(*a, *radius_m) || outside(*b, *radius_m),
            Swept::Polygon(poly) => poly.iter().any(|p| outside(*p, 0.0)),
        }
    }
}

fn polygon_hits(poly: &[Point2], shape: &Shape) -> bool {
    let n = poly.len();
    let edge = |i: usize| (poly[i], poly[(i + 1) % n]);
    match shape {
        Shape::Circle { center, radius_m } => {
            point_in_polygon(*center, poly)
                || (0..n).any(|i| point_segment_distance(*center, edge(i).0, edge(i).1) < *radius_m)
        }
        _ => {
            let other = shape.vertices();
            let m = other.len();
            other.iter().any(|p| point_in_polygon(*p, poly))
                || poly.iter().any(|p| point_in_polygon(*p, &other))
                || (0..n).any(|i| {
                    (0..m).any(|j| segments_intersect(edge(i).0, edge(i).1, other[j], other[(j + 1) % m]))
                })
        }
    }
}

/// The first collision of the robot following `start`, then `waypoints`, or `None` if the whole motion
/// is clear. `step_m` is the resolution of the reported contact position (the arena's cell size is a
/// good choice); whether a collision happens does not depend on it.
pub fn first_collision(scene: &Scene, start: Point2, waypoints: &[Point2], step_m: f64) -> Option<Collision> {
    let footprint = scene.robot.footprint;
    let turn_radius = footprint.circumscribed_radius_m();
    let mut from = start;
    for (segment, &to) in waypoints.iter().enumerate() {
        // Turning in place at the segment's start, then walking it.
        let turn = Swept::Disc {
            center: from,
            radius_m: turn_radius,
        };
        let walk = Swept::along(footprint, from, to);
        let turn_hit = hit_by(scene, &turn);
        if let Some(hit) = turn_hit {
            return Some(Collision {
                segment,
                hit,
                at_m: from,
            });
        }
        if let Some(hit) = first_hit_along(scene, footprint, &walk, from, to, step_m) {
            return Some(Collision {
                segment,
                hit: hit.0,
                at_m: hit.1,
            });
        }
        from = to;
    }
    None
}

/// What the robot's footprint touches standing at `pose` (heading included), if anything: obstacles in
/// scene order, then the arena edge. For simulators that move the robot step by step.
pub fn footprint_hit(scene: &Scene, pose: Pose2) -> Option<Hit> {
    let dir = Point2::new(pose.heading_rad.cos(), pose.heading_rad.sin());
    hit_by(scene, &Swept::at(scene.robot.footprint, pose.position, dir))
}

/// Whether a swept region hits anything; obstacles in scene order, then the arena edge.
fn hit_by(scene: &Scene, swept: &Swept) -> Option<Hit> {
    scene
        .obstacles
        .iter()
        .find(|o| swept.hits(&o.shape))
        .map(|o| Hit::Obstacle { id: o.id.clone() })
        .or_else(|| swept.leaves(&scene.arena).then_some(Hit::ArenaEdge))
}

/// Among everything the walk from `a` to `b` hits, the one touched first and where.
fn first_hit_along(
    scene: &Scene,
    footprint: Footprint,
    walk: &Swept,
    a: Point2,
    b: Point2,
    step_m: f64,
) -> Option<(Hit, Point2)> {
    let mut hits: Vec<(Hit, Option<&Shape>)> = scene
        .obstacles
        .iter()
        .filter(|o| walk.hits(&o.shape))
        .map(|o| (Hit::Obstacle { id: o.id.clone() }, Some(&o.shape)))
        .collect();
    if walk.leaves(&scene.arena) {
        hits.push((Hit::ArenaEdge, None));
    }
    if hits.is_empty() {
        return None;
    }
    let d = b.minus(a);
    let len = d.norm();
    let dir = if len > 0.0 {
        d.scale(1.0 / len)
    } else {
        Point2::new(1.0, 0.0)
    };
    let steps = ((len / (step_m / 4.0)).ceil() as usize).max(1);
    let touches = |shape: Option<&Shape>, p: Point2| {
        let at = Swept::at(footprint, p, dir);
        match shape {
            Some(s) => at.hits(s),
            None => at.leaves(&scene.arena),
        }
    };
    let mut best: Option<(usize, Hit)> = None;
    for (hit, shape) in hits {
        // The swept test is exact; sampling only locates the contact, so a grazing hit that falls between
        // samples is placed at the segment's end.
        let k = (0..=steps)
            .find(|&k| touches(shape, a.plus(d.scale(k as f64 / steps as f64))))
            .unwrap_or(steps);
        if best.as_ref().is_none_or(|(bk, _)| k < *bk) {
            best = Some((k, hit));
        }
    }
    best.map(|(k, hit)| (hit, a.plus(d.scale(k as f64 / steps as f64))))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Obstacle, Pose2, Robot};

    fn scene(footprint: Footprint) -> Scene {
        Scene {
            arena: Arena {
                size_m: [1.0, 1.0],
                resolution_m: 0.01,
            },
            robot: Robot {
                pose: Pose2 {
                    position: Point2::new(0.1, 0.5),
                    heading_rad: 0.0,
                },
                footprint,
            },
            obstacles: vec![
                Obstacle {
                    id: "box".into(),
                    shape: Shape::Rect {
                        center: Point2::new(0.5, 0.5),
                        size: [0.2, 0.2],
                        angle_rad: 0.0,
                    },
                    label: None,
                    keepout_m: None,
                },
                Obstacle {
                    id: "rock".into(),
                    shape: Shape::Circle {
                        center: Point2::new(0.5, 0.85),
                        radius_m: 0.05,
                    },
                    label: None,
                    keepout_m: None,
                },
            ],
            goals: vec![],
        }
    }

    const DISC: Footprint = Footprint::Circle { radius_m: 0.05 };

    #[test]
    fn straight_through_the_box_collides_in_segment_zero() {
        let s = scene(DISC);
        let c = first_collision(&s, Point2::new(0.1, 0.5), &[Point2::new(0.9, 0.5)], 0.01).unwrap();
        assert_eq!(c.segment, 0);
        assert_eq!(c.hit, Hit::Obstacle { id: "box".into() });
        // The disc of radius 5 cm touches the box's left edge (x = 0.4) when its centre reaches 0.35.
        assert!((c.at_m.x - 0.35).abs() < 0.005, "{:?}", c.at_m);
    }

    #[test]
    fn clear_detour_and_later_segment_collision() {
        let s = scene(DISC);
        let around = [
            Point2::new(0.2, 0.3),
            Point2::new(0.8, 0.3),
            Point2::new(0.9, 0.5),
        ];
        assert_eq!(first_collision(&s, Point2::new(0.1, 0.5), &around, 0.01), None);
        let via_rock = [
            Point2::new(0.2, 0.7),
            Point2::new(0.2, 0.85),
            Point2::new(0.9, 0.85),
        ];
        let c = first_collision(&s, Point2::new(0.1, 0.5), &via_rock, 0.01).unwrap();
        assert_eq!(
            (c.segment, c.hit.clone()),
            (2, Hit::Obstacle { id: "rock".into() })
        );
    }

    #[test]
    fn grazing_by_footprint_not_by_centre() {
        let s = scene(DISC);
        // Centre line 4 cm below the box: clear for a point, not for a 5 cm disc.
        let c = first_collision(&s, Point2::new(0.1, 0.36), &[Point2::new(0.9, 0.36)], 0.01).unwrap();
        assert_eq!(c.hit, Hit::Obstacle { id: "box".into() });
        assert_eq!(
            first_collision(&s, Point2::new(0.1, 0.34), &[Point2::new(0.9, 0.34)], 0.01),
            None
        );
    }

    #[test]
    fn footprint_at_a_pose() {
        let s = scene(Footprint::Rect {
            length_m: 0.20,
            width_m: 0.11,
        });
        let pose = |x, y, heading_rad| Pose2 {
            position: Point2::new(x, y),
            heading_rad,
        };
        // 0.33 m from the box's left edge (x = 0.4): clear facing along y, touching facing along x.
        assert_eq!(
            footprint_hit(&s, pose(0.32, 0.5, std::f64::consts::FRAC_PI_2)),
            None
        );
        assert_eq!(
            footprint_hit(&s, pose(0.32, 0.5, 0.0)),
            Some(Hit::Obstacle { id: "box".into() })
        );
        assert_eq!(footprint_hit(&s, pose(0.05, 0.8, 0.0)), Some(Hit::ArenaEdge));
    }

    #[test]
    fn arena_edge_and_rect_footprint() {
        let s = scene(DISC);
        let c = first_collision(&s, Point2::new(0.1, 0.1), &[Point2::new(0.1, 0.02)], 0.01).unwrap();
        assert_eq!(c.hit, Hit::ArenaEdge);
        // A 20 x 11 cm rectangle walking along y = 0.33 clears the box by 1.5 cm with its side (half width
        // 5.5 cm) but turning in place at (0.1, 0.33) sweeps its 11.4 cm circumscribed disc: still clear.
        let rect = scene(Footprint::Rect {
            length_m: 0.20,
            width_m: 0.11,
        });
        assert_eq!(
            first_collision(&rect, Point2::new(0.12, 0.33), &[Point2::new(0.88, 0.33)], 0.01),
            None
        );
        let c = first_collision(&rect, Point2::new(0.12, 0.36), &[Point2::new(0.88, 0.36)], 0.01).unwrap();
        assert_eq!(c.hit, Hit::Obstacle { id: "box".into() });
    }
}
