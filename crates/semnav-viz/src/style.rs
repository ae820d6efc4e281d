//! Colours and sizes of the pictures, in one place so that every picture (plans, executed tracks) reads the
//! same: what an obstacle, an inflated zone, a goal or the robot looks like, and the palette of paths.

use tiny_skia::Color;

/// Colours and sizes a [`crate::Canvas`] draws with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Background and free floor.
    pub floor: Color,
    /// Occupied (and unknown) grid cells.
    pub occupied: Color,
    /// Cells inside the inflated zone of the footprint at buffer 0.
    pub inflated: Color,
    /// Cells inside the inflated zone at the largest buffer (outside the buffer-0 zone).
    pub inflated_buffer: Color,
    /// The zones of obstacles with a keepout of their own, in turn.
    pub keepout: [Color; 3],
    /// How opaque a keepout zone is drawn.
    pub keepout_opacity: f32,
    /// Obstacle outlines drawn from the scene's shapes.
    pub outline: Color,
    /// Outline width, pixels.
    pub outline_px: f32,
    /// The arena's border.
    pub frame: Color,
    /// Goal squares.
    pub goal: Color,
    /// Goal squares' outline.
    pub goal_outline: Color,
    /// A goal square's side, metres.
    pub goal_side_m: f64,
    /// The smallest goal square, pixels.
    pub goal_min_side_px: f32,
    /// The robot's disc.
    pub robot: Color,
    /// The robot's outline and heading tick.
    pub robot_outline: Color,
    /// Path width, pixels.
    pub path_px: f32,
    /// Text.
    pub text: Color,
    /// Secondary text (notes, headings).
    pub muted_text: Color,
    /// Behind labels drawn on the map, so they stay legible over paths and zones.
    pub label_background: Color,
    /// Scale of labels on the map (1 or 2).
    pub label_scale: u32,
    /// Scale of the legend's rows (1 or 2).
    pub legend_scale: u32,
    /// Scale of the legend's title (1 or 2).
    pub title_scale: u32,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            floor: Color::WHITE,
            occupied: rgb(55, 55, 55),
            inflated: rgb(200, 200, 200),
            inflated_buffer: rgb(226, 231, 240),
            keepout: [rgb(230, 110, 30), rgb(200, 40, 140), rgb(30, 150, 160)],
            keepout_opacity: 0.3,
            outline: Color::BLACK,
            outline_px: 1.5,
            frame: rgb(30, 30, 30),
            goal: rgb(30, 170, 60),
            goal_outline: rgb(10, 90, 30),
            goal_side_m: 0.04,
            goal_min_side_px: 8.0,
            robot: Color::from_rgba8(255, 200, 40, 190),
            robot_outline: rgb(20, 20, 20),
            path_px: 2.5,
            text: rgb(20, 20, 20),
            muted_text: rgb(100, 100, 100),
            label_background: Color::from_rgba8(255, 255, 255, 215),
            label_scale: 1,
            legend_scale: 1,
            title_scale: 2,
        }
    }
}

/// `c` with opacity `alpha` (0 to 1).
pub fn with_alpha(c: Color, alpha: f32) -> Color {
    Color::from_rgba(c.red(), c.green(), c.blue(), alpha).unwrap_or(c)
}

/// An opaque colour.
pub fn rgb(r: u8, g: u8, b: u8) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

/// Hand-picked, clearly distinct path colours; no green (goals) and no grey (obstacles, zones).
const PALETTE: [(u8, u8, u8); 8] = [
    (31, 119, 180),  // blue
    (255, 127, 14),  // orange
    (214, 39, 40),   // red
    (148, 103, 189), // purple
    (140, 86, 75),   // brown
    (227, 119, 194), // pink
    (23, 190, 207),  // cyan
    (188, 189, 34),  // olive
];

/// The colour of candidate (or track) number `index`: eight hand-picked colours, then hues spread by the
/// golden angle, skipping the greens that goals use. Opaque, deterministic.
pub fn candidate_color(index: usize) -> Color {
    if let Some(&(r, g, b)) = PALETTE.get(index) {
        return rgb(r, g, b);
    }
    let k = (index - PALETTE.len()) as f64;
    // Hues in [0, 260) mapped around the green band 70..170.
    let mut hue = (k * 137.507_764) % 260.0;
    if hue >= 70.0 {
        hue += 100.0;
    }
    let value = if (index / PALETTE.len()) % 2 == 0 {
        0.85
    } else {
        0.65
    };
    hsv(hue, 0.75, value)
}

fn hsv(hue_deg: f64, s: f64, v: f64) -> Color {
    let c = v * s;
    let h = (hue_deg % 360.0) / 60.0;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    let u = |f: f64| ((f + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    rgb(u(r), u(g), u(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palette_is_distinct_and_never_green() {
        let colors: Vec<_> = (0..40).map(|i| candidate_color(i).to_color_u8()).collect();
        for (i, a) in colors.iter().enumerate() {
            assert_eq!(a.alpha(), 255);
            let greenish = a.green() as i32 > a.red() as i32 + 40 && a.green() as i32 > a.blue() as i32 + 40;
            assert!(
                !greenish,
                "colour {i} is green: {:?}",
                (a.red(), a.green(), a.blue())
            );
            for b in &colors[..i] {
                assert!(a != b, "colour {i} repeats");
            }
        }
    }
}
