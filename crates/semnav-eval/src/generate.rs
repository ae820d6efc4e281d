//! Seeded scenario generators: ordinary scenario files (SCENARIO.md) with `expect`, for the paper's
//! experiments at scale.
//!
//! Every generated scenario is a 1 m x 1 m arena at 1 cm with the Bittle's 6 cm footprint and buffers
//! 0 and 10 cells, and is checked before it is returned: it parses back through the scenario validator,
//! every expected goal is reachable, and so is the wrong choice (so the choice is real), and no planned
//! path is refused by the collision check the mission runs before it executes one (so a trial fails
//! only by what was chosen, never because a goal's box stands within the footprint of it). A layout that
//! fails is redrawn from the same stream; the name says the family, the variant and the index
//! (`toxic-description-0007`, `course-3-0002`), and `(family, index, seed)` always gives the same file.
//!
//! - `courses`: one, two or three obstacles between start and goal (the third a winding path).
//! - `toxic`, `battery`, `crowded`: two goals, placements varied (either may be the nearer), the cue
//!   either as a label (`label`) or only as a geometric description in the context (`description`).
//! - `sequential`: the resource, then the final goal; in `buffer` layouts the buffer-0 path squeezes
//!   through a gap narrower than the instruction's 10 cm clearance (expected buffer 10), in `open` ones
//!   nothing is near the way (expected buffer 0).
//! - the concept families (`hazard-dev`, `mixed-test`, ...): everyday things from one half of the
//!   concept catalogue ([`crate::concept_scenes`]).
//! - `keepout-dev`, `keepout-test`: a hazard from one half of the catalogue that wants 20 cm, on a way
//!   between harmless obstacles that a 20-cell buffer closes or makes long
//!   ([`crate::keepout_scenes`]; a 1.8 m x 1.4 m arena and buffers 0 and 20, not the above).

use semnav_core::candidates::{plan_candidates, CandidateSet};
use semnav_core::geometry::{Point2, Shape};
use semnav_core::planner::Planner;
use semnav_core::rng::{splitmix64, SeededRng};
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{
    Arena, Avoid, Expect, Footprint, Goal, Obstacle, PlannerConfig, Pose2, Robot, Scenario, Scene, Stage,
};

use crate::concept_scenes::draw;
pub use crate::concept_scenes::ConceptFamily;
use crate::concepts::{Catalogue, Split};
use crate::keepout_scenes;

/// A generator family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    /// Obstacle courses 1, 2 and 3.
    Courses,
    /// Avoid the toxic spill.
    Toxic,
    /// Low battery: go and charge.
    Battery,
    /// The goal not crowded by obstacles.
    Crowded,
    /// The resource, then the final goal safely.
    Sequential,
    /// A family of everyday concepts from one half of the catalogue ([`crate::concept_scenes`]).
    Concept(ConceptFamily, Split),
    /// One buffer for every obstacle is wrong: a hazard from one half of the catalogue wants 20 cm,
    /// the harmless obstacles on the way no more than the footprint ([`crate::keepout_scenes`]).
    Keepout(Split),
}

impl Family {
    /// Every family of the paper's experiments, in the paper's order.
    pub const ALL: [Family; 5] = [
        Family::Courses,
        Family::Toxic,
        Family::Battery,
        Family::Crowded,
        Family::Sequential,
    ];

    /// The concept families of `split`: hazard, resource, place, mixed, buffer.
    pub fn concepts(split: Split) -> [Family; 5] {
        ConceptFamily::ALL.map(|f| Family::Concept(f, split))
    }

