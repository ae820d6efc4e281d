//! Plane geometry in the world frame (metres): points, segments and the obstacle shapes of a scene.
//!
//! Only the few primitives the planner needs: distances between points, segments and shapes, point in
//! polygon, and segment-against-box clipping for rasterization. Hand-written rather than taken from `geo`
//! because these dozen functions are allocation-free, used in the rasterizer's inner loop, and keep
//! `semnav-core` building in seconds.

use serde::{Deserialize, Serialize};

/// A point or vector in the world frame, metres.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(from = "[f64; 2]", into = "[f64; 2]")]
pub struct Point2 {
    /// x, metres (right).
    pub x: f64,
    /// y, metres (up).
    pub y: f64,
}

impl From<[f64; 2]> for Point2 {
    fn from([x, y]: [f64; 2]) -> Self {
        Point2 { x, y }
    }
}

impl From<Point2> for [f64; 2] {
    fn from(p: Point2) -> Self {
        [p.x, p.y]
    }
}

impl Point2 {
    /// A point from its coordinates in metres.
    pub const fn new(x: f64, y: f64) -> Self {
        Point2 { x, y }
    }
    /// Vector difference `self - other`.
    pub fn minus(self, other: Point2) -> Point2 {
        Point2::new(self.x - other.x, self.y - other.y)
    }
    /// Vector sum.
    pub fn plus(self, other: Point2) -> Point2 {
        Point2::new(self.x + other.x, self.y + other.y)
    }
    /// Scaled vector.
    pub fn scale(self, k: f64) -> Point2 {
        Point2::new(self.x * k, self.y * k)
    }
    /// Dot product.
    pub fn dot(self, other: Point2) -> f64 {
        self.x * other.x + self.y * other.y
    }
    /// z component of the cross product.
    pub fn cross(self, other: Point2) -> f64 {
        self.x * other.y - self.y * other.x
    }
    /// Euclidean norm.
    pub fn norm(self) -> f64 {
        self.x.hypot(self.y)
    }
    /// Euclidean distance to `other`.
    pub fn distance(self, other: Point2) -> f64 {
        self.minus(other).norm()
    }
    /// This vector rotated counter-clockwise by `angle_rad`.
    pub fn rotated(self, angle_rad: f64) -> Point2 {
        let (s, c) = angle_rad.sin_cos();
        Point2::new(c * self.x - s * self.y, s * self.x + c * self.y)
    }
}

/// Distance from point `p` to the closed segment `a`-`b`.
pub fn point_segment_distance(p: Point2, a: Point2, b: Point2) -> f64 {
    let ab = b.minus(a);
    let len_sq = ab.dot(ab);
    if len_sq == 0.0 {
        return p.distance(a);
    }
    let t = (p.minus(a).dot(ab) / len_sq).clamp(0.0, 1.0);
    p.distance(a.plus(ab.scale(t)))
}

/// Whether the closed segments `a`-`b` and `c`-`d` intersect (touching counts).
pub fn segments_intersect(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let o1 = b.minus(a).cross(c.minus(a));
    let o2 = b.minus(a).cross(d.minus(a));
    let o3 = d.minus(c).cross(a.minus(c));
    let o4 = d.minus(c).cross(b.minus(c));
    if ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
        && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
    {
        return true;
    }
    let on = |p: Point2, q: Point2, r: Point2, o: f64| {
        o == 0.0 && r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4)
}

/// Distance between the closed segments `a`-`b` and `c`-`d` (0 when they intersect).
pub fn segment_segment_distance(a: Point2, b: Point2, c: Point2, d: Point2) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// Whether `p` lies inside the simple polygon `vertices` (even-odd rule; boundary points may go either way).
pub fn point_in_polygon(p: Point2, vertices: &[Point2]) -> bool {
    let mut inside = false;
    let n = vertices.len();
    for i in 0..n {
        let a = vertices[i];
        let b = vertices[(i + 1) % n];
        if (a.y > p.y) != (b.y > p.y) {
            let x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if p.x < x_cross {
                inside = !inside;
            }
        }
    }
    inside
}

