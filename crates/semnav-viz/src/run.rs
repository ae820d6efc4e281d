//! The run picture: the scene, the candidates the planner offered at each stage (thin, grey), the path
//! each stage sent to the robot (dashed) and the track it walked (solid, one colour per stage), with a
//! cross where it touched something, and a legend with each stage's outcome.

use semnav_core::candidates::CandidateSet;
use semnav_core::geometry::Point2;
use semnav_core::planner::Planner;
use semnav_core::scene::Scene;
use tiny_skia::Pixmap;

use crate::canvas::Canvas;
use crate::legend::{Legend, LegendRow, Swatch};
use crate::plan::{finish_scene, map_legend, scene_canvas, RenderOptions};
use crate::style::{candidate_color, rgb, Style};
use crate::RenderError;

/// One stage of a run, as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct StageTrace<'a> {
    /// The candidates offered at the stage's start.
    pub candidates: &'a CandidateSet,
    /// The path sent to the robot (empty if none was).
    pub path_m: &'a [Point2],
    /// Where the robot walked.
    pub track_m: Vec<Point2>,
    /// Where it touched something, if it did.
    pub collision_m: Option<Point2>,
    /// The stage's line in the legend ("stage 1: reached R in 14.2 s").
    pub caption: String,
}

/// Colour of the candidates drawn under the tracks.
fn candidate_grey() -> tiny_skia::Color {
    rgb(165, 165, 165)
}

/// Colour of collision marks.
fn collision_red() -> tiny_skia::Color {
    rgb(220, 0, 0)
}

/// Render a run of `scene`: see the module documentation. `verdict` is a last legend line ("mission:
/// success").
pub fn render_run(
    scene: &Scene,
    planner: &Planner,
    stages: &[StageTrace<'_>],
    verdict: &str,
    options: &RenderOptions,
) -> Result<Pixmap, RenderError> {
    let style = Style::default();
    let largest = stages
        .iter()
        .flat_map(|s| s.candidates.settings.buffers_cells.iter().copied())
        .max()
        .unwrap_or(0);
    let legend = run_legend(planner, stages, verdict, largest, options, &style);
    let mut canvas = scene_canvas(scene, planner, largest, &legend, options)?;
    for s in stages {
        for c in &s.candidates.candidates {
            canvas.stroke_polyline(&c.waypoints_m, candidate_grey(), 1.0, false);
        }
    }
    for (k, s) in stages.iter().enumerate() {
        let color = candidate_color(k);
        canvas.stroke_polyline(s.path_m, color, 0.6 * style.path_px, true);
        canvas.stroke_polyline(&s.track_m, color, style.path_px, false);
    }
    for at in stages.iter().filter_map(|s| s.collision_m) {
        draw_cross(&mut canvas, at);
    }
    finish_scene(&mut canvas, scene);
    canvas.draw_legend(&legend);
    Ok(canvas.into_pixmap())
}

fn draw_cross(canvas: &mut Canvas, at: Point2) {
    let half_m = 6.0 / canvas.px_per_m();
    for (dx, dy) in [(1.0, 1.0), (1.0, -1.0)] {
        let a = Point2::new(at.x - dx * half_m, at.y - dy * half_m);
        let b = Point2::new(at.x + dx * half_m, at.y + dy * half_m);
        canvas.stroke_polyline(&[a, b], collision_red(), 3.0, false);
    }
}

fn run_legend(
    planner: &Planner,
    stages: &[StageTrace<'_>],
    verdict: &str,
    largest_buffer_cells: u32,
    options: &RenderOptions,
    style: &Style,
) -> Legend {
    let mut rows = vec![LegendRow::heading("stages")];
    for (k, s) in stages.iter().enumerate() {
        rows.push(LegendRow::new(
            Swatch::Line {
                color: candidate_color(k),
                dashed: false,
            },
            s.caption.clone(),
        ));
    }
    rows.push(LegendRow::note(verdict, style.text));
    rows.push(LegendRow::heading("paths"));
    rows.push(LegendRow::new(
        Swatch::Line {
            color: style.muted_text,
            dashed: false,
        },
        "track walked",
    ));
    rows.push(LegendRow::new(
        Swatch::Line {
            color: style.muted_text,
            dashed: true,
        },
        "path sent to the robot",
    ));
    rows.push(LegendRow::new(
        Swatch::Line {
            color: candidate_grey(),
            dashed: false,
        },
        "candidates at each stage's start",
    ));
    if stages.iter().any(|s| s.collision_m.is_some()) {
        rows.push(LegendRow::note("x: collision", collision_red()));
    }
    rows.extend(map_legend(planner, largest_buffer_cells, style));
    rows.push(LegendRow::new(Swatch::Goal, "goal"));
    rows.push(LegendRow::new(Swatch::Robot, "robot start, heading"));
    Legend {
        title: Some(options.title.clone().unwrap_or_else(|| "run".to_string())),
        rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::candidates::plan_from_start;
    use semnav_core::scenario::{parse, ParseOptions};

    #[test]
    fn a_run_picture_shows_the_track_in_its_stage_colour_and_the_collision_in_red() {
        let text = "version: 1\nname: t\narena: {size_m: [1.0, 1.0], resolution_m: 0.01}\n\
                    robot: {pose: [0.1, 0.5, 0.0], footprint: {circle: {radius_m: 0.05}}}\n\
                    obstacles: [{id: b, rect: {center: [0.5, 0.8], size: [0.1, 0.1]}}]\n\
                    goals: [{id: G, position: [0.9, 0.5]}]\n\
                    mission: [{instruction: go}]\n";
        let s = parse(text, "t.yaml", "t", &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let track = vec![
            Point2::new(0.1, 0.3),
            Point2::new(0.5, 0.3),
            Point2::new(0.9, 0.3),
        ];
        let stage = StageTrace {
            candidates: &set,
            path_m: &set.candidates[0].waypoints_m,
            track_m: track,
            collision_m: Some(Point2::new(0.5, 0.65)),
            caption: "stage 1: collided with b".into(),
        };
        let options = RenderOptions {
            pixels_per_m: Some(200.0),
            ..RenderOptions::default()
        };
        let pixmap = render_run(&s.scene, &planner, &[stage], "mission: failure", &options).unwrap();
        let at = |p: Point2| {
            // The map's origin is at the margin; y points down.
            let x = options.margin_px as f64 + p.x * 200.0;
            let y = options.margin_px as f64 + (1.0 - p.y) * 200.0;
            let c = pixmap.pixel(x.round() as u32, y.round() as u32).unwrap();
            (c.red(), c.green(), c.blue())
        };
        assert_eq!(
            at(Point2::new(0.3, 0.3)),
            (31, 119, 180),
            "stage 1's track is blue"
        );
        assert_eq!(
            at(Point2::new(0.5, 0.65)),
            (220, 0, 0),
            "the collision is a red cross"
        );
    }
}
