//! The raw waypoint mode with a scripted model: valid plans pass, and every kind of bad plan is named
//! back to the model and never returned.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;
use std::sync::Mutex;

use async_trait::async_trait;
use semnav_core::candidates::plan_from_start;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{Goal, Scenario};
use semnav_mission::raw::{plan_raw, RawPolicy, RawRequest};
use semnav_reason::prompt::{Prompt, DEFAULT_RAW_TEMPLATE};
use semnav_reason::reasoner::{Backend, BackendError, DecisionContext, Reply};
use serde_json::Value;

struct Scripted {
    replies: Mutex<Vec<String>>,
    prompts: Mutex<Vec<String>>,
}

impl Scripted {
    fn new(replies: &[&str]) -> Self {
        Scripted {
            replies: Mutex::new(replies.iter().rev().map(|s| s.to_string()).collect()),
            prompts: Mutex::new(vec![]),
        }
    }
}

#[async_trait]
impl Backend for Scripted {
    fn name(&self) -> &str {
        "scripted"
    }
    async fn complete(&self, prompt: &Prompt, _schema: &Value) -> Result<Reply, BackendError> {
        self.prompts.lock().unwrap().push(prompt.user.clone());
        let text = self
            .replies
            .lock()
            .unwrap()
            .pop()
            .ok_or_else(|| BackendError::Failed("no more replies".into()))?;
        Ok(Reply {
            text,
            model: "scripted".into(),
            tokens: None,
        })
    }
}

fn course() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/course-1.yaml");
    scenario::load(&path, &ParseOptions::default()).unwrap()
}

fn plan(replies: &[&str]) -> (semnav_mission::raw::RawPlan, Vec<String>) {
    let s = course();
    let mut planner = Planner::new(&s.scene);
    let set = plan_from_start(&mut planner, &s);
    let goals: Vec<&Goal> = s.scene.goals.iter().collect();
    let request = RawRequest {
        context: DecisionContext {
            scenario: &s.name,
            stage: 1,
        },
        scene: &s.scene,
        from: s.scene.robot.pose,
        goals: &goals,
        scenario_context: None,
        instruction: &s.mission[0].instruction,
        goal_tolerance_m: s.planner.goal_tolerance_m,
        candidates: &set,
    };
    let backend = Scripted::new(replies);
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let plan = runtime
        .block_on(plan_raw(
            &backend,
            DEFAULT_RAW_TEMPLATE,
            &request,
            &RawPolicy::default(),
        ))
        .unwrap();
    let prompts = backend.prompts.lock().unwrap().clone();
    (plan, prompts)
}

const AROUND: &str = r#"{"mode":"waypoint_plan","waypoints":[[0.25,0.25],[0.75,0.25],[0.9,0.5]]}"#;
const THROUGH: &str = r#"{"mode":"waypoint_plan","waypoints":[[0.9,0.5]]}"#;

#[test]
fn a_valid_plan_is_returned() {
    let (p, prompts) = plan(&[AROUND]);
    assert_eq!(p.waypoints_m.unwrap().len(), 3);
    assert_eq!(p.goal.as_deref(), Some("G"));
    assert_eq!((p.attempts.len(), prompts.len()), (1, 1));
    assert!(
        prompts[0].contains("block: rectangle centred at (0.500, 0.500)"),
        "{}",
        prompts[0]
    );
}

#[test]
fn a_colliding_first_segment_is_named_and_corrected() {
    let (p, prompts) = plan(&[THROUGH, AROUND]);
    assert!(p.waypoints_m.is_some());
    let error = p.attempts[0].error.as_deref().unwrap();
    assert!(
        error.starts_with(
            "segment 0 from (0.100, 0.500) to (0.900, 0.500) makes the robot touch obstacle block"
        ),
        "{error}"
    );
    assert!(prompts[1].contains(error), "the second prompt names the problem");
}

#[test]
fn a_colliding_later_segment_is_named() {
    let (p, _) = plan(&[
        r#"{"mode":"waypoint_plan","waypoints":[[0.25,0.25],[0.5,0.5],[0.9,0.5]]}"#,
        AROUND,
    ]);
    assert!(
        p.attempts[0].error.as_deref().unwrap().starts_with("segment 1 "),
        "{:?}",
        p.attempts[0]
    );
}

#[test]
fn too_many_waypoints_outside_the_arena_and_short_of_the_goal() {
    let many: Vec<String> = (0..13)
        .map(|k| format!("[{:.2},0.25]", 0.2 + 0.05 * k as f64))
        .collect();
    let many = format!(r#"{{"mode":"waypoint_plan","waypoints":[{}]}}"#, many.join(","));
    let (p, _) = plan(&[
        &many,
        r#"{"mode":"waypoint_plan","waypoints":[[1.2,0.5],[0.9,0.5]]}"#,
        r#"{"mode":"waypoint_plan","waypoints":[[0.25,0.25]]}"#,
    ]);
    assert_eq!(p.waypoints_m, None, "no bad plan is returned");
    let errors: Vec<&str> = p.attempts.iter().map(|a| a.error.as_deref().unwrap()).collect();
    assert!(errors[0].contains("13 waypoints; at most 12"), "{errors:?}");
    assert!(
        errors[1].contains("waypoint 0 (1.200, 0.500) is outside the arena"),
        "{errors:?}"
    );
    assert!(errors[2].contains("m from goal G, the nearest"), "{errors:?}");
}

#[test]
fn retries_exhausted() {
    let (p, prompts) = plan(&[THROUGH, "no idea", THROUGH, AROUND]);
    assert_eq!(p.waypoints_m, None);
    assert_eq!(p.attempts.len(), 3, "bounded by max_tries");
    assert_eq!(prompts.len(), 3);
    assert!(p.attempts[1].error.as_deref().unwrap().contains("no JSON object"));
}
