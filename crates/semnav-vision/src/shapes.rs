//! Outlines of detected regions: convex hulls (computed in whole pixel units, as `imageproc`'s hull
//! rounds to integers, then converted to metres), minimum-area rectangles, and the choice of the shape
//! written into the scene (rectangle, circle or polygon).

use imageproc::point::Point;
use semnav_core::geometry::{Point2, Shape};

use crate::coverage::Moments;

/// A minimum-area enclosing rectangle, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinRect {
    /// Centre, metres.
    pub center: Point2,
    /// Side along `angle_rad`, then across it, metres.
    pub size_m: [f64; 2],
    /// Direction of the first side, radians in (-pi/2, pi/2].
    pub angle_rad: f64,
}

/// The convex hull, in world coordinates, of the pixels `pixels` (column, row of a top-down image):
/// the hull of their corners, so a region's outline is its pixels' outer edge. `to_world` maps a pixel
/// corner (column, row, may be fractional) to the world.
pub fn pixel_hull(pixels: &[(u32, u32)], to_world: impl Fn(f64, f64) -> Point2) -> Vec<Point2> {
    let mut corners: Vec<Point<i32>> = Vec::with_capacity(pixels.len() * 4);
    for &(x, y) in pixels {
        let (x, y) = (x as i32, y as i32);
        corners.extend([
            Point::new(x, y),
            Point::new(x + 1, y),
            Point::new(x + 1, y + 1),
            Point::new(x, y + 1),
        ]);
    }
    imageproc::geometry::convex_hull(corners)
        .into_iter()
        .map(|p| to_world(f64::from(p.x), f64::from(p.y)))
        .collect()
}

/// Area of a simple polygon (either orientation), square metres.
pub fn polygon_area(v: &[Point2]) -> f64 {
    let n = v.len();
    (0..n).map(|i| v[i].cross(v[(i + 1) % n])).sum::<f64>().abs() / 2.0
}

/// The minimum-area rectangle around a convex hull (one side lies along a hull edge).
pub fn min_area_rect(hull: &[Point2]) -> Option<MinRect> {
    let n = hull.len();
    let mut best: Option<(f64, MinRect)> = None;
    for i in 0..n {
        let e = hull[(i + 1) % n].minus(hull[i]);
        let len = e.norm();
        if len < 1e-12 {
            continue;
        }
        let u = e.scale(1.0 / len);
        let v = Point2::new(-u.y, u.x);
        let (mut a0, mut a1, mut b0, mut b1) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for p in hull {
            let (a, b) = (p.dot(u), p.dot(v));
            a0 = a0.min(a);
            a1 = a1.max(a);
            b0 = b0.min(b);
            b1 = b1.max(b);
        }
        let area = (a1 - a0) * (b1 - b0);
        if best.as_ref().is_none_or(|(a, _)| area < *a) {
            let center = u.scale((a0 + a1) / 2.0).plus(v.scale((b0 + b1) / 2.0));
            let mut angle = u.y.atan2(u.x);
            let mut size = [a1 - a0, b1 - b0];
            // One direction per rectangle: fold the angle into (-pi/2, pi/2].
            while angle > std::f64::consts::FRAC_PI_2 {
                angle -= std::f64::consts::PI;
            }
            while angle <= -std::f64::consts::FRAC_PI_2 {
                angle += std::f64::consts::PI;
            }
            if angle > std::f64::consts::FRAC_PI_4 {
                angle -= std::f64::consts::FRAC_PI_2;
                size = [size[1], size[0]];
            } else if angle <= -std::f64::consts::FRAC_PI_4 {
                angle += std::f64::consts::FRAC_PI_2;
                size = [size[1], size[0]];
            }
            best = Some((
                area,
                MinRect {
                    center,
                    size_m: size,
                    angle_rad: angle,
                },
            ));
        }
    }
    best.map(|(_, r)| r)
}

/// Drop hull vertices that lie within `tolerance_m` of the line through their neighbours (a pixel
/// staircase along a straight edge), keeping at least three.
pub fn simplify_convex(hull: &[Point2], tolerance_m: f64) -> Vec<Point2> {
    let mut v = hull.to_vec();
    loop {
        if v.len() <= 3 {
            return v;
        }
        let n = v.len();
        let mut best: Option<(usize, f64)> = None;
        for i in 0..n {
            let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
            let ac = c.minus(a);
            let len = ac.norm();
            let d = if len < 1e-12 {
                0.0
            } else {
                ac.cross(b.minus(a)).abs() / len
            };
            if best.is_none_or(|(_, bd)| d < bd) {
                best = Some((i, d));
            }
        }
        match best {
            Some((i, d)) if d <= tolerance_m => {
                v.remove(i);
            }
            _ => return v,
        }
    }
}

