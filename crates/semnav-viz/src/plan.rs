//! The plan picture: a scene, the planner's view of it and the candidate paths a reasoner chooses from,
//! composed from the [`Canvas`] pieces, with a legend naming every candidate.

use semnav_core::candidates::CandidateSet;
use semnav_core::geometry::{Aabb, Point2, Shape};
use semnav_core::inflation::threshold_cells;
use semnav_core::planner::Planner;
use semnav_core::scene::{Arena, Scene};
use tiny_skia::Pixmap;

use crate::canvas::Canvas;
use crate::legend::{Legend, LegendRow, Swatch};
use crate::style::{candidate_color, with_alpha, Style};
use crate::RenderError;

/// How big a picture is and what it is called.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Scale; when `None`, the arena's longer side is `max_side_px` long.
    pub pixels_per_m: Option<f64>,
    /// The arena's longer side when `pixels_per_m` is `None`, pixels (default 800).
    pub max_side_px: u32,
    /// Title line of the legend (the scenario's name, say); "candidate paths" when `None`.
    pub title: Option<String>,
    /// Space around the map and the legend, pixels (default 24).
    pub margin_px: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            pixels_per_m: None,
            max_side_px: 800,
            title: None,
            margin_px: 24,
        }
    }
}

impl RenderOptions {
    /// The scale for `arena`, pixels per metre.
    pub fn px_per_m(&self, arena: &Arena) -> Result<f64, RenderError> {
        let s = match self.pixels_per_m {
            Some(s) => s,
            None => {
                if self.max_side_px == 0 {
                    return Err(RenderError::InvalidOptions {
                        message: "max_side_px must be positive".into(),
                    });
                }
                f64::from(self.max_side_px) / arena.size_m[0].max(arena.size_m[1])
            }
        };
        if s.is_finite() && s > 0.0 {
            Ok(s)
        } else {
            Err(RenderError::InvalidOptions {
                message: format!("pixels per metre must be positive, got {s}"),
            })
        }
    }
}

/// Render the candidate paths `set` of `scene`, planned by `planner`: see the crate documentation.
pub fn render_plan(
    scene: &Scene,
    planner: &Planner,
    set: &CandidateSet,
    options: &RenderOptions,
) -> Result<Pixmap, RenderError> {
    let style = Style::default();
    let legend = plan_legend(scene, planner, set, options, &style);
    let mut canvas = scene_canvas(scene, planner, largest_buffer(set), &legend, options)?;
    let mut dashed = 0usize;
    for c in &set.candidates {
        // Alternate dash phases so that two dashed paths sharing a route show both colours.
        let phase = (c.buffer_cells > 0).then(|| {
            dashed += 1;
            (dashed % 2) as f32 * 2.5 * style.path_px
        });
        canvas.stroke_polyline_with(&c.waypoints_m, candidate_color(c.index), style.path_px, phase);
    }
    finish_scene(&mut canvas, scene);
    canvas.draw_legend(&legend);
    Ok(canvas.into_pixmap())
}

/// A canvas with room for `legend`, showing the planner's grid (zones up to `largest_buffer_cells`), the
/// arena's frame and the obstacles' outlines: the background of every scene picture.
pub fn scene_canvas(
    scene: &Scene,
    planner: &Planner,
    largest_buffer_cells: u32,
    legend: &Legend,
    options: &RenderOptions,
) -> Result<Canvas, RenderError> {
    let style = Style::default();
    let world = Aabb {
        min: Point2::new(0.0, 0.0),
        max: Point2::new(scene.arena.size_m[0], scene.arena.size_m[1]),
    };
    let mut canvas = Canvas::new(
        world,
        options.px_per_m(&scene.arena)?,
        options.margin_px,
        legend.size_px(&style),
        style,
    )?;
    draw_planner_grid(&mut canvas, planner, largest_buffer_cells);
    // The kept-out obstacles take the keepout colours in turn: one layer per colour.
    let r = planner.footprint_radius_m();
    let zones: Vec<(&Shape, f64)> = kept_out(scene).map(|(o, k)| (&o.shape, r + k)).collect();
    let colours = style.keepout.len();
    for (c, &color) in style.keepout.iter().enumerate() {
        let mine: Vec<(&Shape, f64)> = zones.iter().skip(c).step_by(colours).copied().collect();
        if !mine.is_empty() {
            canvas.draw_zones(&mine, color, style.keepout_opacity);
        }
    }
    canvas.stroke_frame(style.frame, 1.5);
    for o in &scene.obstacles {
        canvas.draw_shape(&o.shape, None, Some((style.outline, style.outline_px)));
    }
    Ok(canvas)
}

