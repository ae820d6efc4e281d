//! The legend panel: a title and rows of a swatch (a path's line, an area's colour, a goal, the robot)
//! followed by text. A legend is measured before the canvas exists, so that the canvas can make room for
//! it, then drawn into the canvas's panel.

use tiny_skia::{Color, PathBuilder};

use crate::canvas::Canvas;
use crate::style::Style;
use crate::text::{text_height, text_width};

/// Width of a swatch, pixels.
const SWATCH_W: u32 = 28;
/// Space between a swatch and its text, pixels.
const SWATCH_GAP: u32 = 8;

/// What stands before a legend row's text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swatch {
    /// Nothing: a heading or a note; the text starts at the panel's left edge.
    None,
    /// A short stretch of path.
    Line {
        /// Its colour.
        color: Color,
        /// Dashed like a path planned with a buffer.
        dashed: bool,
    },
    /// A patch of colour (an obstacle, an inflated zone).
    Area {
        /// Fill.
        fill: Color,
        /// Outline, if any.
        outline: Option<Color>,
    },
    /// A goal square.
    Goal,
    /// The robot's disc and heading tick.
    Robot,
}

/// One legend line.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendRow {
    /// What stands before the text.
    pub swatch: Swatch,
    /// The text (ASCII; other characters show as `?`).
    pub text: String,
    /// Text colour; the style's text colour when `None`.
    pub color: Option<Color>,
    /// Extra space above the row, pixels (headings).
    pub space_above_px: u32,
}

impl LegendRow {
    /// A row with a swatch.
    pub fn new(swatch: Swatch, text: impl Into<String>) -> Self {
        LegendRow {
            swatch,
            text: text.into(),
            color: None,
            space_above_px: 0,
        }
    }
    /// A section heading, with some space above it.
    pub fn heading(text: impl Into<String>) -> Self {
        LegendRow {
            swatch: Swatch::None,
            text: text.into(),
            color: None,
            space_above_px: 8,
        }
    }
    /// A row of secondary text in the given colour.
    pub fn note(text: impl Into<String>, color: Color) -> Self {
        LegendRow {
            swatch: Swatch::None,
            text: text.into(),
            color: Some(color),
            space_above_px: 0,
        }
    }
}

/// A title and rows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Legend {
    /// First line, larger.
    pub title: Option<String>,
    /// The rows, top to bottom.
    pub rows: Vec<LegendRow>,
}

impl Legend {
    fn row_height(style: &Style) -> u32 {
        text_height(style.legend_scale) + 8
    }

    fn title_height(style: &Style) -> u32 {
        text_height(style.title_scale) + 10
    }

    /// Width and height the legend needs, pixels (`(0, 0)` when it is empty).
    pub fn size_px(&self, style: &Style) -> (u32, u32) {
        if self.title.is_none() && self.rows.is_empty() {
            return (0, 0);
        }
        let mut w = 0;
        let mut h = 0;
        if let Some(t) = &self.title {
            w = text_width(t, style.title_scale);
            h += Self::title_height(style);
        }
        for row in &self.rows {
            let indent = match row.swatch {
                Swatch::None => 0,
                _ => SWATCH_W + SWATCH_GAP,
            };
            w = w.max(indent + text_width(&row.text, style.legend_scale));
            h += row.space_above_px + Self::row_height(style);
        }
        (w, h)
    }
}

impl Canvas {
    /// Draw `legend` into the panel, from its top-left corner.
    pub fn draw_legend(&mut self, legend: &Legend) {
        let style = *self.style();
        let panel = self.panel_rect();
        let (x, mut y) = (panel.x, panel.y);
        if let Some(t) = &legend.title {
            self.text(x, y, t, style.title_scale, style.text);
            y += Legend::title_height(&style) as i32;
        }
        let row_h = Legend::row_height(&style) as i32;
        let text_h = text_height(style.legend_scale) as i32;
        for row in &legend.rows {
            y += row.space_above_px as i32;
            // The swatch is centred on the text's middle line.
            let mid = y as f32 + text_h as f32 / 2.0;
            self.draw_swatch(row.swatch, x as f32, mid);
            let color = row.color.unwrap_or(style.text);
            let indent = match row.swatch {
                Swatch::None => 0,
                _ => (SWATCH_W + SWATCH_GAP) as i32,
            };
            self.text(x + indent, y, &row.text, style.legend_scale, color);
            y += row_h;
        }
    }

    fn draw_swatch(&mut self, swatch: Swatch, x: f32, mid: f32) {
        let w = SWATCH_W as f32;
        match swatch {
            Swatch::None => {}
            Swatch::Line { color, dashed } => {
                let mut pb = PathBuilder::new();
                pb.move_to(x + 1.0, mid);
                pb.line_to(x + w - 1.0, mid);
                if let Some(path) = pb.finish() {
                    let width = self.style().path_px;
                    self.stroke_path(&path, color, width, dashed);
                }
            }
            Swatch::Area { fill, outline } => {
                let h = 12.0;
                self.fill_rect_px(x, mid - h / 2.0, w, h, fill);
                if let Some(o) = outline {
                    if let Some(rect) = tiny_skia::Rect::from_xywh(x, mid - h / 2.0, w, h) {
                        self.stroke_path(&PathBuilder::from_rect(rect), o, 1.0, false);
                    }
                }
            }
            Swatch::Goal => self.draw_goal_px(x + w / 2.0, mid, 10.0),
            Swatch::Robot => self.draw_robot_px(x + w / 2.0 - 3.0, mid, 6.0, 0.0),
        }
    }
}
