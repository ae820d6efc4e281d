//! A perceived scene as a scenario file: alone (a one-stage "go to the nearest goal" mission), or
//! merged into a base scenario whose mission, context, planner settings and footprint it keeps, and
//! whose obstacle and goal ids and labels carry over to what is seen at the same place.

use semnav_core::geometry::Point2;
use semnav_core::scene::{PlannerConfig, Scenario, Scene, Stage};

use crate::render::shape_contains;

/// A seen goal takes the id and label of the base goal nearest to it within this distance, metres.
pub const GOAL_MATCH_M: f64 = 0.05;

/// The scenario of a perceived scene. With a `base`, ids and labels of base goals and obstacles at the
/// same places carry over, and its mission, context, planner settings and footprint are kept.
pub fn scenario_of(perceived: &Scene, base: Option<&Scenario>, name: &str) -> Scenario {
    let mut scene = perceived.clone();
    let Some(base) = base else {
        return Scenario {
            name: name.to_string(),
            scene,
            context: None,
            mission: vec![Stage {
                instruction: "Go to the nearest goal.".to_string(),
                expect: None,
            }],
            planner: PlannerConfig::default(),
        };
    };
    scene.robot.footprint = base.scene.robot.footprint;
    scene.arena.resolution_m = base.scene.arena.resolution_m;
    let mut taken = Vec::new();
    for g in &mut scene.goals {
        let nearest = base
            .scene
            .goals
            .iter()
            .filter(|b| !taken.contains(&b.id))
            .map(|b| (b.position.distance(g.position), b))
            .filter(|(d, _)| *d <= GOAL_MATCH_M)
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, b)) = nearest {
            g.id = b.id.clone();
            g.label = b.label.clone();
            taken.push(b.id.clone());
        }
    }
    let mut taken = Vec::new();
    for o in &mut scene.obstacles {
        let centre = centre_of(&o.shape);
        let hit = base
            .scene
            .obstacles
            .iter()
            .filter(|b| !taken.contains(&b.id))
            .find(|b| shape_contains(&b.shape, centre) || b.shape.distance_to_point(centre) < 0.02);
        if let Some(b) = hit {
            o.id = b.id.clone();
            o.label = b.label.clone();
            taken.push(b.id.clone());
        }
    }
    unique_ids(&mut scene);
    Scenario {
        name: name.to_string(),
        scene,
        context: base.context.clone(),
        mission: base.mission.clone(),
        planner: base.planner.clone(),
    }
}

fn centre_of(shape: &semnav_core::geometry::Shape) -> Point2 {
    let bb = shape.aabb();
    Point2::new((bb.min.x + bb.max.x) / 2.0, (bb.min.y + bb.max.y) / 2.0)
}

/// Rename later duplicates (a generated id that a base id also uses) with a suffix.
fn unique_ids(scene: &mut Scene) {
    let mut seen = std::collections::HashSet::new();
    for o in &mut scene.obstacles {
        while !seen.insert(o.id.clone()) {
            o.id.push('\'');
        }
    }
    let mut seen = std::collections::HashSet::new();
    for g in &mut scene.goals {
        while !seen.insert(g.id.clone()) {
            g.id.push('\'');
        }
    }
}
