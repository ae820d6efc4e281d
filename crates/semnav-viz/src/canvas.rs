//! The drawing surface of every picture: a pixmap with a map area that shows a rectangle of the world
//! (metres, y up) and, to its right, a panel for the legend. It maps world points to pixels (image row 0 is
//! the top of the world rectangle) and draws the pieces pictures are made of: grid layers, polylines,
//! obstacle shapes, goals, the robot, and labels that avoid one another.

use semnav_core::geometry::{Aabb, Point2, Shape};
use semnav_core::grid::OccupancyGrid;
use semnav_core::scene::Pose2;
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, PixmapPaint, PremultipliedColorU8,
    Rect, Stroke, StrokeDash, Transform,
};

use crate::style::{with_alpha, Style};
use crate::text::{draw_text, text_height, text_width};
use crate::RenderError;

/// Largest picture side, pixels.
pub const MAX_SIDE_PX: u32 = 16_384;

/// A pixel rectangle: left, top, width, height.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PxRect {
    /// Left column.
    pub x: i32,
    /// Top row.
    pub y: i32,
    /// Width, pixels.
    pub w: u32,
    /// Height, pixels.
    pub h: u32,
}

impl PxRect {
    /// Right edge (exclusive).
    pub fn right(&self) -> i32 {
        self.x.saturating_add_unsigned(self.w)
    }
    /// Bottom edge (exclusive).
    pub fn bottom(&self) -> i32 {
        self.y.saturating_add_unsigned(self.h)
    }
    /// Whether the two rectangles share a pixel.
    pub fn overlaps(&self, other: &PxRect) -> bool {
        self.x < other.right() && other.x < self.right() && self.y < other.bottom() && other.y < self.bottom()
    }
    /// Whether `other` lies inside this rectangle.
    pub fn contains(&self, other: &PxRect) -> bool {
        other.x >= self.x
            && other.y >= self.y
            && other.right() <= self.right()
            && other.bottom() <= self.bottom()
    }
}

/// A picture under construction: see the module documentation.
#[derive(Debug, Clone)]
pub struct Canvas {
    pixmap: Pixmap,
    world: Aabb,
    px_per_m: f64,
    map: PxRect,
    panel: PxRect,
    style: Style,
    labels: Vec<PxRect>,
}

impl Canvas {
    /// A canvas showing the world rectangle `world` at `px_per_m`, with `margin_px` around the map and
    /// the panel, and a legend panel of `panel_px` (width, height; `(0, 0)` for none) right of the map.
    /// Everything is filled with the style's floor colour.
    pub fn new(
        world: Aabb,
        px_per_m: f64,
        margin_px: u32,
        panel_px: (u32, u32),
        style: Style,
    ) -> Result<Self, RenderError> {
        let size = [world.max.x - world.min.x, world.max.y - world.min.y];
        if !(px_per_m.is_finite() && px_per_m > 0.0) {
            return Err(RenderError::InvalidOptions {
                message: format!("pixels per metre must be positive, got {px_per_m}"),
            });
        }
        if !(size[0].is_finite() && size[1].is_finite() && size[0] > 0.0 && size[1] > 0.0) {
            return Err(RenderError::InvalidOptions {
                message: format!("the world rectangle must have a positive size, got {size:?}"),
            });
        }
        let too_large = |w: f64, h: f64| RenderError::TooLarge {
            width: w.max(0.0).min(u64::MAX as f64) as u64,
            height: h.max(0.0).min(u64::MAX as f64) as u64,
            max: MAX_SIDE_PX,
        };
        let (map_w, map_h) = (
            (size[0] * px_per_m).round().max(1.0),
            (size[1] * px_per_m).round().max(1.0),
        );
        let m = f64::from(margin_px);
        let (pw, ph) = (f64::from(panel_px.0), f64::from(panel_px.1));
        let width = if panel_px.0 > 0 {
            m + map_w + m + pw + m
        } else {
            m + map_w + m
        };
        let height = m + map_h.max(ph) + m;
        if width > f64::from(MAX_SIDE_PX) || height > f64::from(MAX_SIDE_PX) {
            return Err(too_large(width, height));
        }
        let mut pixmap = Pixmap::new(width as u32, height as u32).ok_or_else(|| too_large(width, height))?;
        pixmap.fill(style.floor);
        let map = PxRect {
            x: margin_px as i32,
            y: margin_px as i32,
            w: map_w as u32,
            h: map_h as u32,
        };
        let panel = PxRect {
            x: (m + map_w + m) as i32,
            y: margin_px as i32,
            w: panel_px.0,
            h: panel_px.1,
        };
        Ok(Canvas {
            pixmap,
            world,
            px_per_m,
            map,
            panel,
            style,
            labels: Vec::new(),
        })
    }

