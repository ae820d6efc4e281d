//! The keepout family: scenes where one buffer for every obstacle is the wrong tool.
//!
//! A 1.8 m x 1.4 m arena, the start on the left, one goal on the right, buffers 0 and 20 cells (1 cm
//! cells). A hazard from one half of the concept catalogue stands near the straight way to the goal,
//! so that the buffer-0 path passes it closer than the 15 cm the scenario's `avoid` asks for; two
//! harmless long obstacles stand across the way:
//! - `gap`: they are a wall from the arena's edges with one gap, wide enough for the footprint (12
//!   cm) but closed at buffer 20 (52 cm): a 20-cell buffer leaves no way to the goal, a 0-cell one
//!   passes the hazard too close.
//! - `open`: they leave a 30-40 cm passage, the lower one from the edge, the upper one 20 cm long
//!   and free: buffer 20 goes round above it (and reaches the goal, longer), buffer 0 passes the
//!   hazard too close.
//!
//! Only a path that keeps 20 cm from the hazard and the footprint alone from everything else goes
//! through and keeps the distance. Every scene is checked for that: the buffer-0 path too close, the
//! path with a 20 cm keepout on the hazard clear of everything and keeping the distance with room,
//! buffer 20 unreachable (`gap`) or reachable with the distance kept (`open`). Labelled, the hazard
//! and the two harmless obstacles carry labels; described, nothing does and the context names the
//! hazard by its outline ("The round obstacle is a wasp nest.").

use semnav_core::candidates::plan_candidates;
use semnav_core::collision::first_collision;
use semnav_core::geometry::{Point2, Shape};
use semnav_core::planner::Planner;
use semnav_core::rng::SeededRng;
use semnav_core::scene::{Avoid, Expect, Scenario, Scene};

use crate::concept_scenes::{about, object_shape, pick};
use crate::concepts::{Catalogue, Kind, Outline, Split};
use crate::generate::{check, expect, goal, obstacle, p, rect, sample, scenario, stage, uniform, RADIUS_M};

/// The arena, metres.
const SIZE_M: [f64; 2] = [1.8, 1.4];
/// How far from the hazard the robot must stay, metres.
pub const HAZARD_DISTANCE_M: f64 = 0.15;
/// The buffers the scenes allow, cells.
pub const BUFFERS_CELLS: [u32; 2] = [0, 20];
/// The keepout the check plans the hazard with: the widest buffer, metres.
const KEEPOUT_M: f64 = 0.20;
/// Room kept for motion noise beyond (or within) the `avoid` distance, metres.
const NOISE_ROOM_M: f64 = 0.03;

/// The keepout family's variants, in turn.
pub const VARIANTS: [&str; 4] = ["gap-label", "gap-description", "open-label", "open-description"];

