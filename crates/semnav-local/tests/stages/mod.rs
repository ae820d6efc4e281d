//! A scenario's stages as a mission meets them, for the model tests and the decision bench: each stage's
//! candidates planned from the goal the previous stage expects, and the decision request of a stage.

use semnav_core::candidates::{plan_candidates, CandidateSet};
use semnav_core::planner::Planner;
use semnav_core::scene::Scenario;
use semnav_reason::prompt::PromptInput;
use semnav_reason::reasoner::{DecisionContext, DecisionRequest};

/// The candidates of every stage, each from the goal the previous stage expects.
pub fn stage_sets(s: &Scenario) -> Vec<CandidateSet> {
    let mut planner = Planner::new(&s.scene);
    let mut from = s.scene.robot.pose.position;
    let mut reached: Vec<String> = Vec::new();
    let mut sets = Vec::new();
    for stage in &s.mission {
        let goals = s.scene.goals.iter().filter(|g| !reached.contains(&g.id));
        sets.push(plan_candidates(&mut planner, &s.scene, &s.planner, from, goals));
        let goal = &stage
            .expect
            .as_ref()
            .expect("every example stage has expect")
            .goal;
        from = s.scene.goal(goal).expect("the expected goal exists").position;
        reached.push(goal.clone());
    }
    sets
}

/// The decision request of stage `stage` (from 0), with its candidates `sets[stage]`.
pub fn request<'a>(s: &'a Scenario, sets: &'a [CandidateSet], stage: usize) -> DecisionRequest<'a> {
    DecisionRequest {
        context: DecisionContext {
            scenario: &s.name,
            stage: stage + 1,
        },
        input: PromptInput {
            scene: &s.scene,
            context: s.context.as_deref(),
            instruction: &s.mission[stage].instruction,
            candidates: &sets[stage],
        },
    }
}