    /// The style drawn with.
    pub fn style(&self) -> &Style {
        &self.style
    }
    /// Pixels per metre.
    pub fn px_per_m(&self) -> f64 {
        self.px_per_m
    }
    /// The world rectangle shown, metres.
    pub fn world(&self) -> Aabb {
        self.world
    }
    /// Where the world rectangle is drawn, pixels.
    pub fn map_rect(&self) -> PxRect {
        self.map
    }
    /// Where the legend panel goes, pixels.
    pub fn panel_rect(&self) -> PxRect {
        self.panel
    }
    /// The picture so far.
    pub fn pixmap(&self) -> &Pixmap {
        &self.pixmap
    }
    /// The picture, for drawing what the canvas has no method for.
    pub fn pixmap_mut(&mut self) -> &mut Pixmap {
        &mut self.pixmap
    }
    /// The finished picture.
    pub fn into_pixmap(self) -> Pixmap {
        self.pixmap
    }

    /// Pixel position (x right, y down; fractional) of world point `p`.
    pub fn to_px(&self, p: Point2) -> (f32, f32) {
        let x = f64::from(self.map.x) + (p.x - self.world.min.x) * self.px_per_m;
        let y = f64::from(self.map.y) + (self.world.max.y - p.y) * self.px_per_m;
        (x as f32, y as f32)
    }
    /// A length in metres, in pixels.
    pub fn len_px(&self, metres: f64) -> f32 {
        (metres * self.px_per_m) as f32
    }

    /// Paint grid cells in layers: `layer_of(index)` is `None` for a cell left as it is, or `Some(k)` to
    /// paint it `colors[k]`; where cells share a pixel (cells smaller than pixels) the highest layer wins,
    /// so a one-cell obstacle never vanishes. Cells are clipped to the map area; colours are blended over
    /// what is there. Costs one call of `layer_of` per cell plus one write per covered pixel.
    pub fn fill_grid(
        &mut self,
        grid: &OccupancyGrid,
        colors: &[Color],
        layer_of: impl Fn(usize) -> Option<usize>,
    ) {
        let layers = colors.len().min(usize::from(u8::MAX));
        if layers == 0 {
            return;
        }
        let (mw, mh) = (self.map.w as usize, self.map.h as usize);
        let mut buffer = vec![0u8; mw * mh];
        let res = grid.resolution_m();
        let origin = grid.origin_m();
        let (gw, gh) = (grid.width(), grid.height());
        // Pixel spans of grid columns and rows in the map area; `None` when entirely outside it.
        let cols: Vec<Option<(usize, usize)>> = (0..gw)
            .map(|c| {
                let x0 = (origin.x + c as f64 * res - self.world.min.x) * self.px_per_m;
                span(x0, x0 + res * self.px_per_m, mw)
            })
            .collect();
        for cy in 0..gh {
            // Image rows grow downwards, world y upwards.
            let y0 = (self.world.max.y - (origin.y + (cy + 1) as f64 * res)) * self.px_per_m;
            let Some((top, bottom)) = span(y0, y0 + res * self.px_per_m, mh) else {
                continue;
            };
            for (cx, col) in cols.iter().enumerate() {
                let Some((left, right)) = *col else {
                    continue;
                };
                let Some(k) = layer_of(cy * gw + cx) else {
                    continue;
                };
                if k >= layers {
                    continue;
                }
                let value = (k + 1) as u8;
                for row in buffer[top * mw..bottom * mw].chunks_exact_mut(mw) {
                    for v in &mut row[left..right] {
                        *v = (*v).max(value);
                    }
                }
            }
        }
        let premul: Vec<PremultipliedColorU8> = colors[..layers]
            .iter()
            .map(|c| c.premultiply().to_color_u8())
            .collect();
        let stride = self.pixmap.width() as usize;
        let (ox, oy) = (self.map.x as usize, self.map.y as usize);
        let pixels = self.pixmap.pixels_mut();
        for (y, row) in buffer.chunks_exact(mw).enumerate() {
            let out = &mut pixels[(oy + y) * stride + ox..(oy + y) * stride + ox + mw];
            for (dst, &v) in out.iter_mut().zip(row) {
                if v > 0 {
                    *dst = blend(premul[usize::from(v) - 1], *dst);
                }
            }
        }
    }

