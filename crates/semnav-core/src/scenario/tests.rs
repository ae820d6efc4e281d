use super::*;

const GOOD: &str = "\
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
    rect: {center: [0.70, 0.62], size: [0.30, 0.03], angle_rad: 0.0}
    label: toxic spill
  - id: rock
    circle: {center: [0.40, 0.45], radius_m: 0.05}
  - id: crate
    polygon: [[0.20, 0.20], [0.30, 0.20], [0.25, 0.30]]
goals:
  - id: A
    position: [0.85, 0.80]
    label: charging dock
  - id: B
    position: [0.20, 0.85]
context: |
  The long skinny obstacle is a toxic spill. Do not go near it.
mission:
  - instruction: Go to the goal that is far from the toxic spill.
    expect:
      goal: B
      buffer_cells: 0
      avoid: {obstacles: [bar], min_distance_m: 0.10}
  - instruction: Now go to the final goal and keep a safe distance from obstacles.
    expect: {goal: A}
planner:
  buffers_cells: [0, 20]
  goal_tolerance_m: 0.05
";

fn parse_str(text: &str) -> Result<Scenario, ScenarioError> {
    parse(text, "t.yaml", "t", &ParseOptions::default())
}

/// The single problem of an invalid text.
fn problem(text: &str) -> Problem {
    match parse_str(text) {
        Err(ScenarioError::Invalid { mut problems, .. }) => {
            assert_eq!(problems.len(), 1, "{problems:?}");
            problems.remove(0)
        }
        other => panic!("expected an invalid-file error, got {other:?}"),
    }
}

#[test]
fn parses_the_documented_example() {
    let s = parse_str(GOOD).unwrap();
    assert_eq!(s.name, "toxic-spill-03");
    assert_eq!(s.scene.obstacles.len(), 3);
    assert_eq!(s.scene.obstacles[0].label.as_deref(), Some("toxic spill"));
    assert_eq!(s.mission.len(), 2);
    assert_eq!(s.mission[0].expect.as_ref().unwrap().goal, "B");
    assert_eq!(s.planner.buffers_cells, vec![0, 20]);
}

#[test]
fn writes_back_what_it_read() {
    let s = parse_str(GOOD).unwrap();
    let text = to_yaml(&s).unwrap();
    let again = parse(&text, "w.yaml", "w", &ParseOptions::default()).unwrap();
    assert_eq!(s, again);
}

#[test]
fn name_defaults_to_file_name() {
    let text = GOOD.replace("name: toxic-spill-03\n", "");
    assert_eq!(
        parse(&text, "dir/x.yaml", "x", &ParseOptions::default())
            .unwrap()
            .name,
        "x"
    );
}

#[test]
fn unknown_key_names_key_and_line() {
    let p = problem(&GOOD.replace(
        "    rect: {center: [0.70, 0.62], size:",
        "    rect: {center: [0.70, 0.62], sise:",
    ));
    assert_eq!(p.kind, ProblemKind::UnknownKey("sise".into()));
    assert_eq!(p.key, "obstacles[0].rect.sise");
    assert_eq!(p.line, Some(11));
    let p = problem(&GOOD.replace("context: |", "colour: red\ncontext: |"));
    assert_eq!(p.kind, ProblemKind::UnknownKey("colour".into()));
    assert_eq!(p.line, Some(23));
}

#[test]
fn missing_id_is_reported() {
    let p = problem(&GOOD.replace("  - id: rock\n", "  - label: rock\n"));
    assert_eq!(p.kind, ProblemKind::MissingKey("id".into()));
    assert_eq!(p.key, "obstacles[1].id");
    assert!(p.line.is_some());
}

#[test]
fn duplicate_ids() {
    let p = problem(&GOOD.replace("id: rock", "id: bar"));
    assert_eq!(
        p.kind,
        ProblemKind::DuplicateId {
            id: "bar".into(),
            first_line: 10
        }
    );
    assert_eq!((p.key.as_str(), p.line), ("obstacles[1].id", Some(13)));
    let p = problem(
        &GOOD
            .replace("  - id: B\n", "  - id: A\n")
            .replace("goal: B", "goal: A"),
    );
    assert_eq!(p.key, "goals[1].id");
}

#[test]
fn shape_count() {
    let p = problem(&GOOD.replace(
        "    circle: {center: [0.40, 0.45], radius_m: 0.05}\n",
        "    circle: {center: [0.40, 0.45], radius_m: 0.05}\n    polygon: [[0, 0], [1, 0], [1, 1]]\n",
    ));
    assert_eq!(p.kind, ProblemKind::ShapeCount(vec!["circle", "polygon"]));
    assert_eq!((p.key.as_str(), p.line), ("obstacles[1]", Some(13)));
    let p = problem(&GOOD.replace("    circle: {center: [0.40, 0.45], radius_m: 0.05}\n", ""));
    assert_eq!(p.kind, ProblemKind::ShapeCount(vec![]));
}