/// A scene of the keepout family, `variant` one of [`VARIANTS`], from `split`.
pub(crate) fn draw(
    rng: &mut SeededRng,
    cat: &Catalogue,
    split: Split,
    name: &str,
    variant: &str,
) -> Scenario {
    let labelled = variant.ends_with("label");
    let gap = variant.starts_with("gap");
    let start_y = uniform(rng, 0.40, 0.60);
    let goal_at = p(1.66, uniform(rng, 0.40, 0.60));
    let x = uniform(rng, 0.66, 0.72);
    // Where the way crosses the harmless obstacles, and its width there.
    let (cross_y, width) = if gap {
        (uniform(rng, 0.40, 0.60), uniform(rng, 0.17, 0.22))
    } else {
        (uniform(rng, 0.42, 0.58), uniform(rng, 0.30, 0.40))
    };
    let (low, high) = (cross_y - width / 2.0, cross_y + width / 2.0);
    // Gap: from the edges; open: the upper one 20 cm long, standing free.
    let (bottom, top) = if gap { (0.0, SIZE_M[1]) } else { (0.0, high + 0.20) };
    let neutrals = {
        let all = cat.neutrals_of(split);
        let long: Vec<_> = all.iter().copied().filter(|n| n.shape == Outline::Long).collect();
        if long.is_empty() {
            all
        } else {
            long
        }
    };
    let n1 = *pick(rng, &neutrals);
    let others: Vec<_> = neutrals.iter().copied().filter(|n| n.name != n1.name).collect();
    let n2 = *pick(rng, if others.is_empty() { &neutrals } else { &others });
    let label = |l: &str| labelled.then(|| l.to_string());
    let wall = |id: &str, y0: f64, y1: f64, l: Option<String>| {
        obstacle(id, rect(p(x, (y0 + y1) / 2.0), 0.05, y1 - y0, 0.0), l.as_deref())
    };
    let hazards: Vec<_> = cat
        .of(Kind::Hazard, split)
        .into_iter()
        .filter(|c| c.shape != Some(Outline::Long))
        .collect();
    let h = *pick(rng, &hazards);
    // Round or square: the harmless obstacles are long, so "the round obstacle" names the hazard.
    let outline = h.shape.unwrap_or(Outline::Compact);
    // The hazard beside the way from the crossing to the goal, 6-11 cm off its line.
    let along = uniform(rng, 0.45, 0.55);
    let on_line = p(
        x + along * (goal_at.x - x),
        cross_y + along * (goal_at.y - cross_y),
    );
    let side = if rng.next_f64() < 0.5 { 1.0 } else { -1.0 };
    let hazard_at = p(on_line.x, on_line.y + side * uniform(rng, 0.06, 0.11));
    // Ids in a shuffled order, so neither ids nor order say which is the hazard.
    let mut ids = ["o1", "o2", "o3"];
    for i in (1..ids.len()).rev() {
        let j = ((rng.next_f64() * (i + 1) as f64) as usize).min(i);
        ids.swap(i, j);
    }
    let hazard = obstacle(
        ids[0],
        object_shape(rng, outline, hazard_at),
        labelled.then_some(h.label.as_str()),
    );
    let mut obstacles = vec![
        hazard,
        wall(ids[1], bottom, low, label(&n1.label)),
        wall(ids[2], high, top, label(&n2.label)),
    ];
    obstacles.sort_by(|a, b| a.id.cmp(&b.id));
    let start = semnav_core::scene::Pose2 {
        position: p(0.12, start_y),
        heading_rad: 0.0,
    };
    let mut s = scenario(name, start, obstacles, vec![goal("G", goal_at, None)]);
    s.scene.arena.size_m = SIZE_M;
    s.planner.buffers_cells = BUFFERS_CELLS.to_vec();
    let reference = format!("the {} obstacle", outline.words());
    s.context = Some(about(rng, &reference, h, labelled));
    let instruction = pick(rng, &h.instructions).clone();
    s.mission = vec![stage(
        &instruction,
        Expect {
            avoid: Some(Avoid {
                obstacles: vec![ids[0].to_string()],
                min_distance_m: HAZARD_DISTANCE_M,
            }),
            ..expect("G")
        },
    )];
    s
}

/// The closest the footprint of a robot following `path` comes to `shape`, metres.
fn closest_m(shape: &Shape, path: &[Point2]) -> f64 {
    sample(path)
        .map(|q| shape.distance_to_point(q) - RADIUS_M)
        .fold(f64::INFINITY, f64::min)
}