    /// Stroke the border of the map area.
    pub fn stroke_frame(&mut self, color: Color, width_px: f32) {
        let r = self.map;
        if let Some(rect) = Rect::from_xywh(r.x as f32, r.y as f32, r.w as f32, r.h as f32) {
            let path = PathBuilder::from_rect(rect);
            self.stroke_path(&path, color, width_px, false);
        }
    }

    /// Stroke a polyline through world points, `width_px` wide, solid or dashed (dashes three widths long,
    /// gaps two). Fewer than two points draw nothing.
    pub fn stroke_polyline(&mut self, points: &[Point2], color: Color, width_px: f32, dashed: bool) {
        let dash = dashed.then_some(0.0);
        self.stroke_polyline_with(points, color, width_px, dash);
    }

    /// [`Canvas::stroke_polyline`] with the dash pattern started `phase_px` pixels in when `dash_phase_px`
    /// is `Some` (solid when `None`): two dashed lines on the same route with phases 2.5 widths apart show
    /// each other's colour in their gaps.
    pub fn stroke_polyline_with(
        &mut self,
        points: &[Point2],
        color: Color,
        width_px: f32,
        dash_phase_px: Option<f32>,
    ) {
        if points.len() < 2 {
            return;
        }
        let mut pb = PathBuilder::new();
        for (i, &p) in points.iter().enumerate() {
            let (x, y) = self.to_px(p);
            if i == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        if let Some(path) = pb.finish() {
            self.stroke_path_phase(&path, color, width_px, dash_phase_px);
        }
    }

    /// Draw an obstacle shape (rectangle with its rotation, circle, polygon): filled with `fill` if given,
    /// then outlined with `stroke` (colour, width in pixels) if given.
    pub fn draw_shape(&mut self, shape: &Shape, fill: Option<Color>, stroke: Option<(Color, f32)>) {
        let Some(path) = self.shape_path(shape) else {
            return;
        };
        if let Some(color) = fill {
            self.pixmap.fill_path(
                &path,
                &paint(color),
                FillRule::EvenOdd,
                Transform::identity(),
                None,
            );
        }
        if let Some((color, width)) = stroke {
            self.stroke_path(&path, color, width, false);
        }
    }

    /// Shade the zones within their distance of each shape (a shape grown by a disc of that radius:
    /// its fill and a round-joined stroke twice as wide) in `color`, at `opacity`: drawn on one layer,
    /// so overlaps (of a fill and its stroke, of two zones) blend once.
    pub fn draw_zones(&mut self, zones: &[(&Shape, f64)], color: Color, opacity: f32) {
        let Some(mut layer) = Pixmap::new(self.pixmap.width(), self.pixmap.height()) else {
            return;
        };
        let opaque = paint(with_alpha(color, 1.0));
        for &(shape, distance_m) in zones {
            let Some(path) = self.shape_path(shape) else {
                continue;
            };
            layer.fill_path(&path, &opaque, FillRule::EvenOdd, Transform::identity(), None);
            let stroke = Stroke {
                width: 2.0 * self.len_px(distance_m),
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            layer.stroke_path(&path, &opaque, &stroke, Transform::identity(), None);
        }
        let over = PixmapPaint {
            opacity,
            ..PixmapPaint::default()
        };
        self.pixmap
            .draw_pixmap(0, 0, layer.as_ref(), &over, Transform::identity(), None);
    }

    /// Draw a goal: a square in the style's goal colour, `goal_side_m` wide but at least
    /// `goal_min_side_px`, centred on `position`.
    pub fn draw_goal(&mut self, position: Point2) {
        let side = self.goal_side_px();
        let (x, y) = self.to_px(position);
        self.draw_goal_px(x, y, side);
    }

    /// The side of a goal square, pixels.
    pub fn goal_side_px(&self) -> f32 {
        self.len_px(self.style.goal_side_m)
            .max(self.style.goal_min_side_px)
    }

    pub(crate) fn draw_goal_px(&mut self, cx: f32, cy: f32, side: f32) {
        let h = side / 2.0;
        if let Some(rect) = Rect::from_xywh(cx - h, cy - h, side, side) {
            let mut p = paint(self.style.goal);
            p.anti_alias = false;
            self.pixmap.fill_rect(rect, &p, Transform::identity(), None);
            let path = PathBuilder::from_rect(rect);
            let outline = self.style.goal_outline;
            self.stroke_path(&path, outline, 1.0, false);
        }
    }

    /// Draw the robot at `pose`: a disc of `radius_m` (at least 4 px) and a heading tick from its centre
    /// out past its edge.
    pub fn draw_robot(&mut self, pose: Pose2, radius_m: f64) {
        let (x, y) = self.to_px(pose.position);
        let r = self.len_px(radius_m).max(4.0);
        self.draw_robot_px(x, y, r, pose.heading_rad);
    }

    pub(crate) fn draw_robot_px(&mut self, x: f32, y: f32, r: f32, heading_rad: f64) {
        let Some(circle) = PathBuilder::from_circle(x, y, r) else {
            return;
        };
        let (fill, outline) = (self.style.robot, self.style.robot_outline);
        self.pixmap.fill_path(
            &circle,
            &paint(fill),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        self.stroke_path(&circle, outline, 1.5, false);
        // Image y points down: a counter-clockwise world heading turns the other way on screen.
        let len = r + (0.5 * r).max(4.0);
        let (s, c) = heading_rad.sin_cos();
        let mut pb = PathBuilder::new();
        pb.move_to(x, y);
        pb.line_to(x + len * c as f32, y - len * s as f32);
        if let Some(tick) = pb.finish() {
            self.stroke_path(&tick, outline, 2.0, false);
        }
        if let Some(dot) = PathBuilder::from_circle(x, y, 1.5) {
            self.pixmap.fill_path(
                &dot,
                &paint(outline),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// Pixel box of a world box.
    pub fn aabb_px(&self, b: Aabb) -> PxRect {
        let (x0, y0) = self.to_px(Point2::new(b.min.x, b.max.y));
        let (x1, y1) = self.to_px(Point2::new(b.max.x, b.min.y));
        PxRect {
            x: x0.floor() as i32,
            y: y0.floor() as i32,
            w: (x1.ceil() - x0.floor()).max(1.0) as u32,
            h: (y1.ceil() - y0.floor()).max(1.0) as u32,
        }
    }

    /// Put a small label beside the pixel box `near` (of a shape, a goal): above it, below it, right of
    /// it or left of it, whichever first stays inside the picture and clear of earlier labels (the first
    /// in-picture place if none is clear). Drawn on a translucent background. Returns where it went.
    pub fn label(&mut self, near: PxRect, text: &str, color: Color) -> PxRect {
        let scale = self.style.label_scale;
        let pad = 2;
        let w = text_width(text, scale) + 2 * pad as u32;
        let h = text_height(scale) + 2 * pad as u32;
        let (wi, hi) = (w as i32, h as i32);
        let gap = 2;
        let mid_y = near.y + near.h as i32 / 2 - hi / 2;
        let options = [
            (near.x, near.y - hi - gap),
            (near.x, near.bottom() + gap),
            (near.right() + gap, mid_y),
            (near.x - wi - gap, mid_y),
            (near.right() - wi, near.y - hi - gap),
            (near.right() - wi, near.bottom() + gap),
        ];
        let bounds = PxRect {
            x: 0,
            y: 0,
            w: self.pixmap.width(),
            h: self.pixmap.height(),
        };
        // Labels of things on the map stay left of the legend panel.
        let limit = if self.panel.w > 0 {
            PxRect {
                w: (self.panel.x - self.map.x / 2).max(1) as u32,
                ..bounds
            }
        } else {
            bounds
        };
        let place = |(x, y): (i32, i32)| {
            let x = x.clamp(0, (limit.right() - wi).max(0));
            let y = y.clamp(0, (limit.bottom() - hi).max(0));
            PxRect { x, y, w, h }
        };
        let chosen = options
            .iter()
            .map(|&o| place(o))
            .find(|r| !self.labels.iter().any(|l| l.overlaps(r)) && !r.overlaps(&near))
            .unwrap_or_else(|| place(options[0]));
        if let Some(rect) = Rect::from_xywh(chosen.x as f32, chosen.y as f32, w as f32, h as f32) {
            let bg = self.style.label_background;
            self.pixmap
                .fill_rect(rect, &paint(bg), Transform::identity(), None);
        }
        draw_text(
            &mut self.pixmap,
            chosen.x + pad,
            chosen.y + pad,
            text,
            scale,
            color,
        );
        self.labels.push(chosen);
        chosen
    }

    /// Draw text at a pixel position (top-left), returning its width.
    pub fn text(&mut self, x: i32, y: i32, text: &str, scale: u32, color: Color) -> u32 {
        draw_text(&mut self.pixmap, x, y, text, scale, color)
    }

    fn shape_path(&self, shape: &Shape) -> Option<Path> {
        match shape {
            Shape::Circle { center, radius_m } => {
                let (x, y) = self.to_px(*center);
                PathBuilder::from_circle(x, y, self.len_px(*radius_m).max(0.5))
            }
            Shape::Rect { .. } | Shape::Polygon(_) => {
                let mut pb = PathBuilder::new();
                for (i, p) in shape.vertices().into_iter().enumerate() {
                    let (x, y) = self.to_px(p);
                    if i == 0 {
                        pb.move_to(x, y);
                    } else {
                        pb.line_to(x, y);
                    }
                }
                pb.close();
                pb.finish()
            }
        }
    }

    pub(crate) fn stroke_path(&mut self, path: &Path, color: Color, width_px: f32, dashed: bool) {
        self.stroke_path_phase(path, color, width_px, dashed.then_some(0.0));
    }

    fn stroke_path_phase(&mut self, path: &Path, color: Color, width_px: f32, dash_phase_px: Option<f32>) {
        let unit = width_px.max(1.0);
        let stroke = Stroke {
            width: width_px,
            line_cap: if dash_phase_px.is_some() {
                LineCap::Butt
            } else {
                LineCap::Round
            },
            line_join: LineJoin::Round,
            dash: dash_phase_px.and_then(|phase| StrokeDash::new(vec![3.0 * unit, 2.0 * unit], phase)),
            ..Stroke::default()
        };
        self.pixmap
            .stroke_path(path, &paint(color), &stroke, Transform::identity(), None);
    }

    pub(crate) fn fill_rect_px(&mut self, x: f32, y: f32, w: f32, h: f32, color: Color) {
        if let Some(rect) = Rect::from_xywh(x, y, w, h) {
            let mut p = paint(color);
            p.anti_alias = false;
            self.pixmap.fill_rect(rect, &p, Transform::identity(), None);
        }
    }
}

/// The pixels `[a, b)` of a span from `a` to `b` (pixels, `a < b`) on an axis of `n` pixels: edges
/// rounded, at least one pixel wide, `None` when the span misses the axis.
fn span(a: f64, b: f64, n: usize) -> Option<(usize, usize)> {
    let n_f = n as f64;
    if !(b > 0.0 && a < n_f) || n == 0 {
        return None;
    }
    let lo = a.round().clamp(0.0, n_f) as usize;
    let hi = b.round().clamp(0.0, n_f) as usize;
    if hi > lo {
        Some((lo, hi))
    } else if lo < n {
        Some((lo, lo + 1))
    } else {
        Some((n - 1, n))
    }
}

fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(color);
    p.anti_alias = true;
    p
}

/// Source-over of premultiplied colours.
fn blend(src: PremultipliedColorU8, dst: PremultipliedColorU8) -> PremultipliedColorU8 {
    let sa = u32::from(src.alpha());
    if sa == 255 {
        return src;
    }
    let over = |s: u8, d: u8| (u32::from(s) + (u32::from(d) * (255 - sa) + 127) / 255).min(255) as u8;
    let a = over(src.alpha(), dst.alpha());
    let c = |s: u8, d: u8| over(s, d).min(a);
    PremultipliedColorU8::from_rgba(
        c(src.red(), dst.red()),
        c(src.green(), dst.green()),
        c(src.blue(), dst.blue()),
        a,
    )
    .unwrap_or(src)
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::grid::CellState;

    fn world(w: f64, h: f64) -> Aabb {
        Aabb {
            min: Point2::new(0.0, 0.0),
            max: Point2::new(w, h),
        }
    }

    #[test]
    fn maps_world_to_pixels_with_y_flipped() {
        let c = Canvas::new(world(2.0, 1.0), 100.0, 10, (50, 300), Style::default()).unwrap();
        assert_eq!(c.pixmap().width(), 10 + 200 + 10 + 50 + 10);
        assert_eq!(
            c.pixmap().height(),
            10 + 300 + 10,
            "the panel is taller than the map"
        );
        assert_eq!(c.to_px(Point2::new(0.0, 1.0)), (10.0, 10.0), "top-left");
        assert_eq!(c.to_px(Point2::new(2.0, 0.0)), (210.0, 110.0), "bottom-right");
        assert_eq!(c.panel_rect().x, 220);
        assert!(Canvas::new(world(2.0, 1.0), 0.0, 10, (0, 0), Style::default()).is_err());
        assert!(matches!(
            Canvas::new(world(2000.0, 1.0), 100.0, 10, (0, 0), Style::default()),
            Err(RenderError::TooLarge { .. })
        ));
    }

    #[test]
    fn grid_layers_land_on_their_cells_and_small_cells_survive() {
        // 4 x 2 cells of 0.5 m on a 2 x 1 m world at 10 px/m: cell (3, 0) is the bottom-right 5x5 block.
        let mut grid = OccupancyGrid::new(4, 2, 0.5, Point2::new(0.0, 0.0), CellState::Free);
        grid.set(3, CellState::Occupied);
        let mut c = Canvas::new(world(2.0, 1.0), 10.0, 0, (0, 0), Style::default()).unwrap();
        c.fill_grid(&grid, &[Color::BLACK], |i| (!grid.is_free(i)).then_some(0));
        let px = |c: &Canvas, x, y| c.pixmap().pixel(x, y).unwrap().red();
        assert_eq!(px(&c, 17, 7), 0);
        assert_eq!(px(&c, 15, 5), 0);
        assert_eq!(px(&c, 14, 7), 255);
        assert_eq!(px(&c, 17, 4), 255);
        // 1000 x 1000 cells of 1 mm on a 1 m world at 50 px/m: one occupied cell still shows.
        let mut fine = OccupancyGrid::new(1000, 1000, 0.001, Point2::new(0.0, 0.0), CellState::Free);
        fine.set(500 * 1000 + 500, CellState::Occupied);
        let mut c = Canvas::new(world(1.0, 1.0), 50.0, 0, (0, 0), Style::default()).unwrap();
        c.fill_grid(&fine, &[Color::BLACK], |i| (!fine.is_free(i)).then_some(0));
        let dark = c.pixmap().pixels().iter().filter(|p| p.red() == 0).count();
        assert_eq!(dark, 1);
    }
}