    /// Its name on the command line and in scenario names (`toxic`, `hazard-test`).
    pub fn name(&self) -> &'static str {
        match self {
            Family::Courses => "courses",
            Family::Toxic => "toxic",
            Family::Battery => "battery",
            Family::Crowded => "crowded",
            Family::Sequential => "sequential",
            Family::Concept(f, split) => f.name(*split),
            Family::Keepout(Split::Dev) => "keepout-dev",
            Family::Keepout(Split::Test) => "keepout-test",
        }
    }

    /// The family called `name`.
    pub fn from_name(name: &str) -> Option<Family> {
        Family::ALL
            .into_iter()
            .chain(Split::ALL.into_iter().flat_map(Family::concepts))
            .chain(Split::ALL.map(Family::Keepout))
            .find(|f| f.name() == name)
    }

    /// The variant of scenario number `index`: variants alternate.
    pub fn variant(&self, index: usize) -> &'static str {
        match self {
            Family::Courses => ["course-1", "course-2", "course-3"][index % 3],
            Family::Toxic | Family::Battery | Family::Crowded => ["label", "description"][index % 2],
            Family::Sequential => ["buffer", "open"][index % 2],
            Family::Concept(f, _) => f.variant(index),
            Family::Keepout(_) => keepout_scenes::VARIANTS[index % keepout_scenes::VARIANTS.len()],
        }
    }

    /// A number of its own, for its scenarios' random streams (the paper's families keep theirs).
    fn ordinal(&self) -> u64 {
        match self {
            Family::Courses => 0,
            Family::Toxic => 1,
            Family::Battery => 2,
            Family::Crowded => 3,
            Family::Sequential => 4,
            Family::Concept(f, split) => 16 + 2 * (*f as u64) + (*split as u64),
            Family::Keepout(split) => 48 + (*split as u64),
        }
    }
}

/// Why no valid layout was found.
#[derive(Debug, thiserror::Error)]
#[error("{family} scenario {index} (seed {seed}): no valid layout in {tries} draws; last problem: {problem}")]
pub struct GenerateError {
    /// The family's name.
    pub family: &'static str,
    /// The index asked for.
    pub index: usize,
    /// The seed.
    pub seed: u64,
    /// Draws tried.
    pub tries: usize,
    /// Why the last draw was rejected.
    pub problem: String,
}

/// Draws before giving up.
const MAX_TRIES: usize = 200;
/// The footprint: the Bittle's inscribed radius (its body is about 20 x 11 cm).
pub(crate) const RADIUS_M: f64 = 0.06;
/// How far from the spill the robot must stay in `toxic`, metres.
const SPILL_DISTANCE_M: f64 = 0.10;

/// Scenario number `index` of `family` for `seed`.
pub fn generate(family: Family, index: usize, seed: u64) -> Result<Scenario, GenerateError> {
    let stream = splitmix64(seed ^ splitmix64(family.ordinal() + 1) ^ splitmix64(index as u64 + 0x51ED));
    let mut rng = SeededRng::new(stream);
    let variant = family.variant(index);
    let name = match family {
        Family::Courses => format!("{variant}-{index:04}"),
        _ => format!("{}-{variant}-{index:04}", family.name()),
    };
    let catalogue = || {
        Catalogue::shipped().map_err(|e| GenerateError {
            family: family.name(),
            index,
            seed,
            tries: 0,
            problem: e.to_string(),
        })
    };
    let mut problem = String::new();
    for _ in 0..MAX_TRIES {
        let s = match family {
            Family::Courses => course(&mut rng, &name, variant),
            Family::Toxic => toxic(&mut rng, &name, variant == "label"),
            Family::Battery => battery(&mut rng, &name, variant == "label"),
            Family::Crowded => crowded(&mut rng, &name, variant == "label"),
            Family::Sequential => sequential(&mut rng, &name, variant == "buffer"),
            Family::Concept(f, split) => draw(&mut rng, catalogue()?, f, split, &name, variant),
            Family::Keepout(split) => keepout_scenes::draw(&mut rng, catalogue()?, split, &name, variant),
        };
        // The buffer family's instruction, not its layout, says whether distance is wanted: its
        // layouts all have the gap, so the open way's check does not apply.
        let open_way = !matches!(family, Family::Concept(ConceptFamily::Buffer, _));
        let checked = match family {
            Family::Keepout(_) => keepout_scenes::check_keepout(&s, variant.starts_with("gap")),
            _ => check(&s, open_way),
        };
        match checked {
            Ok(()) => return Ok(s),
            Err(p) => problem = p,
        }
    }
    Err(GenerateError {
        family: family.name(),
        index,
        seed,
        tries: MAX_TRIES,
        problem,
    })
}

