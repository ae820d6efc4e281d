//! Prompt building from templates (minijinja): a system part (the robot, what the metrics mean, the rules
//! for the buffer, the answer schema) and a user part (what the robot knows, the labels, the instruction,
//! the candidates as compact JSON, the allowed buffers).
//!
//! The defaults ship in `templates/`; users can give their own files. A [`PromptInput`] is built from the
//! scene, the scenario's context and one instruction only, never from a stage, so the scoring part of a
//! scenario (`expect`) cannot reach a prompt.

use std::path::Path;

use minijinja::{context, Environment};
use serde::Serialize;
use serde_json::Value;

use semnav_core::candidates::{Candidate, CandidateSet};
use semnav_core::scene::Scene;

use crate::decision::{decision_schema, DecisionSpace};

/// The default system template.
pub const DEFAULT_SYSTEM_TEMPLATE: &str = include_str!("../templates/system.j2");
/// The default user template.
pub const DEFAULT_USER_TEMPLATE: &str = include_str!("../templates/user.j2");
/// The paper-style system template: the candidates' path metrics only, no descriptions of what lies
/// around each goal (the prompt design of Barkley et al., kept for comparison).
pub const PAPER_SYSTEM_TEMPLATE: &str = include_str!("../templates/paper_system.j2");
/// The paper-style user template.
pub const PAPER_USER_TEMPLATE: &str = include_str!("../templates/paper_user.j2");

/// Why a prompt could not be built.
#[derive(Debug, thiserror::Error)]
pub enum PromptError {
    /// A template file could not be read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// A template does not parse or does not render.
    #[error("template {name}: {source}")]
    Template {
        /// `system` or `user`, or the file.
        name: String,
        /// The template engine's error, with its line.
        source: minijinja::Error,
    },
}

/// The two templates of a prompt.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PromptTemplates {
    /// System part.
    pub system: String,
    /// User part.
    pub user: String,
}

impl Default for PromptTemplates {
    fn default() -> Self {
        PromptTemplates {
            system: DEFAULT_SYSTEM_TEMPLATE.to_string(),
            user: DEFAULT_USER_TEMPLATE.to_string(),
        }
    }
}

impl PromptTemplates {
    /// The paper-style templates ([`PAPER_SYSTEM_TEMPLATE`], [`PAPER_USER_TEMPLATE`]).
    pub fn paper() -> Self {
        PromptTemplates {
            system: PAPER_SYSTEM_TEMPLATE.to_string(),
            user: PAPER_USER_TEMPLATE.to_string(),
        }
    }

    /// These templates with either part replaced by a file's (`None` keeps it).
    pub fn with_files(self, system: Option<&Path>, user: Option<&Path>) -> Result<Self, PromptError> {
        let read = |p: &Path| {
            std::fs::read_to_string(p).map_err(|source| PromptError::Io {
                file: p.display().to_string(),
                source,
            })
        };
        Ok(PromptTemplates {
            system: system.map(read).transpose()?.unwrap_or(self.system),
            user: user.map(read).transpose()?.unwrap_or(self.user),
        })
    }
}

/// What a prompt is made of: the world and what the robot is told, never how it will be scored.
#[derive(Debug, Clone, Copy)]
pub struct PromptInput<'a> {
    /// The world.
    pub scene: &'a Scene,
    /// The scenario's context (what the robot knows).
    pub context: Option<&'a str>,
    /// This stage's instruction.
    pub instruction: &'a str,
    /// The candidates to choose from.
    pub candidates: &'a CandidateSet,
}

/// A rendered prompt.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Prompt {
    /// The system message.
    pub system: String,
    /// The user message.
    pub user: String,
    /// How many bytes at the start of `user` the other questions of one decision start with too
    /// (what the robot knows and the mission), 0 if none is marked. A backend may decode that much
    /// once, on its own, and reuse it for each of them whichever call asks them. Not recorded: it
    /// only tells where the shared text ends.
    #[serde(skip)]
    pub stem: usize,
}

impl Prompt {
    /// A prompt with no shared start marked.
    pub fn new(system: String, user: String) -> Self {
        Prompt {
            system,
            user,
            stem: 0,
        }
    }

