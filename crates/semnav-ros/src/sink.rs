//! The mission's events on the graph: what [`GraphView`] shows of them that the body does not publish
//! itself (the keepout layer, each stage's candidates, each decision as JSON) goes on the node's topics;
//! then every event goes on to the run's own sink (its log).

use semnav_core::scene::Scene;
use semnav_mission::{Event, EventSink};

use crate::node::RosNode;
use crate::view::{GraphView, Shown};

/// Publishes the keepout layer, candidates and decisions of a run on `scene`, then passes every event
/// to `inner`.
pub struct RosSink<'a> {
    node: &'a RosNode,
    view: GraphView<'a>,
    inner: &'a mut dyn EventSink,
}

impl<'a> RosSink<'a> {
    /// Publish `scene`'s run on `node`, log to `inner`.
    pub fn new(node: &'a RosNode, scene: &'a Scene, inner: &'a mut dyn EventSink) -> RosSink<'a> {
        RosSink {
            node,
            view: GraphView::new(scene),
            inner,
        }
    }
}

fn publish_failed(e: crate::node::RosError) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

impl EventSink for RosSink<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        for shown in self.view.shown(event)? {
            match shown {
                Shown::Keepout(mask) => self.node.publish_keepout(&mask).map_err(publish_failed)?,
                Shown::Candidates(paths) => {
                    self.node.publish_candidates(&paths).map_err(publish_failed)?;
                }
                Shown::Decision(json) => self.node.publish_decision(json).map_err(publish_failed)?,
                // The map is published when the node starts, the plan by the body, the pose by the robot.
                Shown::Map(_) | Shown::Plan(_) | Shown::Pose(_) => {}
            }
        }
        self.inner.event(event)
    }

    fn stop_requested(&mut self) -> bool {
        self.inner.stop_requested()
    }
}
