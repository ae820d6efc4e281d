//! What the graph shows of a run: the mission's events turned into what goes on the graph's topics (the
//! map, the keepout layer, the candidates, the plan, each decision, the robot's pose), each at the robot
//! time it belongs to. The ROS node publishes the part the body does not; a recording and the live view
//! send it all.

use semnav_core::geometry::Point2;
use semnav_core::grid::{CellState, OccupancyGrid};
use semnav_core::planner::keepout_mask;
use semnav_core::raster::rasterize;
use semnav_core::scene::{Pose2, Scene};
use semnav_mission::{kept_out_scene, Event, TrackPoint};

/// One thing for a topic.
#[derive(Debug, Clone, PartialEq)]
pub enum Shown<'e> {
    /// The occupancy grid, at the run's start.
    Map(OccupancyGrid),
    /// The keepout layer ([`keepout_mask`]): the scene's, or a decision's with its keepouts.
    Keepout(OccupancyGrid),
    /// A stage's candidates' paths, in candidate order.
    Candidates(Vec<&'e [Point2]>),
    /// The path the body starts walking.
    Plan(&'e [Point2]),
    /// A decision event as JSON (the run log's line).
    Decision(String),
    /// Where the robot is.
    Pose(Pose2),
}

/// Turns a run's events into [`Shown`] things, keeping the robot time.
#[derive(Debug)]
pub struct GraphView<'s> {
    scene: &'s Scene,
    /// Whether the keepout layer shown last is a decision's (the next stage starts from the scene's
    /// own again).
    decision_layer: bool,
    now_s: f64,
    /// The time of the pose shown last: a sample no later than it is not shown again.
    pose_s: Option<f64>,
}

impl<'s> GraphView<'s> {
    /// The view of a run on `scene`.
    pub fn new(scene: &'s Scene) -> GraphView<'s> {
        GraphView {
            scene,
            decision_layer: false,
            now_s: 0.0,
            pose_s: None,
        }
    }

    /// The robot time of the latest event that had one (0 before), seconds.
    pub fn now_s(&self) -> f64 {
        self.now_s
    }

    /// What `event` shows; [`GraphView::now_s`] is its time afterwards. Fails only if the decision
    /// cannot be written as JSON.
    pub fn shown<'e>(&mut self, event: &Event<'e>) -> Result<Vec<Shown<'e>>, serde_json::Error> {
        Ok(match event {
            Event::RunStart { .. } => {
                let map = rasterize(self.scene);
                let keepout = self.scene_keepout(&map);
                vec![Shown::Map(map), Shown::Keepout(keepout)]
            }
            Event::StageStart { pose, .. } => {
                self.now_s = pose.t_s;
                let mut shown: Vec<Shown<'e>> = self.pose(pose).into_iter().collect();
                if std::mem::take(&mut self.decision_layer) {
                    shown.push(Shown::Keepout(keepout_mask(self.scene)));
                }
                shown
            }
            Event::Replan {
                keepouts,
                planned: true,
                ..
            } if !keepouts.is_empty() => {
                self.decision_layer = true;
                vec![Shown::Keepout(keepout_mask(&kept_out_scene(
                    self.scene, keepouts,
                )))]
            }
            Event::Candidates { set, .. } => vec![Shown::Candidates(
                set.candidates.iter().map(|c| c.waypoints_m.as_slice()).collect(),
            )],
            Event::Decision { .. } => vec![Shown::Decision(serde_json::to_string(event)?)],
            Event::Execute { t_s, path_m, .. } => {
                self.now_s = *t_s;
                vec![Shown::Plan(path_m)]
            }
            Event::Pose { pose, .. } => {
                self.now_s = pose.t_s;
                self.pose(pose).into_iter().collect()
            }
            Event::Collision { t_s, .. } | Event::StageEnd { t_s, .. } => {
                self.now_s = *t_s;
                Vec::new()
            }
            _ => Vec::new(),
        })
    }
}

impl GraphView<'_> {
    /// The scene's keepout layer, [`keepout_mask`]: with no obstacle that has a keepout, a free grid
    /// like `map` (the scene's occupancy grid) without rasterising the scene again.
    fn scene_keepout(&self, map: &OccupancyGrid) -> OccupancyGrid {
        if self.scene.obstacles.iter().any(|o| o.keepout_m.is_some()) {
            return keepout_mask(self.scene);
        }
        OccupancyGrid::new(
            map.width(),
            map.height(),
            map.resolution_m(),
            map.origin_m(),
            CellState::Free,
        )
    }

    /// The pose of `p`, unless one as late was shown already.
    fn pose<'e>(&mut self, p: &TrackPoint) -> Option<Shown<'e>> {
        if self.pose_s.is_some_and(|s| p.t_s <= s) {
            return None;
        }
        self.pose_s = Some(p.t_s);
        Some(Shown::Pose(Pose2 {
            position: p.position(),
            heading_rad: p.heading_rad,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scene_keepout_layer_is_the_keepout_mask_with_a_keepout_or_without() {
        let mut scene = crate::two_stage_scene();
        for keepout_m in [None, Some(0.1)] {
            scene.obstacles[0].keepout_m = keepout_m;
            let view = GraphView::new(&scene);
            assert_eq!(
                view.scene_keepout(&rasterize(&scene)),
                keepout_mask(&scene),
                "{keepout_m:?}"
            );
        }
    }
}
