//! Obstacles and goals without trained weights: rectify the frame to a top-down view of the arena,
//! classify dark pixels (against the local floor brightness, so uneven light does not matter) and green
//! pixels, mask the robot and the calibration tags, open by one pixel, label connected regions.

use image::{GrayImage, Luma, RgbImage};
use imageproc::distance_transform::Norm;
use imageproc::region_labelling::{connected_components, Connectivity};
use semnav_core::geometry::{point_in_polygon, Point2};

use crate::config::SegmentConfig;
use crate::homography::Homography;

/// A top-down view of the arena: pixel (column, row) covers world x from `column * m_per_px`, y from
/// the arena's top edge down.
#[derive(Debug, Clone)]
pub struct TopDown {
    /// Colour, sampled bilinearly from the frame.
    pub rgb: RgbImage,
    /// Pixels to ignore: outside the frame, the robot, the calibration tags.
    pub ignore: Vec<bool>,
    /// Pixel size, metres.
    pub m_per_px: f64,
    /// Arena height, metres (the top row is at this y).
    pub arena_height_m: f64,
}

impl TopDown {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.rgb.width()
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.rgb.height()
    }
    /// The world point of pixel corner (column, row); fractional values reach inside pixels.
    pub fn world_of(&self, col: f64, row: f64) -> Point2 {
        Point2::new(col * self.m_per_px, self.arena_height_m - row * self.m_per_px)
    }
    /// The pixel (column, row, fractional) of a world point.
    pub fn pixel_of(&self, p: Point2) -> [f64; 2] {
        [p.x / self.m_per_px, (self.arena_height_m - p.y) / self.m_per_px]
    }

    /// Mark every pixel whose centre lies inside the convex or simple polygon `world` as ignored.
    pub fn ignore_polygon(&mut self, world: &[Point2]) {
        if world.len() < 3 {
            return;
        }
        let (w, h) = (self.width() as usize, self.height() as usize);
        let px: Vec<[f64; 2]> = world.iter().map(|&p| self.pixel_of(p)).collect();
        let x0 = px
            .iter()
            .map(|p| p[0])
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let y0 = px
            .iter()
            .map(|p| p[1])
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let x1 = (px
            .iter()
            .map(|p| p[0])
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .max(0.0) as usize)
            .min(w);
        let y1 = (px
            .iter()
            .map(|p| p[1])
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .max(0.0) as usize)
            .min(h);
        let poly: Vec<Point2> = px.iter().map(|p| Point2::new(p[0], p[1])).collect();
        for y in y0..y1 {
            for x in x0..x1 {
                if point_in_polygon(Point2::new(x as f64 + 0.5, y as f64 + 0.5), &poly) {
                    self.ignore[y * w + x] = true;
                }
            }
        }
    }
}

/// Sample the arena `[0, arena_m[0]] x [0, arena_m[1]]` of `frame` at `m_per_px` through the floor
/// homography.
pub fn rectify(frame: &RgbImage, floor_to_image: &Homography, arena_m: [f64; 2], m_per_px: f64) -> TopDown {
    let w = (arena_m[0] / m_per_px - 1e-9).ceil().max(1.0) as u32;
    let h = (arena_m[1] / m_per_px - 1e-9).ceil().max(1.0) as u32;
    let mut rgb = RgbImage::new(w, h);
    let mut ignore = vec![false; (w * h) as usize];
    let (fw, fh) = (frame.width() as usize, frame.height() as usize);
    let src = frame.as_raw();
    let m = floor_to_image.m;
    for row in 0..h {
        let y = arena_m[1] - (f64::from(row) + 0.5) * m_per_px;
        for col in 0..w {
            let x = (f64::from(col) + 0.5) * m_per_px;
            let d = m[(2, 0)] * x + m[(2, 1)] * y + m[(2, 2)];
            // Image coordinates put pixel centres at +0.5.
            let u = (m[(0, 0)] * x + m[(0, 1)] * y + m[(0, 2)]) / d - 0.5;
            let v = (m[(1, 0)] * x + m[(1, 1)] * y + m[(1, 2)]) / d - 0.5;
            let i = (row * w + col) as usize;
            if !(u >= 0.0 && v >= 0.0 && u < (fw - 1) as f64 && v < (fh - 1) as f64) {
                ignore[i] = true;
                continue;
            }
            let (x0, y0) = (u as usize, v as usize);
            let (ax, ay) = ((u - x0 as f64) as f32, (v - y0 as f64) as f32);
            let at = |xx: usize, yy: usize, k: usize| f32::from(src[(yy * fw + xx) * 3 + k]);
            let mut out = [0u8; 3];
            for (k, o) in out.iter_mut().enumerate() {
                let top = at(x0, y0, k) * (1.0 - ax) + at(x0 + 1, y0, k) * ax;
                let bottom = at(x0, y0 + 1, k) * (1.0 - ax) + at(x0 + 1, y0 + 1, k) * ax;
                *o = (top * (1.0 - ay) + bottom * ay).round() as u8;
            }
            rgb.put_pixel(col, row, image::Rgb(out));
        }
    }
    TopDown {
        rgb,
        ignore,
        m_per_px,
        arena_height_m: arena_m[1],
    }
}

