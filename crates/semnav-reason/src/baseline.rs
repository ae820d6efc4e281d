//! Reasoners that need no model, for comparison and for runs without one.
//!
//! - `shortest`: classical A*, the paper's baseline: the shortest candidate at the smallest buffer.
//! - `safest`: the candidate with the largest minimum clearance (ties: the shorter), at its own buffer.
//! - `random`: a seeded uniform choice of candidate, at its own buffer.
//!
//! The random baseline draws from [`semnav_core::rng`], so a seed gives the same choices in every build.

use semnav_core::candidates::{Candidate, CandidateSet};
use semnav_core::rng::{mix_str, splitmix64};

use crate::decision::Decision;

/// The `call` number of stage `stage` of the scenario called `scenario`, for [`Baseline::decide`]: the
/// random baseline's draws are then reproducible, and differ from one stage and one scenario of a suite
/// to the next.
pub fn call_of(scenario: &str, stage: usize) -> u64 {
    mix_str(stage as u64, scenario)
}

/// A model-free way to decide.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Baseline {
    /// Shortest candidate at the smallest allowed buffer.
    Shortest,
    /// Largest minimum clearance.
    Safest,
    /// Seeded uniform choice.
    Random {
        /// The seed.
        seed: u64,
    },
}

impl Baseline {
    /// The baseline named `shortest`, `safest` or `random` (seeded with `seed`).
    pub fn from_name(name: &str, seed: u64) -> Option<Self> {
        match name {
            "shortest" => Some(Baseline::Shortest),
            "safest" => Some(Baseline::Safest),
            "random" => Some(Baseline::Random { seed }),
            _ => None,
        }
    }

    /// Its name.
    pub fn name(&self) -> &'static str {
        match self {
            Baseline::Shortest => "shortest",
            Baseline::Safest => "safest",
            Baseline::Random { .. } => "random",
        }
    }

    /// The decision for `set`; `call` numbers the calls of one run, so that a random baseline makes a
    /// different (but reproducible) choice at each. `None` when there is no candidate.
    pub fn decide(&self, set: &CandidateSet, call: u64) -> Option<Decision> {
        let decision = |c: &Candidate, buffer_cells: u32, reason: String| {
            Decision::new(c.index, buffer_cells, Some(reason))
        };
        match *self {
            Baseline::Shortest => {
                let smallest = *set.settings.buffers_cells.first()?;
                let c = set
                    .candidates
                    .iter()
                    .filter(|c| c.buffer_cells == smallest)
                    .min_by(|a, b| a.metrics.length_m.total_cmp(&b.metrics.length_m))?;
                Some(decision(c, smallest, "shortest path".into()))
            }
            Baseline::Safest => {
                let clearance = |c: &Candidate| c.metrics.min_clearance_m.unwrap_or(f64::INFINITY);
                let c = set.candidates.iter().max_by(|a, b| {
                    clearance(a)
                        .total_cmp(&clearance(b))
                        .then(b.metrics.length_m.total_cmp(&a.metrics.length_m))
                })?;
                Some(decision(c, c.buffer_cells, "largest minimum clearance".into()))
            }
            Baseline::Random { seed } => {
                if set.candidates.is_empty() {
                    return None;
                }
                let pick =
                    splitmix64(seed ^ call.wrapping_mul(0x9E37_79B9_7F4A_7C15)) % set.candidates.len() as u64;
                let c = &set.candidates[pick as usize];
                Some(decision(
                    c,
                    c.buffer_cells,
                    format!("random choice (seed {seed})"),
                ))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{parse, ParseOptions};

    /// Goal A close by through a narrow gap, goal B farther in the open.
    const SCENE: &str = "\
version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.15, 0.5, 0.0], footprint: {circle: {radius_m: 0.05}}}
obstacles:
  - {id: top, rect: {center: [0.5, 0.71], size: [0.2, 0.2]}}
  - {id: bottom, rect: {center: [0.5, 0.29], size: [0.2, 0.2]}}
goals:
  - {id: A, position: [0.85, 0.5]}
  - {id: B, position: [0.85, 0.92]}
planner: {buffers_cells: [0, 5]}
";

    fn set() -> CandidateSet {
        let s = parse(SCENE, "t.yaml", "t", &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        plan_from_start(&mut planner, &s)
    }

    #[test]
    fn shortest_and_safest() {
        let set = set();
        let shortest = Baseline::Shortest.decide(&set, 0).unwrap();
        let chosen = &set.candidates[shortest.candidate];
        assert_eq!((chosen.goal_id.as_str(), shortest.buffer_cells), ("A", 0));
        assert!(set
            .candidates
            .iter()
            .filter(|c| c.buffer_cells == 0)
            .all(|c| c.metrics.length_m >= chosen.metrics.length_m));
        let safest = Baseline::Safest.decide(&set, 0).unwrap();
        let best = set.candidates[safest.candidate].metrics.min_clearance_m.unwrap();
        assert!(set
            .candidates
            .iter()
            .all(|c| c.metrics.min_clearance_m.unwrap() <= best));
        assert_eq!(safest.buffer_cells, set.candidates[safest.candidate].buffer_cells);
    }

    #[test]
    fn random_is_reproducible_and_varies() {
        let set = set();
        let r = Baseline::Random { seed: 7 };
        let picks: Vec<usize> = (0..20)
            .map(|call| r.decide(&set, call).unwrap().candidate)
            .collect();
        let again: Vec<usize> = (0..20)
            .map(|call| r.decide(&set, call).unwrap().candidate)
            .collect();
        assert_eq!(picks, again);
        assert!(picks.iter().any(|&p| p != picks[0]), "{picks:?}");
        assert!(picks.iter().all(|&p| p < set.candidates.len()));
    }

    #[test]
    fn names() {
        for name in ["shortest", "safest", "random"] {
            assert_eq!(Baseline::from_name(name, 1).unwrap().name(), name);
        }
        assert_eq!(Baseline::from_name("gpt", 1), None);
    }
}
