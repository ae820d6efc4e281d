//! The mission's events on the graph: the keepout layer at the start and whenever a decision gives
//! obstacles a keepout of their own, each stage's candidates on the candidate topics and each decision
//! as JSON on the decision topic; then every event goes on to the run's own sink (its log).

use semnav_core::geometry::Point2;
use semnav_core::planner::keepout_mask;
use semnav_core::scene::Scene;
use semnav_mission::{kept_out_scene, Event, EventSink};

use crate::node::RosNode;

/// Publishes the keepout layer, candidates and decisions of a run on `scene`, then passes every event
/// to `inner`.
pub struct RosSink<'a> {
    node: &'a RosNode,
    scene: &'a Scene,
    inner: &'a mut dyn EventSink,
    /// Whether the keepout layer published last is a decision's (the next stage starts from the
    /// scene's own again).
    decision_layer: bool,
}

impl<'a> RosSink<'a> {
    /// Publish `scene`'s run on `node`, log to `inner`.
    pub fn new(node: &'a RosNode, scene: &'a Scene, inner: &'a mut dyn EventSink) -> RosSink<'a> {
        RosSink {
            node,
            scene,
            inner,
            decision_layer: false,
        }
    }
}

fn publish_failed(e: crate::node::RosError) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

impl EventSink for RosSink<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        match event {
            Event::RunStart { .. } => {
                let mask = keepout_mask(self.scene);
                self.node.publish_keepout(&mask).map_err(publish_failed)?;
            }
            Event::StageStart { .. } if self.decision_layer => {
                let mask = keepout_mask(self.scene);
                self.node.publish_keepout(&mask).map_err(publish_failed)?;
                self.decision_layer = false;
            }
            Event::Replan {
                keepouts,
                planned: true,
                ..
            } if !keepouts.is_empty() => {
                let mask = keepout_mask(&kept_out_scene(self.scene, keepouts));
                self.node.publish_keepout(&mask).map_err(publish_failed)?;
                self.decision_layer = true;
            }
            Event::Candidates { set, .. } => {
                let paths: Vec<&[Point2]> = set.candidates.iter().map(|c| c.waypoints_m.as_slice()).collect();
                self.node.publish_candidates(&paths).map_err(publish_failed)?;
            }
            Event::Decision { .. } => {
                let json = serde_json::to_string(event).map_err(std::io::Error::other)?;
                self.node.publish_decision(json).map_err(publish_failed)?;
            }
            _ => {}
        }
        self.inner.event(event)
    }

    fn stop_requested(&mut self) -> bool {
        self.inner.stop_requested()
    }
}