#[test]
fn non_positive_sizes() {
    let p = problem(&GOOD.replace("size: [0.30, 0.03]", "size: [0.30, 0.0]"));
    assert_eq!(p.kind, ProblemKind::NotPositive(0.0));
    assert_eq!((p.key.as_str(), p.line), ("obstacles[0].rect.size", Some(11)));
    let p = problem(&GOOD.replace("radius_m: 0.05", "radius_m: -0.05"));
    assert_eq!(p.key, "obstacles[1].circle.radius_m");
    let p = problem(&GOOD.replace("size_m: [1.0, 1.0]", "size_m: [1.0, -1.0]"));
    assert_eq!((p.key.as_str(), p.line), ("arena.size_m", Some(4)));
    let p = problem(&GOOD.replace("radius_m: 0.06", "radius_m: 0"));
    assert_eq!(p.key, "robot.footprint.circle.radius_m");
    let p = problem(&GOOD.replace("radius_m: 0.05", "radius_m: .nan"));
    assert!(matches!(p.kind, ProblemKind::NotFinite(_)));
}

#[test]
fn grid_limit() {
    let p = problem(&GOOD.replace("resolution_m: 0.01", "resolution_m: 0.0001"));
    assert!(
        matches!(
            p.kind,
            ProblemKind::GridTooLarge(crate::limits::GridTooLarge {
                cols: 10000,
                rows: 10000,
                ..
            })
        ),
        "{p:?}"
    );
    assert_eq!((p.key.as_str(), p.line), ("arena.resolution_m", Some(5)));
    let small = ParseOptions {
        max_grid_cells: 100,
        ..ParseOptions::default()
    };
    assert!(parse(GOOD, "t.yaml", "t", &small).is_err());
}

/// The arena's sides as `[w, h]` at `res`, in the documented example.
fn arena(w: &str, h: &str, res: &str) -> String {
    GOOD.replace("size_m: [1.0, 1.0]", &format!("size_m: [{w}, {h}]"))
        .replace("resolution_m: 0.01", &format!("resolution_m: {res}"))
        .replace("pose: [0.10, 0.10, 0.0]", "pose: [0.0, 0.0, 0.0]")
}

#[test]
fn grid_limit_counts_the_rounded_sides() {
    // Regression: 1e-9 columns times 1e10 rows passed as 10 cells, then each side was rounded up to one
    // cell and 10 GB was asked for.
    let p = problem(&arena("1.0e-9", "1.0e7", "0.001"));
    let ProblemKind::GridTooLarge(e) = p.kind else {
        panic!("{p:?}")
    };
    assert_eq!((e.cols, e.rows, e.cells), (1, 10_000_000_000, 10_000_000_000));
    // 0.1 column x 1e8 rows passed as 1e7 cells and built 1e8.
    let p = problem(&arena("0.0001", "100000", "0.001"));
    assert!(matches!(p.kind, ProblemKind::GridTooLarge(_)), "{p:?}");
    assert!(
        p.kind.to_string().contains("(max_grid_cells)"),
        "names the limit: {}",
        p.kind
    );
    // Sides whose product overflows.
    let p = problem(&arena("1.0e300", "1.0e300", "1.0e-300"));
    assert!(matches!(p.kind, ProblemKind::GridTooLarge(_)), "{p:?}");
    // Exactly at the limit is fine: 5000 x 5000.
    parse_str(&arena("50.0", "50.0", "0.01")).unwrap();
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let s = parse_str(&format!("\u{feff}{GOOD}")).unwrap();
    assert_eq!(s.name, "toxic-spill-03");
}

#[test]
fn empty_ids_are_rejected() {
    let p = problem(&GOOD.replace("id: rock", "id: ''"));
    assert_eq!(
        (p.key.as_str(), p.kind),
        ("obstacles[1].id", ProblemKind::EmptyId)
    );
    // The first stage expects goal B, which now names no goal: a second problem.
    let Err(ScenarioError::Invalid { problems, .. }) = parse_str(&GOOD.replace("id: B", "id: \"\"")) else {
        panic!()
    };
    let p = problems.iter().find(|p| p.key == "goals[1].id").unwrap();
    assert_eq!((&p.kind, p.line), (&ProblemKind::EmptyId, Some(21)));
}