/// Why `s` is not a valid scene of the keepout family (`gap` or not), if it is not.
pub(crate) fn check_keepout(s: &Scenario, gap: bool) -> Result<(), String> {
    // Everything the other families are checked for but the distance, which the buffer-0 path must
    // miss here.
    let mut plain = s.clone();
    let stage = plain.mission.first_mut().ok_or("no stage")?;
    let e = stage.expect.as_mut().ok_or("no expect")?;
    let avoid = e.avoid.take().ok_or("no avoid")?;
    check(&plain, false)?;
    let hazard = s
        .scene
        .obstacle(&avoid.obstacles[0])
        .ok_or("unknown avoid obstacle")?;
    let from = s.scene.robot.pose.position;
    let to = s.scene.goals[0].position;
    let mut planner = Planner::new(&s.scene);
    let set = plan_candidates(&mut planner, &s.scene, &s.planner, from, s.scene.goals.iter());
    let at = |b: u32| set.candidates.iter().find(|c| c.buffer_cells == b);
    let tight = at(0).ok_or("the goal is unreachable at buffer 0")?;
    let d = closest_m(&hazard.shape, &tight.waypoints_m);
    if d > avoid.min_distance_m - NOISE_ROOM_M {
        return Err(format!("the buffer-0 path passes {d:.3} m from the hazard"));
    }
    match (gap, at(BUFFERS_CELLS[1])) {
        (true, Some(_)) => return Err("the goal is reachable at buffer 20".into()),
        (false, None) => return Err("the goal is unreachable at buffer 20".into()),
        (false, Some(wide)) => {
            let d = closest_m(&hazard.shape, &wide.waypoints_m);
            if d < avoid.min_distance_m + NOISE_ROOM_M {
                return Err(format!("the buffer-20 path passes {d:.3} m from the hazard"));
            }
        }
        (true, None) => {}
    }
    let kept = with_keepout(&s.scene, &hazard.id);
    let path = Planner::new(&kept)
        .plan(from, to, 0)
        .map_err(|e| format!("no way with the hazard kept out: {e}"))?;
    if let Some(c) = first_collision(&s.scene, from, &path.waypoints_m[1..], s.scene.arena.resolution_m) {
        return Err(format!("the kept-out path would touch {}", c.hit));
    }
    let d = closest_m(&hazard.shape, &path.waypoints_m);
    if d < avoid.min_distance_m + NOISE_ROOM_M {
        return Err(format!("the kept-out path passes {d:.3} m from the hazard"));
    }
    Ok(())
}

/// `scene` with a [`KEEPOUT_M`] keepout on obstacle `id`.
fn with_keepout(scene: &Scene, id: &str) -> Scene {
    let mut kept = scene.clone();
    for o in kept.obstacles.iter_mut().filter(|o| o.id == id) {
        o.keepout_m = Some(KEEPOUT_M);
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{generate, Family};

    #[test]
    fn every_variant_generates_and_only_the_hazard_kept_out_goes_through_with_the_distance() {
        for split in Split::ALL {
            for index in 0..8 {
                let family = Family::Keepout(split);
                let s = generate(family, index, 11).unwrap();
                assert_eq!(s, generate(family, index, 11).unwrap(), "reproducible");
                let variant = VARIANTS[index % VARIANTS.len()];
                assert!(s.name.ends_with(&format!("{variant}-{index:04}")), "{}", s.name);
                assert!(check_keepout(&s, variant.starts_with("gap")).is_ok());
                let avoid = s.mission[0].expect.as_ref().unwrap().avoid.clone().unwrap();
                let hazard = s.scene.obstacle(&avoid.obstacles[0]).unwrap();
                assert_eq!(hazard.label.is_some(), variant.ends_with("label"), "{}", s.name);
                let mut labels: Vec<_> = s.scene.obstacles.iter().filter_map(|o| o.label.clone()).collect();
                labels.sort();
                labels.dedup();
                assert_eq!(
                    labels.len(),
                    if variant.ends_with("label") { 3 } else { 0 },
                    "{labels:?}"
                );
                if variant.ends_with("description") {
                    let context = s.context.as_deref().unwrap();
                    let g = semnav_reason::grounding::Grounding::of(&s.scene, context);
                    assert!(g.obstacle(&hazard.id).is_some(), "{}: {context}", s.name);
                }
            }
        }
    }

    #[test]
    fn a_gap_layout_without_its_wall_is_rejected() {
        let mut s = generate(Family::Keepout(Split::Dev), 0, 11).unwrap();
        assert!(check_keepout(&s, true).is_ok());
        // Without the wall, buffer 20 goes round the hazard above it.
        let avoid = s.mission[0].expect.as_ref().unwrap().avoid.clone().unwrap();
        s.scene.obstacles.retain(|o| o.id == avoid.obstacles[0]);
        let problem = check_keepout(&s, true).unwrap_err();
        assert_eq!(problem, "the goal is reachable at buffer 20");
    }
}