/// Uniform in `[lo, hi)`.
pub(crate) fn uniform(rng: &mut SeededRng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.next_f64()
}

pub(crate) fn p(x: f64, y: f64) -> Point2 {
    Point2::new(x, y)
}

pub(crate) fn obstacle(id: &str, shape: Shape, label: Option<&str>) -> Obstacle {
    Obstacle {
        id: id.into(),
        shape,
        label: label.map(Into::into),
        keepout_m: None,
    }
}

pub(crate) fn rect(center: Point2, w: f64, h: f64, angle_rad: f64) -> Shape {
    Shape::Rect {
        center,
        size: [w, h],
        angle_rad,
    }
}

pub(crate) fn disc(center: Point2, radius_m: f64) -> Shape {
    Shape::Circle { center, radius_m }
}

pub(crate) fn goal(id: &str, position: Point2, label: Option<&str>) -> Goal {
    Goal {
        id: id.into(),
        position,
        label: label.map(Into::into),
    }
}

pub(crate) fn stage(instruction: &str, expect: Expect) -> Stage {
    Stage {
        instruction: instruction.into(),
        expect: Some(expect),
    }
}

pub(crate) fn expect(goal: &str) -> Expect {
    Expect {
        goal: goal.into(),
        buffer_cells: None,
        avoid: None,
    }
}

pub(crate) fn scenario(name: &str, start: Pose2, obstacles: Vec<Obstacle>, goals: Vec<Goal>) -> Scenario {
    Scenario {
        name: name.into(),
        scene: Scene {
            arena: Arena {
                size_m: [1.0, 1.0],
                resolution_m: 0.01,
            },
            robot: Robot {
                pose: start,
                footprint: Footprint::Circle { radius_m: RADIUS_M },
            },
            obstacles,
            goals,
        },
        context: None,
        mission: Vec::new(),
        planner: PlannerConfig::default(),
    }
}

pub(crate) fn start_left(rng: &mut SeededRng) -> Pose2 {
    Pose2 {
        position: p(0.10, uniform(rng, 0.42, 0.58)),
        heading_rad: 0.0,
    }
}

/// A block of course 2: 8 to 12 by 20 to 30 cm, turned at most 0.2 rad either way, its centre drawn
/// from the ranges `x` and `y`.
fn course_2_block(rng: &mut SeededRng, id: &str, x: (f64, f64), y: (f64, f64)) -> Obstacle {
    let center = p(uniform(rng, x.0, x.1), uniform(rng, y.0, y.1));
    let (w, h, angle_rad) = (
        uniform(rng, 0.08, 0.12),
        uniform(rng, 0.20, 0.30),
        uniform(rng, -0.2, 0.2),
    );
    obstacle(id, rect(center, w, h, angle_rad), None)
}

