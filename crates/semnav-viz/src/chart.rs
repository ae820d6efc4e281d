//! Charts of evaluation results, drawn straight in pixels with tiny-skia and the crate's 8x8 font
//! (a plotting crate would bring system fonts and a larger stack for two simple charts):
//!
//! - [`interval_chart`]: success rates with their 95 % intervals, one group of bars per category (a
//!   scenario group) and one bar per series (a reasoner);
//! - [`histogram_chart`]: the distribution of a quantity (decision latency) per series, as step lines
//!   over shared bins.

use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

use crate::style::{candidate_color, rgb};
use crate::text::{draw_text, text_height, text_width};
use crate::RenderError;

/// One bar: a rate in `[0, 1]` and its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateBar {
    /// The rate.
    pub rate: f64,
    /// Lower end of the interval.
    pub low: f64,
    /// Upper end of the interval.
    pub high: f64,
}

const PLOT_H: f32 = 300.0;
const LEFT: f32 = 60.0;
const TOP: f32 = 70.0;

fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(color);
    p.anti_alias = true;
    p
}

fn line(pixmap: &mut Pixmap, a: (f32, f32), b: (f32, f32), color: Color, width: f32) {
    let mut pb = PathBuilder::new();
    pb.move_to(a.0, a.1);
    pb.line_to(b.0, b.1);
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
    }
}

fn new_pixmap(width: f32, height: f32) -> Result<Pixmap, RenderError> {
    let mut pixmap = Pixmap::new(width.ceil() as u32, height.ceil() as u32).ok_or_else(|| {
        RenderError::InvalidOptions {
            message: format!("a chart of {width} x {height} px cannot be made"),
        }
    })?;
    pixmap.fill(Color::WHITE);
    Ok(pixmap)
}

/// Title, the series' legend on one line under it; returns nothing.
fn heading(pixmap: &mut Pixmap, title: &str, series: &[String]) {
    let ink = rgb(20, 20, 20);
    draw_text(pixmap, LEFT as i32, 12, title, 2, ink);
    let mut x = LEFT as i32;
    for (k, s) in series.iter().enumerate() {
        if let Some(r) = Rect::from_xywh(x as f32, 40.0, 14.0, 8.0) {
            pixmap.fill_rect(r, &paint(candidate_color(k)), Transform::identity(), None);
        }
        x += 18;
        x += draw_text(pixmap, x, 40, s, 1, ink) as i32 + 16;
    }
}

/// Grouped bars of `values[category][series]` (`None`: no trials) with interval whiskers, y from 0 to
/// 100 %.
pub fn interval_chart(
    title: &str,
    categories: &[String],
    series: &[String],
    values: &[Vec<Option<RateBar>>],
) -> Result<Pixmap, RenderError> {
    let bar_w = 22.0f32;
    let label_w = categories
        .iter()
        .map(|c| text_width(c, 1) as f32)
        .fold(0.0, f32::max);
    let group_w = (bar_w * series.len() as f32 + 16.0).max(label_w + 8.0);
    let legend_w = series.iter().map(|s| text_width(s, 1) as f32 + 34.0).sum::<f32>();
    let width = (LEFT + group_w * categories.len() as f32 + 20.0)
        .max(LEFT + legend_w + 20.0)
        .max(LEFT + text_width(title, 2) as f32 + 20.0);
    let height = TOP + PLOT_H + 40.0;
    let mut pixmap = new_pixmap(width, height)?;
    heading(&mut pixmap, title, series);
    let ink = rgb(20, 20, 20);
    let y_of = |rate: f64| TOP + PLOT_H * (1.0 - rate.clamp(0.0, 1.0) as f32);
    for tick in 0..=5 {
        let rate = f64::from(tick) * 0.2;
        let y = y_of(rate);
        line(&mut pixmap, (LEFT, y), (width - 10.0, y), rgb(225, 225, 225), 1.0);
        let text = format!("{:>3}%", tick * 20);
        draw_text(&mut pixmap, 16, y as i32 - 4, &text, 1, ink);
    }
    line(&mut pixmap, (LEFT, TOP), (LEFT, TOP + PLOT_H), ink, 1.0);
    for (c, category) in categories.iter().enumerate() {
        let x0 = LEFT + 8.0 + group_w * c as f32;
        for (k, bar) in values.get(c).into_iter().flatten().enumerate() {
            let Some(bar) = bar else { continue };
            let x = x0 + bar_w * k as f32;
            let top = y_of(bar.rate);
            if let Some(r) = Rect::from_xywh(x, top, bar_w - 3.0, (TOP + PLOT_H - top).max(1.0)) {
                pixmap.fill_rect(r, &paint(candidate_color(k)), Transform::identity(), None);
            }
            let mid = x + (bar_w - 3.0) / 2.0;
            let (lo, hi) = (y_of(bar.low), y_of(bar.high));
            line(&mut pixmap, (mid, lo), (mid, hi), ink, 1.5);
            line(&mut pixmap, (mid - 3.0, lo), (mid + 3.0, lo), ink, 1.5);
            line(&mut pixmap, (mid - 3.0, hi), (mid + 3.0, hi), ink, 1.5);
        }
        draw_text(
            &mut pixmap,
            x0 as i32,
            (TOP + PLOT_H + 10.0) as i32,
            category,
            1,
            ink,
        );
    }
    Ok(pixmap)
}

