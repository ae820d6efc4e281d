//! The plan picture drawn from a small scenario: size, colours where the scene says they must be, legend,
//! PNG output.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::geometry::{point_segment_distance, Point2};
use semnav_core::planner::Planner;
use semnav_core::scenario::{parse, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_viz::{candidate_color, plan_legend, render_plan, save_png, RenderError, RenderOptions, Style};
use tiny_skia::Pixmap;

const SCENARIO: &str = "\
version: 1
name: toxic-spill-03
arena:
  size_m: [1.0, 1.0]
  resolution_m: 0.01
robot:
  pose: [0.10, 0.10, 0.0]
  footprint: {circle: {radius_m: 0.06}}
obstacles:
  - id: bar
    rect: {center: [0.70, 0.55], size: [0.30, 0.03], angle_rad: 0.3}
    label: toxic spill
  - id: rock
    circle: {center: [0.40, 0.45], radius_m: 0.05}
  - id: crate
    polygon: [[0.55, 0.12], [0.68, 0.14], [0.60, 0.26]]
goals:
  - id: A
    position: [0.85, 0.80]
    label: charging dock
  - id: B
    position: [0.20, 0.85]
mission:
  - instruction: Go to the goal that is far from the toxic spill.
planner:
  buffers_cells: [0, 10]
";

/// The bar leaves room above it for buffer 10: since the near-endpoint relaxation needs clearance that
/// grows away from the goal, a goal boxed in by the bar and two walls closer than the buffer allows is
/// unreachable at that buffer (as it should be).
struct Fixture {
    scenario: Scenario,
    planner: Planner,
    set: CandidateSet,
}

fn fixture() -> Fixture {
    let scenario = parse(SCENARIO, "t.yaml", "t", &ParseOptions::default()).unwrap();
    let mut planner = Planner::new(&scenario.scene);
    let set = plan_from_start(&mut planner, &scenario);
    assert_eq!(set.candidates.len(), 4, "unplanned: {:?}", set.unplanned);
    Fixture {
        scenario,
        planner,
        set,
    }
}

fn render(f: &Fixture, options: &RenderOptions) -> Pixmap {
    render_plan(&f.scenario.scene, &f.planner, &f.set, options).unwrap()
}

/// The pixel under world point `p` with the default options (800 px/m on a 1 m arena, margin 24).
fn at(pixmap: &Pixmap, p: Point2) -> (u8, u8, u8) {
    let x = 24.0 + p.x * 800.0;
    let y = 24.0 + (1.0 - p.y) * 800.0;
    rgb(pixmap, x.floor() as u32, y.floor() as u32)
}

fn rgb(pixmap: &Pixmap, x: u32, y: u32) -> (u8, u8, u8) {
    let p = pixmap.pixel(x, y).unwrap();
    assert_eq!(p.alpha(), 255, "the picture is opaque");
    (p.red(), p.green(), p.blue())
}

fn close(a: (u8, u8, u8), b: (u8, u8, u8), tolerance: i32) -> bool {
    (a.0 as i32 - b.0 as i32).abs() <= tolerance
        && (a.1 as i32 - b.1 as i32).abs() <= tolerance
        && (a.2 as i32 - b.2 as i32).abs() <= tolerance
}

#[test]
fn size_follows_the_options() {
    let f = fixture();
    let style = Style::default();
    let scene = &f.scenario.scene;
    for (options, map_px) in [
        (RenderOptions::default(), 800),
        (
            RenderOptions {
                max_side_px: 500,
                ..RenderOptions::default()
            },
            500,
        ),
        (
            RenderOptions {
                pixels_per_m: Some(300.0),
                margin_px: 10,
                title: Some("a longer title than usual".into()),
                ..RenderOptions::default()
            },
            300,
        ),
    ] {
        let pixmap = render(&f, &options);
        let (lw, lh) = plan_legend(scene, &f.planner, &f.set, &options, &style).size_px(&style);
        let m = options.margin_px;
        assert_eq!(pixmap.width(), m + map_px + m + lw + m, "{options:?}");
        assert_eq!(pixmap.height(), m + map_px.max(lh) + m, "{options:?}");
    }
    let at_scale = |pixels_per_m| {
        let options = RenderOptions {
            pixels_per_m: Some(pixels_per_m),
            ..RenderOptions::default()
        };
        render_plan(scene, &f.planner, &f.set, &options)
    };
    assert!(matches!(at_scale(0.0), Err(RenderError::InvalidOptions { .. })));
    assert!(matches!(at_scale(1e6), Err(RenderError::TooLarge { .. })));
}

#[test]
fn goals_are_green_and_obstacles_dark() {
    let f = fixture();
    let pixmap = render(&f, &RenderOptions::default());
    for g in &f.scenario.scene.goals {
        let (r, gr, b) = at(&pixmap, g.position);
        assert!(
            gr > r + 60 && gr > b + 60,
            "goal {} centre is {:?}",
            g.id,
            (r, gr, b)
        );
    }
    for p in [
        Point2::new(0.40, 0.45),
        Point2::new(0.70, 0.55),
        Point2::new(0.61, 0.17),
    ] {
        let (r, g, b) = at(&pixmap, p);
        assert!(r < 90 && g < 90 && b < 90, "obstacle at {p:?} is {:?}", (r, g, b));
    }
    // Free floor far from everything stays white; the zone next to the rock is grey but not dark.
    assert_eq!(at(&pixmap, Point2::new(0.30, 0.25)), (255, 255, 255));
    let (r, g, b) = at(&pixmap, Point2::new(0.40, 0.52));
    assert!((150..250).contains(&r) && (150..250).contains(&g) && (150..250).contains(&b));
}

#[test]
fn candidates_are_drawn_in_their_colours() {
    let f = fixture();
    let pixmap = render(&f, &RenderOptions::default());
    let mut checked = 0;
    for c in f.set.candidates.iter().filter(|c| c.buffer_cells == 0) {
        let w = &c.waypoints_m;
        let Some(k) = (1..w.len()).find(|&k| w[k - 1].distance(w[k]) > 0.1) else {
            continue;
        };
        let mid = w[k - 1].plus(w[k]).scale(0.5);
        // Skip a point where another candidate's line, a goal or the robot could cover it.
        let covered = f.set.candidates.iter().filter(|o| o.index != c.index).any(|o| {
            o.waypoints_m
                .windows(2)
                .any(|s| point_segment_distance(mid, s[0], s[1]) < 8.0 / 800.0)
        });
        if covered {
            continue;
        }
        let want = candidate_color(c.index).to_color_u8();
        let want = (want.red(), want.green(), want.blue());
        let x = (24.0 + mid.x * 800.0).floor() as u32;
        let y = (24.0 + (1.0 - mid.y) * 800.0).floor() as u32;
        let hit = (x - 1..=x + 1)
            .flat_map(|x| (y - 1..=y + 1).map(move |y| (x, y)))
            .any(|(x, y)| close(rgb(&pixmap, x, y), want, 10));
        assert!(hit, "candidate #{} not drawn at {mid:?}", c.index);
        checked += 1;
    }
    assert!(checked >= 1, "no candidate segment could be checked");
    assert_ne!(candidate_color(0).to_color_u8(), candidate_color(1).to_color_u8());
}

#[test]
fn legend_has_content() {
    let f = fixture();
    let pixmap = render(&f, &RenderOptions::default());
    let panel_x = 24 + 800 + 24;
    let mut marked = 0;
    for y in 0..pixmap.height() {
        for x in panel_x..pixmap.width() {
            if rgb(&pixmap, x, y) != (255, 255, 255) {
                marked += 1;
            }
        }
    }
    assert!(marked > 1000, "{marked} legend pixels marked");
    let style = Style::default();
    let legend = plan_legend(
        &f.scenario.scene,
        &f.planner,
        &f.set,
        &RenderOptions::default(),
        &style,
    );
    let texts: Vec<&str> = legend.rows.iter().map(|r| r.text.as_str()).collect();
    let c = &f.set.candidates[1];
    let line = format!(
        "#1 goal {} buffer {}  {:.2} m",
        c.goal_id, c.buffer_cells, c.metrics.length_m
    );
    assert!(texts.contains(&line.as_str()), "{texts:?}");
    assert_eq!(legend.title.as_deref(), Some("candidate paths"));
}

#[test]
fn writes_a_png_and_names_the_file_it_cannot_write() {
    let f = fixture();
    let pixmap = render(&f, &RenderOptions::default());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plan.png");
    save_png(&pixmap, &path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    assert!(bytes.starts_with(&[0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a]));
    let back = Pixmap::decode_png(&bytes).unwrap();
    assert_eq!((back.width(), back.height()), (pixmap.width(), pixmap.height()));
    let missing = dir.path().join("no/such/dir/plan.png");
    let err = save_png(&pixmap, &missing).unwrap_err();
    assert!(matches!(err, RenderError::Write { .. }));
    assert!(err.to_string().contains("no/such/dir/plan.png"), "{err}");
}

/// Whether `p` is at least `margin_m` from every candidate's path.
fn off_the_paths(set: &CandidateSet, p: Point2, margin_m: f64) -> bool {
    set.candidates.iter().all(|c| {
        c.waypoints_m
            .windows(2)
            .all(|w| point_segment_distance(p, w[0], w[1]) > margin_m)
    })
}

#[test]
fn an_obstacles_keepout_zone_is_shaded_out_to_its_distance_and_labelled() {
    let text = SCENARIO.replace(
        "    circle: {center: [0.40, 0.45], radius_m: 0.05}\n",
        "    circle: {center: [0.40, 0.45], radius_m: 0.05}\n    keepout_m: 0.10\n",
    );
    let scenario = parse(&text, "t.yaml", "t", &ParseOptions::default()).unwrap();
    let mut planner = Planner::new(&scenario.scene);
    let set = plan_from_start(&mut planner, &scenario);
    let pixmap = render_plan(&scenario.scene, &planner, &set, &RenderOptions::default()).unwrap();
    let f = Fixture {
        scenario,
        planner,
        set,
    };
    let plain = render(&fixture(), &RenderOptions::default());
    // Above the rock: 13 cm from its edge is inside the zone (footprint 6 cm + keepout 10 cm), 22 cm
    // is not (nor in buffer 10's zone). Neither is on a path.
    let (inside, outside) = (Point2::new(0.40, 0.63), Point2::new(0.40, 0.72));
    assert!(off_the_paths(&f.set, inside, 0.01) && off_the_paths(&f.set, outside, 0.01));
    let (r, g, b) = at(&pixmap, inside);
    assert!(
        r > b + 40 && r > g + 20,
        "the zone is shaded warm: {:?}",
        (r, g, b)
    );
    let (r, _, b) = at(&plain, inside);
    assert!(
        r <= b,
        "without the keepout, the buffer's cool grey: {:?}",
        (r, b)
    );
    assert_eq!(at(&pixmap, outside), (255, 255, 255));
    // The legend says what the shade is; the label says the distance.
    let legend = plan_legend(
        &f.scenario.scene,
        &f.planner,
        &f.set,
        &RenderOptions::default(),
        &Style::default(),
    );
    assert!(
        legend.rows.iter().any(|r| r.text.contains("keepout")),
        "{:?}",
        legend.rows.iter().map(|r| &r.text).collect::<Vec<_>>()
    );
    assert_ne!(pixmap.data(), plain.data());
}