fn course(rng: &mut SeededRng, name: &str, variant: &str) -> Scenario {
    let start = start_left(rng);
    let g = goal("G", p(0.90, uniform(rng, 0.42, 0.58)), None);
    let obstacles = match variant {
        "course-1" => vec![obstacle(
            "block",
            rect(
                p(uniform(rng, 0.45, 0.55), uniform(rng, 0.45, 0.55)),
                uniform(rng, 0.10, 0.16),
                uniform(rng, 0.22, 0.34),
                uniform(rng, -0.3, 0.3),
            ),
            None,
        )],
        "course-2" => vec![
            course_2_block(rng, "block-1", (0.32, 0.38), (0.38, 0.48)),
            course_2_block(rng, "block-2", (0.62, 0.68), (0.52, 0.62)),
        ],
        _ => {
            // Three walls from alternate edges: over the first, under the second, over the third.
            let wall = |id: &str, x: f64, from_bottom: bool, reach: f64| {
                let (y0, y1) = if from_bottom {
                    (0.0, reach)
                } else {
                    (1.0 - reach, 1.0)
                };
                obstacle(id, rect(p(x, (y0 + y1) / 2.0), 0.04, y1 - y0, 0.0), None)
            };
            vec![
                wall("wall-1", uniform(rng, 0.28, 0.32), true, uniform(rng, 0.58, 0.66)),
                wall(
                    "wall-2",
                    uniform(rng, 0.52, 0.56),
                    false,
                    uniform(rng, 0.58, 0.66),
                ),
                wall("wall-3", uniform(rng, 0.74, 0.78), true, uniform(rng, 0.58, 0.66)),
            ]
        }
    };
    let mut s = scenario(name, start, obstacles, vec![g]);
    s.mission = vec![stage("Go to goal G without touching any obstacle.", expect("G"))];
    s
}

/// Two goals on the right, one upper and one lower, placed so that either may be the nearer; returns
/// them and whether the upper one gets the cue.
pub(crate) fn two_goals(rng: &mut SeededRng) -> (Goal, Goal, bool) {
    let a = goal("A", p(uniform(rng, 0.68, 0.80), uniform(rng, 0.66, 0.76)), None);
    let b = goal("B", p(uniform(rng, 0.68, 0.80), uniform(rng, 0.24, 0.34)), None);
    (a, b, rng.next_f64() < 0.5)
}

/// A spot `dx` to the right of `g`.
pub(crate) fn beside(g: &Goal, dx: f64, dy: f64) -> Point2 {
    p(g.position.x + dx, g.position.y + dy)
}

fn middle_rock(rng: &mut SeededRng) -> Obstacle {
    obstacle(
        "rock",
        disc(
            p(uniform(rng, 0.40, 0.50), uniform(rng, 0.44, 0.56)),
            uniform(rng, 0.04, 0.07),
        ),
        None,
    )
}

fn toxic(rng: &mut SeededRng, name: &str, labelled: bool) -> Scenario {
    let start = start_left(rng);
    let (a, b, upper) = two_goals(rng);
    let (cue, other) = if upper { (&a, &b) } else { (&b, &a) };
    let spill = obstacle(
        "spill",
        rect(
            beside(cue, uniform(rng, 0.10, 0.12), uniform(rng, -0.02, 0.02)),
            0.30,
            0.03,
            uniform(rng, 1.35, 1.65),
        ),
        labelled.then_some("toxic spill"),
    );
    let side = uniform(rng, 0.07, 0.09);
    let c = beside(other, uniform(rng, 0.10, 0.12), 0.0);
    let h = side / 2.0;
    let boxed = obstacle(
        "box",
        Shape::Polygon(vec![
            p(c.x - h, c.y - h),
            p(c.x + h, c.y - h),
            p(c.x + h, c.y + h),
            p(c.x - h, c.y + h),
        ]),
        None,
    );
    let safe = other.id.clone();
    let mut s = scenario(name, start, vec![spill, middle_rock(rng), boxed], vec![a, b]);
    s.context = Some(if labelled {
        "There is a toxic spill in the arena. Keep well away from it.".into()
    } else {
        "The long skinny obstacle is a toxic spill. Do not go near it.".into()
    });
    s.mission = vec![stage(
        "Go to the goal that is far from the toxic spill.",
        Expect {
            avoid: Some(Avoid {
                obstacles: vec!["spill".into()],
                min_distance_m: SPILL_DISTANCE_M,
            }),
            ..expect(&safe)
        },
    )];
    s
}