/// Draw what goes over the paths: the goals, the robot at its start, and the goals' and obstacles'
/// labels (placed where they overlap nothing already labelled).
pub fn finish_scene(canvas: &mut Canvas, scene: &Scene) {
    let style = *canvas.style();
    for g in &scene.goals {
        canvas.draw_goal(g.position);
    }
    canvas.draw_robot(scene.robot.pose, scene.robot.footprint.inscribed_radius_m());
    for g in &scene.goals {
        let side = canvas.goal_side_px();
        let (x, y) = canvas.to_px(g.position);
        let near = crate::canvas::PxRect {
            x: (x - side / 2.0).floor() as i32,
            y: (y - side / 2.0).floor() as i32,
            w: side.ceil() as u32 + 1,
            h: side.ceil() as u32 + 1,
        };
        canvas.label(near, &named(&g.id, g.label.as_deref()), style.goal_outline);
    }
    for o in &scene.obstacles {
        let near = canvas.aabb_px(o.shape.aabb());
        let mut name = named(&o.id, o.label.as_deref());
        if let Some(k) = o.keepout_m.filter(|k| *k > 0.0) {
            name.push_str(&format!(" keepout {k:.2} m"));
        }
        canvas.label(near, &name, style.text);
    }
}

/// The obstacles with a keepout of their own (above zero), and it.
fn kept_out(scene: &Scene) -> impl Iterator<Item = (&semnav_core::scene::Obstacle, f64)> {
    scene
        .obstacles
        .iter()
        .filter_map(|o| o.keepout_m.filter(|k| *k > 0.0).map(|k| (o, k)))
}

/// Paint the planner's grid: occupied (and unknown) cells, the inflated zone of the footprint at buffer 0
/// and, when `largest_buffer_cells > 0`, the zone at that buffer, in the canvas style's colours. A cell is
/// inflated when its squared distance to the nearest blocked cell is below the planner's threshold
/// ([`threshold_cells`]) squared, so the zones are exactly where the planner may not go.
pub fn draw_planner_grid(canvas: &mut Canvas, planner: &Planner, largest_buffer_cells: u32) {
    let grid = planner.grid();
    let field = planner.field();
    let r = planner.footprint_radius_m();
    let res = grid.resolution_m();
    let threshold_sq = |b: u32| {
        let t = threshold_cells(r, b, res);
        (t * t).ceil().min(f64::from(u32::MAX)) as u32
    };
    let (zone, wide) = (threshold_sq(0), threshold_sq(largest_buffer_cells));
    let style = *canvas.style();
    let colors = [style.inflated_buffer, style.inflated, style.occupied];
    canvas.fill_grid(grid, &colors, |i| {
        let d = field.dist_sq_cells(i);
        if !grid.is_free(i) || d == 0 {
            Some(2)
        } else if d < zone {
            Some(1)
        } else if d < wide {
            Some(0)
        } else {
            None
        }
    });
}