/// What a region is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RegionKind {
    /// Dark: an obstacle.
    Obstacle,
    /// Green: a goal marker.
    Goal,
}

/// A connected region of obstacle or goal pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// What it is.
    pub kind: RegionKind,
    /// Its pixels (column, row) in the top-down image.
    pub pixels: Vec<(u32, u32)>,
}

/// The classified masks of a top-down view, after opening, and their regions.
#[derive(Debug, Clone)]
pub struct Segmentation {
    /// Obstacle pixels (255) after opening.
    pub dark: GrayImage,
    /// Goal pixels (255) after opening.
    pub green: GrayImage,
    /// The regions, obstacles then goals, each in scan order, noise-sized ones dropped.
    pub regions: Vec<Region>,
    /// Luminance of every pixel, 0-255.
    pub luma: Vec<f32>,
    /// Local floor brightness of every pixel (`NaN` where unknown).
    pub floor: Vec<f32>,
    /// Per pixel: 0, or 1 + the index in `regions` of the region it belongs to.
    pub owner: Vec<u32>,
}

/// Luminance of an sRGB pixel (Rec. 601 weights), 0-255.
fn luma(p: &image::Rgb<u8>) -> f32 {
    0.299 * f32::from(p.0[0]) + 0.587 * f32::from(p.0[1]) + 0.114 * f32::from(p.0[2])
}

/// The local floor brightness at every pixel: block means (1 cm), the brightest block within
/// `radius_px`, smoothed, interpolated back to pixels. `NaN` where nothing around is floor.
pub fn floor_brightness(top: &TopDown, radius_px: usize) -> Vec<f32> {
    let (w, h) = (top.width() as usize, top.height() as usize);
    let block = ((0.01 / top.m_per_px).round() as usize).max(1);
    let (bw, bh) = (w.div_ceil(block), h.div_ceil(block));
    let mut sum = vec![0.0f32; bw * bh];
    let mut count = vec![0u32; bw * bh];
    for (i, p) in top.rgb.pixels().enumerate() {
        if top.ignore[i] {
            continue;
        }
        let (x, y) = (i % w, i / w);
        let b = (y / block) * bw + x / block;
        sum[b] += luma(p);
        count[b] += 1;
    }
    let mean: Vec<f32> = sum
        .iter()
        .zip(&count)
        .map(|(&s, &c)| {
            if c * 2 >= (block * block) as u32 {
                s / c as f32
            } else {
                f32::NAN
            }
        })
        .collect();
    let r = (radius_px / block).max(1);
    let maxed = separable(&mean, bw, bh, r, |acc: f32, v: f32| {
        if v.is_nan() {
            acc
        } else if acc.is_nan() {
            v
        } else {
            acc.max(v)
        }
    });
    let smooth = box_mean(&maxed, bw, bh, (r / 2).max(1));
    // Bilinear back to pixels (block centres at (k + 0.5) * block).
    let mut out = vec![f32::NAN; w * h];
    for y in 0..h {
        let fy = ((y as f32 + 0.5) / block as f32 - 0.5).clamp(0.0, (bh - 1) as f32);
        let (y0, ay) = (fy as usize, fy - (fy as usize) as f32);
        let y1 = (y0 + 1).min(bh - 1);
        for x in 0..w {
            let fx = ((x as f32 + 0.5) / block as f32 - 0.5).clamp(0.0, (bw - 1) as f32);
            let (x0, ax) = (fx as usize, fx - (fx as usize) as f32);
            let x1 = (x0 + 1).min(bw - 1);
            let g = |xx: usize, yy: usize| smooth[yy * bw + xx];
            let top_v = g(x0, y0) * (1.0 - ax) + g(x1, y0) * ax;
            let bot_v = g(x0, y1) * (1.0 - ax) + g(x1, y1) * ax;
            out[y * w + x] = top_v * (1.0 - ay) + bot_v * ay;
        }
    }
    out
}