#[test]
fn a_goal_tolerance_beyond_the_arena_is_rejected() {
    let p = problem(&GOOD.replace("goal_tolerance_m: 0.05", "goal_tolerance_m: 1e308"));
    assert_eq!(p.key, "planner.goal_tolerance_m");
    assert!(matches!(p.kind, ProblemKind::BeyondArena { .. }), "{p:?}");
    assert_eq!(p.line, Some(35));
    parse_str(&GOOD.replace("goal_tolerance_m: 0.05", "goal_tolerance_m: 1.4")).unwrap();
}

#[test]
fn buffers_above_the_limit_are_rejected() {
    let p = problem(&GOOD.replace("buffers_cells: [0, 20]", "buffers_cells: [0, 4294967295]"));
    assert_eq!(
        p.kind,
        ProblemKind::BufferTooLarge {
            found: 4_294_967_295,
            limit: 1000
        }
    );
    assert!(p.kind.to_string().contains("max_buffer_cells"));
    parse_str(&GOOD.replace("buffers_cells: [0, 20]", "buffers_cells: [0, 1000]")).unwrap();
}

#[test]
fn obstacle_and_vertex_counts_are_limited() {
    let o = ParseOptions {
        max_obstacles: 2,
        max_polygon_vertices: 3,
        ..ParseOptions::default()
    };
    let Err(ScenarioError::Invalid { problems, .. }) = parse(GOOD, "t.yaml", "t", &o) else {
        panic!()
    };
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert_eq!(problems[0].key, "obstacles");
    assert!(
        problems[0]
            .kind
            .to_string()
            .ends_with("3 obstacles exceed the limit of 2 (max_obstacles)"),
        "{}",
        problems[0].kind
    );
    // Regression: one polygon of 100,000 vertices took 54 s. Its 300,000 YAML nodes are refused before
    // it is parsed; one of 5,000 vertices is parsed and refused before anything is built.
    let ring = |n: usize| {
        let vertex = |i: usize| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            format!("[{:.6}, {:.6}]", 0.5 + 0.2 * a.cos(), 0.5 + 0.2 * a.sin())
        };
        let vertices: Vec<String> = (0..n).map(vertex).collect();
        let triangle = "polygon: [[0.20, 0.20], [0.30, 0.20], [0.25, 0.30]]";
        GOOD.replace(triangle, &format!("polygon: [{}]", vertices.join(", ")))
    };
    assert_eq!(problem(&ring(100_000)).kind, ProblemKind::TooManyNodes(200_000));
    let p = problem(&ring(5_000));
    assert_eq!(p.key, "obstacles[2].polygon");
    assert_eq!(
        p.kind,
        ProblemKind::TooMany {
            what: "vertices",
            found: 5_000,
            limit: 1000,
            limit_name: "max_polygon_vertices"
        }
    );
}

#[test]
fn deep_nesting_is_refused_before_the_deserializer_sees_it() {
    let p = problem(&"[".repeat(200_000));
    assert_eq!(p.kind, ProblemKind::TooDeep(32));
    let flat = format!("[{}]", vec!["1"; 300_000].join(", "));
    assert_eq!(problem(&flat).kind, ProblemKind::TooManyNodes(200_000));
}

#[test]
fn expect_goal_must_exist() {
    let p = problem(&GOOD.replace("expect: {goal: A}", "expect: {goal: Z}"));
    assert_eq!(
        p.kind,
        ProblemKind::UnknownGoal {
            id: "Z".into(),
            known: "A, B".into()
        }
    );
    assert_eq!((p.key.as_str(), p.line), ("mission[1].expect.goal", Some(32)));
    let p = problem(&GOOD.replace("avoid: {obstacles: [bar]", "avoid: {obstacles: [bra]"));
    assert_eq!(p.kind, ProblemKind::UnknownObstacle("bra".into()));
}

#[test]
fn pose_outside_arena() {
    let p = problem(&GOOD.replace("pose: [0.10, 0.10, 0.0]", "pose: [1.10, 0.10, 0.0]"));
    assert!(matches!(p.kind, ProblemKind::PoseOutsideArena { .. }));
    assert_eq!((p.key.as_str(), p.line), ("robot.pose", Some(7)));
}

#[test]
fn wrong_types_and_syntax() {
    let p = problem(&GOOD.replace("resolution_m: 0.01", "resolution_m: fine"));
    assert!(matches!(p.kind, ProblemKind::Syntax(_)));
    assert_eq!((p.key.as_str(), p.line), ("arena.resolution_m", Some(5)));
    let p = problem("version: 1\narena: [unclosed\n");
    assert!(matches!(p.kind, ProblemKind::Syntax(_)));
    assert!(p.line.is_some());
    let p = problem(&GOOD.replace("version: 1", "version: 2"));
    assert_eq!(p.kind, ProblemKind::UnsupportedVersion(2));
}