/// Step-line histograms of `series` (name, values) over `bins` equal bins from 0 to the largest value,
/// the x axis labelled `unit`.
pub fn histogram_chart(
    title: &str,
    series: &[(String, Vec<f64>)],
    bins: usize,
    unit: &str,
) -> Result<Pixmap, RenderError> {
    let bins = bins.max(1);
    let names: Vec<String> = series.iter().map(|(n, _)| n.clone()).collect();
    let max = series
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let span = if max > 0.0 { max } else { 1.0 };
    let plot_w = 520.0f32;
    let width = LEFT + plot_w + 30.0;
    let height = TOP + PLOT_H + 50.0;
    let mut pixmap = new_pixmap(width, height)?;
    heading(&mut pixmap, title, &names);
    let ink = rgb(20, 20, 20);
    let counts: Vec<Vec<usize>> = series
        .iter()
        .map(|(_, values)| {
            let mut c = vec![0usize; bins];
            for v in values.iter().filter(|v| v.is_finite()) {
                let b = ((v / span) * bins as f64).floor() as usize;
                c[b.min(bins - 1)] += 1;
            }
            c
        })
        .collect();
    let peak = counts.iter().flatten().copied().max().unwrap_or(0).max(1);
    let x_of = |b: usize| LEFT + plot_w * b as f32 / bins as f32;
    let y_of = |n: usize| TOP + PLOT_H * (1.0 - n as f32 / peak as f32);
    line(
        &mut pixmap,
        (LEFT, TOP + PLOT_H),
        (LEFT + plot_w, TOP + PLOT_H),
        ink,
        1.0,
    );
    line(&mut pixmap, (LEFT, TOP), (LEFT, TOP + PLOT_H), ink, 1.0);
    draw_text(&mut pixmap, 16, TOP as i32 - 4, &peak.to_string(), 1, ink);
    draw_text(&mut pixmap, 16, (TOP + PLOT_H) as i32 - 4, "0", 1, ink);
    for tick in 0..=4 {
        let x = LEFT + plot_w * tick as f32 / 4.0;
        let text = format!("{:.2}", span * f64::from(tick) / 4.0);
        let w = text_width(&text, 1) as f32;
        draw_text(
            &mut pixmap,
            (x - w / 2.0) as i32,
            (TOP + PLOT_H + 8.0) as i32,
            &text,
            1,
            ink,
        );
    }
    let unit_y = (TOP + PLOT_H + 12.0) as i32 + text_height(1) as i32;
    draw_text(&mut pixmap, (LEFT + plot_w / 2.0) as i32, unit_y, unit, 1, ink);
    for (k, c) in counts.iter().enumerate() {
        let mut pb = PathBuilder::new();
        pb.move_to(x_of(0), y_of(0));
        for (b, n) in c.iter().enumerate() {
            pb.line_to(x_of(b), y_of(*n));
            pb.line_to(x_of(b + 1), y_of(*n));
        }
        pb.line_to(x_of(bins), y_of(0));
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 2.0,
                ..Stroke::default()
            };
            pixmap.stroke_path(
                &path,
                &paint(candidate_color(k)),
                &stroke,
                Transform::identity(),
                None,
            );
        }
    }
    Ok(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bars_reach_their_rate_and_histograms_their_peak() {
        let bar = RateBar {
            rate: 0.5,
            low: 0.3,
            high: 0.7,
        };
        let p = interval_chart(
            "success",
            &["toxic-label".into()],
            &["shortest".into()],
            &[vec![Some(bar)]],
        )
        .unwrap();
        // The bar's colour just below half height, white just above its top (left of the whisker).
        let px = |x: f32, y: f32| {
            let c = p.pixel(x as u32, y as u32).unwrap();
            (c.red(), c.green(), c.blue())
        };
        let half = TOP + PLOT_H * 0.5;
        assert_eq!(px(LEFT + 9.0, half + 3.0), (31, 119, 180));
        assert_eq!(px(LEFT + 9.0, half - 20.0), (255, 255, 255));
        let h = histogram_chart("latency", &[("m".into(), vec![0.1, 0.2, 0.2, 1.0])], 4, "s").unwrap();
        assert!(h.width() > 500);
    }
}