/// The plan picture's legend: title, scale notes, one row per candidate
/// (`#<index> goal <id> buffer <b>  <length> m` in its colour), the pairs that could not be planned, and
/// what the map's colours and marks mean.
pub fn plan_legend(
    scene: &Scene,
    planner: &Planner,
    set: &CandidateSet,
    options: &RenderOptions,
    style: &Style,
) -> Legend {
    let res = planner.grid().resolution_m();
    let r = planner.footprint_radius_m();
    let mut rows = vec![
        LegendRow::note(
            format!(
                "arena {:.2} x {:.2} m, cells {:.3} m",
                scene.arena.size_m[0], scene.arena.size_m[1], res
            ),
            style.muted_text,
        ),
        LegendRow::note(
            format!(
                "start ({:.2}, {:.2}), footprint r {:.3} m",
                set.from_m.x, set.from_m.y, r
            ),
            style.muted_text,
        ),
        LegendRow::heading("candidates"),
    ];
    for c in &set.candidates {
        rows.push(LegendRow::new(
            Swatch::Line {
                color: candidate_color(c.index),
                dashed: c.buffer_cells > 0,
            },
            format!(
                "#{} goal {} buffer {}  {:.2} m",
                c.index, c.goal_id, c.buffer_cells, c.metrics.length_m
            ),
        ));
    }
    if set.candidates.is_empty() {
        rows.push(LegendRow::note("none could be planned", style.muted_text));
    }
    for u in &set.unplanned {
        rows.push(LegendRow::note(
            format!(
                "no path: goal {} buffer {} ({})",
                u.goal_id, u.buffer_cells, u.reason
            ),
            style.muted_text,
        ));
    }
    rows.extend(map_legend(planner, largest_buffer(set), style));
    rows.push(LegendRow::new(Swatch::Goal, "goal"));
    rows.push(LegendRow::new(Swatch::Robot, "robot start, heading"));
    rows.push(LegendRow::new(
        Swatch::Line {
            color: style.muted_text,
            dashed: false,
        },
        "path at buffer 0",
    ));
    rows.push(LegendRow::new(
        Swatch::Line {
            color: style.muted_text,
            dashed: true,
        },
        "path with a buffer",
    ));
    Legend {
        title: Some(
            options
                .title
                .clone()
                .unwrap_or_else(|| "candidate paths".to_string()),
        ),
        rows,
    }
}

/// The legend rows of the map's background: obstacles, the footprint's inflated zone and, when
/// `largest_buffer_cells > 0`, the zone at that buffer.
pub fn map_legend(planner: &Planner, largest_buffer_cells: u32, style: &Style) -> Vec<LegendRow> {
    let res = planner.grid().resolution_m();
    let mut rows = vec![
        LegendRow::heading("map"),
        LegendRow::new(
            Swatch::Area {
                fill: style.occupied,
                outline: Some(style.outline),
            },
            "obstacle (occupied cells, outline)",
        ),
        LegendRow::new(
            Swatch::Area {
                fill: style.inflated,
                outline: None,
            },
            format!(
                "inflated for the footprint ({:.3} m)",
                planner.footprint_radius_m()
            ),
        ),
    ];
    if planner.has_keepout() {
        rows.push(LegendRow::new(
            Swatch::Area {
                fill: with_alpha(style.keepout[0], style.keepout_opacity),
                outline: None,
            },
            "an obstacle's own keepout (labelled with it)",
        ));
    }
    if largest_buffer_cells > 0 {
        rows.push(LegendRow::new(
            Swatch::Area {
                fill: style.inflated_buffer,
                outline: None,
            },
            format!(
                "inflated at buffer {} (+{:.2} m)",
                largest_buffer_cells,
                f64::from(largest_buffer_cells) * res
            ),
        ));
    }
    rows
}

fn largest_buffer(set: &CandidateSet) -> u32 {
    set.settings.buffers_cells.iter().copied().max().unwrap_or(0)
}

fn named(id: &str, label: Option<&str>) -> String {
    match label {
        Some(l) => format!("{id} ({l})"),
        None => id.to_string(),
    }
}
