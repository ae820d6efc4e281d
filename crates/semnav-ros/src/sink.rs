//! The mission's events on the graph: each stage's candidates go out on the candidate topics and each
//! decision as JSON on the decision topic, then every event goes on to the run's own sink (its log).

use semnav_core::geometry::Point2;
use semnav_mission::{Event, EventSink};

use crate::node::RosNode;

/// Publishes candidates and decisions, then passes every event to `inner`.
pub struct RosSink<'a> {
    node: &'a RosNode,
    inner: &'a mut dyn EventSink,
}

impl<'a> RosSink<'a> {
    /// Publish on `node`, log to `inner`.
    pub fn new(node: &'a RosNode, inner: &'a mut dyn EventSink) -> RosSink<'a> {
        RosSink { node, inner }
    }
}

fn publish_failed(e: crate::node::RosError) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

impl EventSink for RosSink<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        match event {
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