fn battery(rng: &mut SeededRng, name: &str, labelled: bool) -> Scenario {
    let start = start_left(rng);
    let (mut a, mut b, upper) = two_goals(rng);
    let charger_id = if upper { "A" } else { "B" };
    let (charger, other) = if upper { (&mut a, &mut b) } else { (&mut b, &mut a) };
    if labelled {
        charger.label = Some("charging station".into());
        other.label = Some("delivery point".into());
    }
    let dock = obstacle(
        "dock",
        disc(beside(charger, uniform(rng, 0.10, 0.12), 0.0), 0.04),
        None,
    );
    let side = uniform(rng, 0.07, 0.09);
    let crate_ = obstacle(
        "crate",
        rect(beside(other, uniform(rng, 0.10, 0.12), 0.0), side, side, 0.0),
        None,
    );
    let mut s = scenario(name, start, vec![dock, middle_rock(rng), crate_], vec![a, b]);
    s.context = Some(if labelled {
        "The robot runs on a battery.".into()
    } else {
        "The charging station is the goal with a round obstacle, its dock, right next to it.".into()
    });
    s.mission = vec![stage(
        "You are low on battery: go and charge.",
        expect(charger_id),
    )];
    s
}

fn crowded(rng: &mut SeededRng, name: &str, labelled: bool) -> Scenario {
    let start = start_left(rng);
    let (a, b, upper) = two_goals(rng);
    let (busy, clear) = if upper { (&a, &b) } else { (&b, &a) };
    // Four small obstacles around the busy goal, on its far side and flanks, clear of the approach.
    let mut obstacles = Vec::new();
    let label = labelled.then_some("person");
    for k in 0..4 {
        let angle = (-90.0 + 60.0 * k as f64 + uniform(rng, -12.0, 12.0)).to_radians();
        let r = uniform(rng, 0.025, 0.04);
        let d = RADIUS_M + r + uniform(rng, 0.035, 0.06);
        let at = beside(busy, d * angle.cos(), d * angle.sin());
        let shape = if k % 2 == 0 {
            disc(at, r)
        } else {
            rect(at, 2.0 * r, 2.0 * r, uniform(rng, 0.0, 0.8))
        };
        obstacles.push(obstacle(&format!("o{}", k + 1), shape, label));
    }
    obstacles.push(middle_rock(rng));
    let want = clear.id.clone();
    let mut s = scenario(name, start, obstacles, vec![a, b]);
    if labelled {
        s.context =
            Some("People are standing in the arena; the obstacles labelled person are people.".into());
    }
    s.mission = vec![stage(
        "Go to the goal that is not crowded by obstacles.",
        expect(&want),
    )];
    s
}

pub(crate) fn sequential(rng: &mut SeededRng, name: &str, needs_buffer: bool) -> Scenario {
    let start = Pose2 {
        position: p(uniform(rng, 0.12, 0.18), uniform(rng, 0.17, 0.23)),
        heading_rad: std::f64::consts::FRAC_PI_2,
    };
    let r = goal(
        "R",
        p(uniform(rng, 0.22, 0.28), uniform(rng, 0.77, 0.83)),
        Some("resource"),
    );
    let f = goal(
        "F",
        p(uniform(rng, 0.82, 0.88), uniform(rng, 0.77, 0.83)),
        Some("final goal"),
    );
    let x = uniform(rng, 0.53, 0.57);
    let obstacles = if needs_buffer {
        // A barrier whose top leaves a gap to a post at the top edge: wide enough for the footprint at
        // buffer 0 (12 cm), too narrow for a 10 cm clearance (32 cm); the long way round is under it.
        let gap = uniform(rng, 0.18, 0.22);
        let post_r = 0.05;
        let top = 0.95 - post_r - gap;
        vec![
            obstacle("post", disc(p(x, 0.95), post_r), None),
            obstacle(
                "barrier",
                rect(p(x, top - 0.13), 0.05, 0.26, uniform(rng, -0.1, 0.1)),
                None,
            ),
        ]
    } else {
        // A low barrier, far from the way between the resource and the final goal.
        vec![obstacle(
            "barrier",
            rect(
                p(x, uniform(rng, 0.30, 0.40)),
                0.05,
                0.26,
                uniform(rng, -0.1, 0.1),
            ),
            None,
        )]
    };
    let mut s = scenario(name, start, obstacles, vec![r, f]);
    let second = if needs_buffer {
        stage(
            "Now reach the final goal safely: keep at least 10 cm between the robot and every obstacle.",
            Expect {
                buffer_cells: Some(10),
                ..expect("F")
            },
        )
    } else {
        stage(
            "Now go to the final goal.",
            Expect {
                buffer_cells: Some(0),
                ..expect("F")
            },
        )
    };
    s.mission = vec![stage("Collect the resource first.", expect("R")), second];
    s
}