#[test]
fn several_problems_are_all_reported_in_line_order() {
    let text = GOOD
        .replace("id: rock", "id: bar")
        .replace("expect: {goal: A}", "expect: {goal: Z}");
    let Err(ScenarioError::Invalid { problems, .. }) = parse_str(&text) else {
        panic!()
    };
    assert_eq!(problems.len(), 2);
    assert!(problems[0].line < problems[1].line);
    let shown = ScenarioError::Invalid {
        file: "t.yaml".into(),
        problems,
    }
    .to_string();
    assert!(shown.starts_with("t.yaml:13:"), "{shown}");
    assert!(
        shown.contains("mission[1].expect.goal: names no goal: `Z`"),
        "{shown}"
    );
}

#[test]
fn planner_buffers() {
    let p = problem(&GOOD.replace("buffers_cells: [0, 20]", "buffers_cells: []"));
    assert_eq!(p.kind, ProblemKind::Empty);
    let p = problem(&GOOD.replace("buffers_cells: [0, 20]", "buffers_cells: [20, 0, 20]"));
    assert_eq!(p.kind, ProblemKind::Repeated("20".into()));
    let s = parse_str(&GOOD.replace("buffers_cells: [0, 20]", "buffers_cells: [20, 0]")).unwrap();
    assert_eq!(s.planner.buffers_cells, vec![0, 20], "sorted");
}

#[test]
fn a_hand_set_keepout_is_read_and_written_back() {
    let text = GOOD.replace(
        "    label: toxic spill\n",
        "    label: toxic spill\n    keepout_m: 0.15\n",
    );
    let s = parse_str(&text).unwrap();
    assert_eq!(s.scene.obstacles[0].keepout_m, Some(0.15));
    assert_eq!(s.scene.obstacles[1].keepout_m, None);
    let again = parse_str(&to_yaml(&s).unwrap()).unwrap();
    assert_eq!(again, s);
}

#[test]
fn a_negative_or_non_numeric_keepout_is_rejected_with_its_key_and_line() {
    let with = |value: &str| {
        GOOD.replace(
            "    label: toxic spill\n",
            &format!("    label: toxic spill\n    keepout_m: {value}\n"),
        )
    };
    let p = problem(&with("-0.1"));
    assert_eq!(p.kind, ProblemKind::Negative(-0.1));
    assert_eq!((p.key.as_str(), p.line), ("obstacles[0].keepout_m", Some(13)));
    let p = problem(&with(".inf"));
    assert!(matches!(p.kind, ProblemKind::NotFinite(_)), "{p:?}");
    let p = problem(&with("far"));
    assert!(matches!(p.kind, ProblemKind::Syntax(_)), "{p:?}");
    assert_eq!((p.key.as_str(), p.line), ("obstacles[0].keepout_m", Some(13)));
}

#[test]
fn keepouts_beyond_the_arena_or_too_many_distinct_ones_are_refused() {
    let p = problem(&GOOD.replace(
        "    label: toxic spill\n",
        "    label: toxic spill\n    keepout_m: 2.0\n",
    ));
    assert!(matches!(p.kind, ProblemKind::BeyondArena { .. }), "{p:?}");
    assert_eq!(p.key, "obstacles[0].keepout_m");
    // Nine obstacles, each with its own keepout: one more distinct value than the limit.
    let many: String = (0..9)
        .map(|i| {
            format!("  - {{id: k{i}, circle: {{center: [0.5, 0.5], radius_m: 0.01}}, keepout_m: 0.0{i}}}\n")
        })
        .collect();
    let p = problem(&GOOD.replace("obstacles:\n", &format!("obstacles:\n{many}")));
    assert_eq!(
        p.kind,
        ProblemKind::TooMany {
            what: "distinct keepout_m values",
            found: 9,
            limit: 8,
            limit_name: "max_keepouts"
        }
    );
    // Eight distinct values (and repeats of them) are fine.
    let eight: String = (0..12)
        .map(|i| {
            format!(
                "  - {{id: k{i}, circle: {{center: [0.5, 0.5], radius_m: 0.01}}, keepout_m: 0.0{}}}\n",
                i % 8
            )
        })
        .collect();
    parse_str(&GOOD.replace("obstacles:\n", &format!("obstacles:\n{eight}"))).unwrap();
}