/// What a region's outline looks like, and the shape written into the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    /// The shape: a rectangle when the region fills its minimum rectangle, a circle when it is round,
    /// its simplified convex hull otherwise.
    pub shape: Shape,
    /// The minimum-area rectangle.
    pub rect: MinRect,
    /// Region area (pixel count times pixel area), square metres.
    pub area_m2: f64,
    /// Long side of the minimum rectangle, metres.
    pub length_m: f64,
    /// Short side, metres.
    pub width_m: f64,
    /// `length_m / width_m`.
    pub aspect: f64,
}

/// Choose the outline of a region of `area_m2` (pixel count) with convex hull `hull` (world frame) and
/// centroid `centroid`; `pixel_m` is the top-down image's pixel size. With the region's coverage
/// `moments`, sizes are sub-pixel: a rectangle's sides from its variances, a disc's radius from its
/// area, a polygon scaled to it.
pub fn outline(
    hull: &[Point2],
    area_m2: f64,
    centroid: Point2,
    pixel_m: f64,
    moments: Option<&Moments>,
) -> Option<Outline> {
    let mut rect = min_area_rect(hull)?;
    let rect_area = rect.size_m[0] * rect.size_m[1];
    let (long, short) = (
        rect.size_m[0].max(rect.size_m[1]),
        rect.size_m[0].min(rect.size_m[1]),
    );
    let fill = area_m2 / rect_area.max(1e-12);
    let mean_radius = (long + short) / 4.0;
    let roundness = area_m2 / (std::f64::consts::PI * mean_radius * mean_radius);
    let round = long / short.max(1e-9) < 1.12 && (0.92..1.08).contains(&roundness);
    let (area_m2, centroid) = moments.map_or((area_m2, centroid), |m| (m.area_m2, m.centroid));
    if let Some(m) = moments {
        let a = (12.0 * m.variance_along(rect.angle_rad)).max(0.0).sqrt();
        let b = (12.0 * m.variance_along(rect.angle_rad + std::f64::consts::FRAC_PI_2))
            .max(0.0)
            .sqrt();
        // Trust the moments only near the pixel outline (an odd region is no rectangle).
        if (a - rect.size_m[0]).abs() < 3.0 * pixel_m && (b - rect.size_m[1]).abs() < 3.0 * pixel_m {
            rect.size_m = [a, b];
            rect.center = m.centroid;
        }
    }
    let (length_m, width_m) = (
        rect.size_m[0].max(rect.size_m[1]),
        rect.size_m[0].min(rect.size_m[1]),
    );
    let aspect = length_m / width_m.max(1e-9);
    // A disc fills pi/4 of its square, a triangle half its rectangle; pixel edges blur both a little.
    let shape = if fill >= 0.86 && !round {
        Shape::Rect {
            center: rect.center,
            size: rect.size_m,
            angle_rad: rect.angle_rad,
        }
    } else if round {
        Shape::Circle {
            center: centroid,
            radius_m: (area_m2 / std::f64::consts::PI).sqrt(),
        }
    } else {
        let simple = simplify_convex(hull, pixel_m);
        let hull_area = polygon_area(&simple);
        let k = if moments.is_some() && hull_area > 0.0 {
            (area_m2 / hull_area).sqrt()
        } else {
            1.0
        };
        let k = if (0.8..1.2).contains(&k) { k } else { 1.0 };
        Shape::Polygon(
            simple
                .iter()
                .map(|p| centroid.plus(p.minus(centroid).scale(k)))
                .collect(),
        )
    };
    Some(Outline {
        shape,
        rect,
        area_m2,
        length_m,
        width_m,
        aspect,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn a_pixel_block_is_a_rectangle_of_its_outer_edge() {
        let pixels: Vec<(u32, u32)> = (0..10).flat_map(|x| (0..4).map(move |y| (x, y))).collect();
        let hull = pixel_hull(&pixels, |x, y| Point2::new(x * 0.002, -y * 0.002));
        let o = outline(&hull, 40.0 * 4e-6, Point2::new(0.01, -0.004), 0.002, None).unwrap();
        let Shape::Rect { size, .. } = o.shape else {
            panic!("{:?}", o.shape)
        };
        assert!(
            (size[0] - 0.02).abs() < 1e-9 && (size[1] - 0.008).abs() < 1e-9,
            "{size:?}"
        );
        assert!((o.aspect - 2.5).abs() < 1e-9);
    }
}