    /// This prompt with its first `stem_bytes` of `user` marked as shared ([`Prompt::stem`]); a
    /// length past the end of `user`, or not on a character boundary, marks nothing.
    pub fn with_stem(self, stem_bytes: usize) -> Self {
        let stem = if self.user.is_char_boundary(stem_bytes) {
            stem_bytes
        } else {
            0
        };
        Prompt { stem, ..self }
    }
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

/// One candidate as the compact JSON line a prompt lists.
pub fn candidate_json(c: &Candidate) -> Value {
    let m = &c.metrics;
    let mut map = serde_json::Map::new();
    map.insert("index".into(), c.index.into());
    map.insert("goal".into(), c.goal_id.clone().into());
    map.insert(
        "goal_label".into(),
        c.goal_label.clone().map_or(Value::Null, Value::from),
    );
    map.insert("buffer_cells".into(), c.buffer_cells.into());
    map.insert("length_m".into(), round3(m.length_m).into());
    map.insert("turns".into(), m.turns.into());
    map.insert("obstacles_near_path".into(), m.obstacles_near_path.len().into());
    map.insert(
        "min_clearance_m".into(),
        m.min_clearance_m.map(round3).map_or(Value::Null, Value::from),
    );
    map.insert(
        "mean_clearance_m".into(),
        m.mean_clearance_m.map(round3).map_or(Value::Null, Value::from),
    );
    let surroundings = c
        .descriptor
        .split_once(": ")
        .map_or(c.descriptor.as_str(), |(_, rest)| rest);
    map.insert("goal_surroundings".into(), surroundings.into());
    Value::Object(map)
}

/// Render the minijinja `template` (called `name` in errors) with `values`, block tags' newlines trimmed.
pub fn render_template(name: &str, template: &str, values: &minijinja::Value) -> Result<String, PromptError> {
    let wrap = |source| PromptError::Template {
        name: name.to_string(),
        source,
    };
    let mut env = Environment::new();
    env.set_trim_blocks(true);
    env.add_template(name, template).map_err(wrap)?;
    env.get_template(name)
        .and_then(|t| t.render(values))
        .map_err(wrap)
}

/// Render `templates` for `input`.
pub fn render(templates: &PromptTemplates, input: &PromptInput<'_>) -> Result<Prompt, PromptError> {
    let set = input.candidates;
    let space = DecisionSpace::of(set);
    let scene = input.scene;
    let labels: Vec<String> = scene
        .obstacles
        .iter()
        .filter_map(|o| o.label.as_ref().map(|l| format!("obstacle {}: {l}", o.id)))
        .chain(
            scene
                .goals
                .iter()
                .filter_map(|g| g.label.as_ref().map(|l| format!("goal {}: {l}", g.id))),
        )
        .collect();
    let paths: Vec<Value> = set.candidates.iter().map(candidate_json).collect();
    let candidates: Vec<String> = paths.iter().map(Value::to_string).collect();
    let buffers = format!("{:?}", space.buffers_cells);
    let values = context! {
        arena_width_m => scene.arena.size_m[0],
        arena_height_m => scene.arena.size_m[1],
        resolution_cm => round3(scene.arena.resolution_m * 100.0),
        near_path_cm => round3(set.settings.near_path_m * 100.0),
        buffers => buffers,
        schema => decision_schema(&space).to_string(),
        context => input.context.map(str::trim),
        labels => labels,
        instruction => input.instruction.trim(),
        candidates => candidates,
        paths => minijinja::Value::from_serialize(&paths),
    };
    Ok(Prompt::new(
        render_template("system", &templates.system, &values)?,
        render_template("user", &templates.user, &values)?,
    ))
}

/// The default template of the raw waypoint mode (one message: the model plans the motion itself).
pub const DEFAULT_RAW_TEMPLATE: &str = include_str!("../templates/raw.j2");

/// What the raw waypoint mode shows a model: the robot, the goals, the obstacles, the instruction.
#[derive(Debug, Clone, Copy)]
pub struct RawInput<'a> {
    /// The world.
    pub scene: &'a Scene,
    /// Where the robot is.
    pub from: semnav_core::scene::Pose2,
    /// The goals it may go to (the instruction says which).
    pub goals: &'a [&'a semnav_core::scene::Goal],
    /// The scenario's context.
    pub context: Option<&'a str>,
    /// This stage's instruction.
    pub instruction: &'a str,
    /// Most waypoints allowed.
    pub max_waypoints: usize,
}

fn describe_shape(o: &semnav_core::scene::Obstacle) -> String {
    use semnav_core::geometry::Shape;
    let shape = match &o.shape {
        Shape::Rect {
            center,
            size,
            angle_rad,
        } => format!(
            "rectangle centred at ({:.3}, {:.3}), {:.3} x {:.3} m, rotated {:.1} degrees",
            center.x,
            center.y,
            size[0],
            size[1],
            angle_rad.to_degrees()
        ),
        Shape::Circle { center, radius_m } => {
            format!(
                "disc centred at ({:.3}, {:.3}), radius {:.3} m",
                center.x, center.y, radius_m
            )
        }
        Shape::Polygon(v) => {
            let pts: Vec<String> = v.iter().map(|p| format!("({:.3}, {:.3})", p.x, p.y)).collect();
            format!("polygon {}", pts.join(", "))
        }
    };
    match &o.label {
        Some(l) => format!("{}: {shape} ({l})", o.id),
        None => format!("{}: {shape}", o.id),
    }
}