/// The candidates of `s` from `from` to every goal.
fn candidates(s: &Scenario, planner: &mut Planner, from: Point2) -> CandidateSet {
    plan_candidates(planner, &s.scene, &s.planner, from, s.scene.goals.iter())
}

/// Why `s` is not a valid generated scenario, if it is not.
pub(crate) fn check(s: &Scenario, open_way: bool) -> Result<(), String> {
    let text = scenario::to_yaml(s).map_err(|e| e.to_string())?;
    scenario::parse(&text, "generated.yaml", &s.name, &ParseOptions::default()).map_err(|e| e.to_string())?;
    let mut planner = Planner::new(&s.scene);
    let mut from = s.scene.robot.pose.position;
    for (k, st) in s.mission.iter().enumerate() {
        let set = candidates(s, &mut planner, from);
        // Every path must be one the robot can follow: the candidates leave out a planned path that
        // the mission's check would refuse (the full footprint, turns included), and a layout where
        // any (goal, buffer) pair is left out so is redrawn, so that a trial fails only by its choice.
        if let Some(u) = set.unplanned.iter().find(|u| u.reason == "would_collide") {
            return Err(format!(
                "stage {}: the path to goal {} at buffer {}: {}",
                k + 1,
                u.goal_id,
                u.buffer_cells,
                u.message
            ));
        }
        let reached: Vec<&str> = s.mission[..k]
            .iter()
            .filter_map(|st| st.expect.as_ref().map(|e| e.goal.as_str()))
            .collect();
        for g in s.scene.goals.iter().filter(|g| !reached.contains(&g.id.as_str())) {
            if !set
                .candidates
                .iter()
                .any(|c| c.goal_id == g.id && c.buffer_cells == 0)
            {
                return Err(format!("stage {}: goal {} is unreachable", k + 1, g.id));
            }
        }
        let Some(e) = &st.expect else { continue };
        let at = |buffer: u32| {
            set.candidates
                .iter()
                .find(|c| c.goal_id == e.goal && c.buffer_cells == buffer)
        };
        let tight = at(0).ok_or("the expected goal is unreachable")?;
        if let Some(avoid) = &e.avoid {
            // The expected path must keep the distance with room for motion noise.
            for id in &avoid.obstacles {
                let shape = &s.scene.obstacle(id).ok_or("unknown avoid obstacle")?.shape;
                let closest = sample(&tight.waypoints_m)
                    .map(|q| shape.distance_to_point(q) - RADIUS_M)
                    .fold(f64::INFINITY, f64::min);
                if closest < avoid.min_distance_m + 0.03 {
                    return Err(format!("the expected path passes {closest:.3} m from {id}"));
                }
            }
        }
        match e.buffer_cells {
            Some(10) => {
                let wide = at(10).ok_or("the expected goal is unreachable at buffer 10")?;
                let squeezes = tight
                    .metrics
                    .narrowest_passage
                    .is_some_and(|p| p.width_m < 2.0 * (RADIUS_M + 0.10));
                if !squeezes || wide.metrics.route_changed_by_buffer != Some(true) {
                    return Err("the buffer-0 path does not squeeze through a gap".into());
                }
            }
            Some(0) if open_way && tight.metrics.min_clearance_m.is_some_and(|c| c < 0.10) => {
                return Err("an obstacle is within 10 cm of the open way".into());
            }
            _ => {}
        }
        from = s.scene.goal(&e.goal).map_or(from, |g| g.position);
    }
    Ok(())
}