/// Whether the segment `a`-`b` meets the open axis-aligned box `(min, max)` (Liang-Barsky clipping).
pub fn segment_meets_open_box(a: Point2, b: Point2, min: Point2, max: Point2) -> bool {
    let d = b.minus(a);
    let mut t0 = 0.0_f64;
    let mut t1 = 1.0_f64;
    for (p, q) in [
        (-d.x, a.x - min.x),
        (d.x, max.x - a.x),
        (-d.y, a.y - min.y),
        (d.y, max.y - a.y),
    ] {
        if p == 0.0 {
            if q <= 0.0 {
                return false;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 >= t1 {
                return false;
            }
        }
    }
    true
}

/// An obstacle's outline in the world frame.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A rectangle of `size` (along its own x, then y) centred on `center`, rotated by `angle_rad`.
    Rect {
        /// Centre, metres.
        center: Point2,
        /// Width along the rectangle's own x axis and height along its y axis, metres.
        size: [f64; 2],
        /// Counter-clockwise rotation, radians.
        angle_rad: f64,
    },
    /// A disc.
    Circle {
        /// Centre, metres.
        center: Point2,
        /// Radius, metres.
        radius_m: f64,
    },
    /// A simple polygon, vertices in order (either orientation).
    Polygon(Vec<Point2>),
}

/// Minimum and maximum corners of an axis-aligned bounding box, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Lower-left corner.
    pub min: Point2,
    /// Upper-right corner.
    pub max: Point2,
}

impl Shape {
    /// The rectangle's four corners, counter-clockwise; the polygon's own vertices; empty for a circle.
    pub fn vertices(&self) -> Vec<Point2> {
        match self {
            Shape::Rect {
                center,
                size,
                angle_rad,
            } => {
                let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
                [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                    .iter()
                    .map(|&(x, y)| center.plus(Point2::new(x, y).rotated(*angle_rad)))
                    .collect()
            }
            Shape::Circle { .. } => Vec::new(),
            Shape::Polygon(v) => v.clone(),
        }
    }

    /// The shape's bounding box.
    pub fn aabb(&self) -> Aabb {
        match self {
            Shape::Circle { center, radius_m } => Aabb {
                min: Point2::new(center.x - radius_m, center.y - radius_m),
                max: Point2::new(center.x + radius_m, center.y + radius_m),
            },
            _ => {
                let v = self.vertices();
                let mut min = Point2::new(f64::INFINITY, f64::INFINITY);
                let mut max = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
                for p in v {
                    min = Point2::new(min.x.min(p.x), min.y.min(p.y));
                    max = Point2::new(max.x.max(p.x), max.y.max(p.y));
                }
                Aabb { min, max }
            }
        }
    }

    /// Distance from `p` to the shape (0 inside or on it).
    pub fn distance_to_point(&self, p: Point2) -> f64 {
        match self {
            Shape::Circle { center, radius_m } => (p.distance(*center) - radius_m).max(0.0),
            _ => polygon_distance_to_segment(&self.vertices(), p, p),
        }
    }

    /// Distance from the closed segment `a`-`b` to the shape (0 when they touch or overlap).
    pub fn distance_to_segment(&self, a: Point2, b: Point2) -> f64 {
        match self {
            Shape::Circle { center, radius_m } => (point_segment_distance(*center, a, b) - radius_m).max(0.0),
            _ => polygon_distance_to_segment(&self.vertices(), a, b),
        }
    }

    /// Length and width of the shape's smallest enclosing rectangle (length >= width), metres.
    pub fn extent_m(&self) -> [f64; 2] {
        match self {
            Shape::Circle { radius_m, .. } => [2.0 * radius_m, 2.0 * radius_m],
            Shape::Rect { size, .. } => [size[0].max(size[1]), size[0].min(size[1])],
            Shape::Polygon(v) => min_area_rect_extent(v),
        }
    }

    /// A short name of the shape's kind: `rect`, `circle` or `polygon`.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Rect { .. } => "rect",
            Shape::Circle { .. } => "circle",
            Shape::Polygon(_) => "polygon",
        }
    }
}