/// The raw waypoint mode's prompt (the whole instruction goes in the user message; the system message
/// is empty).
pub fn render_raw(template: &str, input: &RawInput<'_>) -> Result<Prompt, PromptError> {
    let scene = input.scene;
    let values = context! {
        arena_width_m => scene.arena.size_m[0],
        arena_height_m => scene.arena.size_m[1],
        radius_m => round3(scene.robot.footprint.circumscribed_radius_m()),
        x => round3(input.from.position.x),
        y => round3(input.from.position.y),
        heading_deg => (input.from.heading_rad.to_degrees()).round(),
        goals => input.goals.iter().map(|g| context! {
            id => g.id.clone(),
            x => round3(g.position.x),
            y => round3(g.position.y),
            label => g.label.clone(),
        }).collect::<Vec<_>>(),
        obstacles => scene.obstacles.iter().map(describe_shape).collect::<Vec<_>>(),
        context => input.context.map(str::trim),
        instruction => input.instruction.trim(),
        max_waypoints => input.max_waypoints,
        schema => crate::decision::waypoint_schema(scene.arena.size_m, input.max_waypoints).to_string(),
    };
    Ok(Prompt::new(
        String::new(),
        render_template("raw", template, &values)?,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{self, ParseOptions};
    use semnav_core::scene::Scenario;

    fn example(name: &str) -> Scenario {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples")
            .join(name);
        scenario::load(&path, &ParseOptions::default()).unwrap()
    }

    fn prompt_of(s: &Scenario) -> Prompt {
        prompt_with(s, &PromptTemplates::default())
    }

    fn prompt_with(s: &Scenario, templates: &PromptTemplates) -> Prompt {
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, s);
        let input = PromptInput {
            scene: &s.scene,
            context: s.context.as_deref(),
            instruction: &s.mission[0].instruction,
            candidates: &set,
        };
        render(templates, &input).unwrap()
    }

    #[test]
    fn toxic_spill_prompt() {
        let p = prompt_of(&example("toxic-spill.yaml"));
        insta::assert_snapshot!("toxic_spill_system", p.system);
        insta::assert_snapshot!("toxic_spill_user", p.user);
    }

    #[test]
    fn the_paper_prompt_lists_path_metrics_and_no_surroundings() {
        let p = prompt_with(&example("toxic-spill.yaml"), &PromptTemplates::paper());
        insta::assert_snapshot!("toxic_spill_paper_user", p.user);
        assert!(
            p.system.contains("\"selected_candidate\""),
            "the schema: {}",
            p.system
        );
        assert!(!p.user.contains("cm away"), "{}", p.user);
        assert!(prompt_of(&example("toxic-spill.yaml")).user.contains("cm away"));
    }

    #[test]
    fn two_stage_prompt() {
        let p = prompt_of(&example("two-stage.yaml"));
        insta::assert_snapshot!("two_stage_user", p.user);
    }

    #[test]
    fn raw_prompt() {
        let s = example("toxic-spill.yaml");
        let input = RawInput {
            scene: &s.scene,
            from: s.scene.robot.pose,
            goals: &[&s.scene.goals[0], &s.scene.goals[1]],
            context: s.context.as_deref(),
            instruction: &s.mission[0].instruction,
            max_waypoints: 8,
        };
        insta::assert_snapshot!(
            "toxic_spill_raw",
            render_raw(DEFAULT_RAW_TEMPLATE, &input).unwrap().user
        );
        // With one goal the prompt names it alone.
        let one = render_raw(
            DEFAULT_RAW_TEMPLATE,
            &RawInput {
                goals: &[&s.scene.goals[1]],
                ..input
            },
        )
        .unwrap()
        .user;
        assert!(one.contains("\n\nGoal: B at (0.75, 0.28)\n\nObstacles:"), "{one}");
        assert!(!one.contains("Goals"), "{one}");
    }

    #[test]
    fn expect_never_reaches_the_prompt() {
        let mut s = example("toxic-spill.yaml");
        // Scoring values no other part of the scene has.
        let expect = s.mission[0].expect.as_mut().unwrap();
        expect.buffer_cells = Some(7_777);
        if let Some(avoid) = expect.avoid.as_mut() {
            avoid.min_distance_m = 0.123_456;
        }
        let p = prompt_of(&s);
        let text = format!("{}\n{}", p.system, p.user);
        for marker in ["7777", "0.123456", "expect", "min_distance", "avoid"] {
            assert!(!text.contains(marker), "the prompt leaks `{marker}`");
        }
    }

    #[test]
    fn user_templates_override_and_errors_name_the_template() {
        let dir = tempfile::tempdir().unwrap();
        let user = dir.path().join("user.j2");
        std::fs::write(
            &user,
            "Do this: {{ instruction }} ({{ candidates | length }} options)",
        )
        .unwrap();
        let templates = PromptTemplates::default().with_files(None, Some(&user)).unwrap();
        let s = example("low-battery.yaml");
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let input = PromptInput {
            scene: &s.scene,
            context: None,
            instruction: "charge",
            candidates: &set,
        };
        let p = render(&templates, &input).unwrap();
        assert_eq!(
            p.user,
            format!("Do this: charge ({} options)", set.candidates.len())
        );
        let broken = PromptTemplates {
            system: "{% if %}".into(),
            user: String::new(),
        };
        let e = render(&broken, &input).unwrap_err();
        assert!(e.to_string().starts_with("template system:"), "{e}");
        assert!(matches!(
            PromptTemplates::default().with_files(Some(&dir.path().join("nope.j2")), None),
            Err(PromptError::Io { .. })
        ));
    }
}