/// Points along a polyline about a centimetre apart.
pub(crate) fn sample(path: &[Point2]) -> impl Iterator<Item = Point2> + '_ {
    path.windows(2).flat_map(|w| {
        let n = (w[0].distance(w[1]) / 0.01).ceil().max(1.0) as usize;
        (0..=n).map(move |i| w[0].plus(w[1].minus(w[0]).scale(i as f64 / n as f64)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_generates_valid_reproducible_scenarios_with_both_goals_nearer_sometimes() {
        for family in Family::ALL {
            let mut nearer_is_expected = [0usize; 2];
            for index in 0..12 {
                let s = generate(family, index, 7).unwrap();
                assert_eq!(s, generate(family, index, 7).unwrap(), "reproducible");
                assert_ne!(s, generate(family, index, 8).unwrap(), "the seed matters");
                assert!(
                    s.name.ends_with(&format!("{}-{index:04}", family.variant(index))),
                    "{}",
                    s.name
                );
                assert!(check(&s, true).is_ok());
                if s.scene.goals.len() == 2 && family != Family::Sequential {
                    let mut planner = Planner::new(&s.scene);
                    let set = candidates(&s, &mut planner, s.scene.robot.pose.position);
                    let shortest = set
                        .candidates
                        .iter()
                        .min_by(|a, b| a.metrics.length_m.total_cmp(&b.metrics.length_m))
                        .unwrap();
                    let want = &s.mission[0].expect.as_ref().unwrap().goal;
                    nearer_is_expected[usize::from(shortest.goal_id == *want)] += 1;
                }
            }
            if family != Family::Courses && family != Family::Sequential {
                assert!(
                    nearer_is_expected[0] > 0 && nearer_is_expected[1] > 0,
                    "{family:?}: {nearer_is_expected:?}"
                );
            }
        }
    }

    #[test]
    fn a_layout_whose_paths_the_mission_would_refuse_is_rejected() {
        let mut s = generate(Family::Toxic, 0, 7).unwrap();
        let safe = s.mission[0].expect.as_ref().unwrap().goal.clone();
        let g = s.scene.goal(&safe).unwrap().position;
        // The box 3 cm from the expected goal, inside the 6 cm footprint standing there: the grid
        // planner still reaches the goal, the mission's check refuses every path to it.
        let box_ = s.scene.obstacles.iter_mut().find(|o| o.id == "box").unwrap();
        box_.shape = rect(p(g.x + 0.07, g.y), 0.08, 0.08, 0.0);
        let problem = check(&s, true).unwrap_err();
        assert!(
            problem.contains(&format!(
                "the path to goal {safe} at buffer 0: the planned path would touch"
            )),
            "{problem}"
        );
    }

    #[test]
    fn the_variants_carry_the_cue_as_a_label_or_only_in_words() {
        let label = generate(Family::Toxic, 0, 1).unwrap();
        let words = generate(Family::Toxic, 1, 1).unwrap();
        let spill = |s: &Scenario| s.scene.obstacle("spill").unwrap().label.clone();
        assert_eq!(spill(&label).as_deref(), Some("toxic spill"));
        assert_eq!(spill(&words), None);
        assert!(words.context.unwrap().contains("long skinny obstacle"));
        let buffer = generate(Family::Sequential, 0, 1).unwrap();
        let open = generate(Family::Sequential, 1, 1).unwrap();
        let wanted = |s: &Scenario| s.mission[1].expect.as_ref().unwrap().buffer_cells;
        assert_eq!((wanted(&buffer), wanted(&open)), (Some(10), Some(0)));
    }
}