/// A square-window reduction, rows then columns.
fn separable(v: &[f32], w: usize, h: usize, r: usize, f: impl Fn(f32, f32) -> f32) -> Vec<f32> {
    let mut rows = vec![f32::NAN; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut acc = f32::NAN;
            for xx in x.saturating_sub(r)..(x + r + 1).min(w) {
                acc = f(acc, v[y * w + xx]);
            }
            rows[y * w + x] = acc;
        }
    }
    let mut out = vec![f32::NAN; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut acc = f32::NAN;
            for yy in y.saturating_sub(r)..(y + r + 1).min(h) {
                acc = f(acc, rows[yy * w + x]);
            }
            out[y * w + x] = acc;
        }
    }
    out
}

/// Mean over a square window, ignoring `NaN`; `NaN` where the window holds nothing.
fn box_mean(v: &[f32], w: usize, h: usize, r: usize) -> Vec<f32> {
    let mut out = vec![f32::NAN; w * h];
    for y in 0..h {
        for x in 0..w {
            let (mut s, mut n) = (0.0f32, 0u32);
            for yy in y.saturating_sub(r)..(y + r + 1).min(h) {
                for xx in x.saturating_sub(r)..(x + r + 1).min(w) {
                    let a = v[yy * w + xx];
                    if !a.is_nan() {
                        s += a;
                        n += 1;
                    }
                }
            }
            if n > 0 {
                out[y * w + x] = s / n as f32;
            }
        }
    }
    out
}

/// Classify, open, label.
pub fn segment(top: &TopDown, config: &SegmentConfig) -> Segmentation {
    let (w, h) = (top.width(), top.height());
    let radius_px = (config.floor_radius_m / top.m_per_px).round() as usize;
    let floor = floor_brightness(top, radius_px);
    let mut dark = GrayImage::new(w, h);
    let mut green = GrayImage::new(w, h);
    let ratio = config.dark_ratio as f32;
    let margin = config.green_margin as f32;
    for (i, p) in top.rgb.pixels().enumerate() {
        if top.ignore[i] {
            continue;
        }
        let [r, g, b] = p.0.map(f32::from);
        let (x, y) = ((i as u32) % w, (i as u32) / w);
        if g - r.max(b) > margin {
            green.put_pixel(x, y, Luma([255]));
        } else if floor[i].is_finite() && luma(p) < ratio * floor[i] {
            dark.put_pixel(x, y, Luma([255]));
        }
    }
    let dark = imageproc::morphology::open(&dark, Norm::LInf, 1);
    let green = imageproc::morphology::open(&green, Norm::LInf, 1);
    let px_area = top.m_per_px * top.m_per_px;
    let mut regions = Vec::new();
    for (mask, kind, min_area) in [
        (&dark, RegionKind::Obstacle, config.min_obstacle_area_m2),
        (&green, RegionKind::Goal, config.min_goal_area_m2),
    ] {
        let labels = connected_components(mask, Connectivity::Eight, Luma([0u8]));
        let mut by_label: Vec<Vec<(u32, u32)>> = Vec::new();
        for (x, y, l) in labels.enumerate_pixels() {
            let l = l.0[0] as usize;
            if l == 0 {
                continue;
            }
            if by_label.len() < l {
                by_label.resize(l, Vec::new());
            }
            by_label[l - 1].push((x, y));
        }
        regions.extend(
            by_label
                .into_iter()
                .filter(|p| p.len() as f64 * px_area >= min_area)
                .map(|pixels| Region { kind, pixels }),
        );
    }
    let luma_all: Vec<f32> = top.rgb.pixels().map(luma).collect();
    let mut owner = vec![0u32; (w * h) as usize];
    for (k, r) in regions.iter().enumerate() {
        for &(x, y) in &r.pixels {
            owner[(y * w + x) as usize] = k as u32 + 1;
        }
    }
    Segmentation {
        dark,
        green,
        regions,
        luma: luma_all,
        floor,
        owner,
    }
}