fn polygon_distance_to_segment(vertices: &[Point2], a: Point2, b: Point2) -> f64 {
    if point_in_polygon(a, vertices) || point_in_polygon(b, vertices) {
        return 0.0;
    }
    let n = vertices.len();
    (0..n)
        .map(|i| segment_segment_distance(a, b, vertices[i], vertices[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Smallest-area enclosing rectangle over the polygon's edge directions (optimal for convex hulls, a
/// close upper bound otherwise); returns `[length, width]`.
fn min_area_rect_extent(vertices: &[Point2]) -> [f64; 2] {
    let n = vertices.len();
    let mut best = [f64::INFINITY, f64::INFINITY];
    let mut best_area = f64::INFINITY;
    for i in 0..n {
        let e = vertices[(i + 1) % n].minus(vertices[i]);
        let len = e.norm();
        if len == 0.0 {
            continue;
        }
        let u = e.scale(1.0 / len);
        let v = Point2::new(-u.y, u.x);
        let (mut umin, mut umax, mut vmin, mut vmax) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for p in vertices {
            let (pu, pv) = (p.dot(u), p.dot(v));
            umin = umin.min(pu);
            umax = umax.max(pu);
            vmin = vmin.min(pv);
            vmax = vmax.max(pv);
        }
        let (du, dv) = (umax - umin, vmax - vmin);
        if du * dv < best_area {
            best_area = du * dv;
            best = [du.max(dv), du.min(dv)];
        }
    }
    if best_area.is_finite() {
        best
    } else {
        [0.0, 0.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn segment_distances() {
        assert!((point_segment_distance(p(0.5, 1.0), p(0.0, 0.0), p(1.0, 0.0)) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance(p(2.0, 0.0), p(0.0, 0.0), p(1.0, 0.0)) - 1.0).abs() < 1e-12);
        assert_eq!(
            segment_segment_distance(p(0.0, 0.0), p(1.0, 1.0), p(0.0, 1.0), p(1.0, 0.0)),
            0.0
        );
        let d = segment_segment_distance(p(0.0, 0.0), p(1.0, 0.0), p(0.0, 0.5), p(1.0, 0.5));
        assert!((d - 0.5).abs() < 1e-12);
    }

    #[test]
    fn rect_distance_and_extent() {
        let r = Shape::Rect {
            center: p(0.0, 0.0),
            size: [0.30, 0.03],
            angle_rad: std::f64::consts::FRAC_PI_2,
        };
        // Rotated by 90 degrees: long along y.
        assert!((r.distance_to_point(p(0.1, 0.0)) - 0.085).abs() < 1e-9);
        assert_eq!(r.distance_to_point(p(0.0, 0.1)), 0.0);
        let e = r.extent_m();
        assert!((e[0] - 0.30).abs() < 1e-12 && (e[1] - 0.03).abs() < 1e-12);
        let tri = Shape::Polygon(vec![p(0.0, 0.0), p(0.1, 0.0), p(0.05, 0.1)]);
        assert!(tri.distance_to_segment(p(-1.0, 0.05), p(1.0, 0.05)) == 0.0);
        assert!((tri.distance_to_segment(p(-1.0, -0.2), p(1.0, -0.2)) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn box_clipping() {
        let (min, max) = (p(0.0, 0.0), p(1.0, 1.0));
        assert!(segment_meets_open_box(p(-1.0, 0.5), p(2.0, 0.5), min, max));
        assert!(
            !segment_meets_open_box(p(-1.0, 1.0), p(2.0, 1.0), min, max),
            "touching an edge only"
        );
        assert!(!segment_meets_open_box(p(-1.0, -1.0), p(-0.5, 2.0), min, max));
        assert!(
            segment_meets_open_box(p(0.2, 0.2), p(0.3, 0.3), min, max),
            "inside"
        );
    }
}
