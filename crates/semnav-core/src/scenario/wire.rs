//! The scenario file's YAML shape, field for field as `SCENARIO.md` writes it, and its conversion to and
//! from the validated model. Unknown keys are rejected here by serde.

use serde::{Deserialize, Serialize};

use crate::geometry::{Point2, Shape};
use crate::scene::{
    Arena, Avoid, Expect, Footprint, Goal, Obstacle, PlannerConfig, Pose2, Robot, Scenario, Scene, Stage,
};

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ScenarioFile {
    pub version: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub arena: ArenaFile,
    pub robot: RobotFile,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<ObstacleFile>,
    #[serde(default)]
    pub goals: Vec<GoalFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub context: Option<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub mission: Vec<StageFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<PlannerFile>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ArenaFile {
    pub size_m: [f64; 2],
    pub resolution_m: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RobotFile {
    pub pose: [f64; 3],
    #[serde(with = "serde_norway::with::singleton_map")]
    pub footprint: FootprintFile,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub(crate) enum FootprintFile {
    Circle { radius_m: f64 },
    Rect { length_m: f64, width_m: f64 },
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ObstacleFile {
    pub id: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rect: Option<RectFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circle: Option<CircleFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon: Option<Vec<[f64; 2]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub keepout_m: Option<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RectFile {
    pub center: [f64; 2],
    pub size: [f64; 2],
    #[serde(default)]
    pub angle_rad: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CircleFile {
    pub center: [f64; 2],
    pub radius_m: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct GoalFile {
    pub id: String,
    pub position: [f64; 2],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct StageFile {
    pub instruction: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expect: Option<ExpectFile>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ExpectFile {
    pub goal: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buffer_cells: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub avoid: Option<AvoidFile>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct AvoidFile {
    pub obstacles: Vec<String>,
    pub min_distance_m: f64,
}

#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PlannerFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buffers_cells: Option<Vec<u32>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_tolerance_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub near_path_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub near_goal_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turn_threshold_deg: Option<f64>,
}

impl ObstacleFile {
    /// The shape kinds given, in file order of the keys' names.
    pub fn shape_kinds(&self) -> Vec<&'static str> {
        let mut kinds = Vec::new();
        if self.rect.is_some() {
            kinds.push("rect");
        }
        if self.circle.is_some() {
            kinds.push("circle");
        }
        if self.polygon.is_some() {
            kinds.push("polygon");
        }
        kinds
    }

    /// The shape; `None` unless exactly one kind is given (validation reports that case).
    pub fn shape(&self) -> Option<Shape> {
        match (&self.rect, &self.circle, &self.polygon) {
            (Some(r), None, None) => Some(Shape::Rect {
                center: r.center.into(),
                size: r.size,
                angle_rad: r.angle_rad,
            }),
            (None, Some(c), None) => Some(Shape::Circle {
                center: c.center.into(),
                radius_m: c.radius_m,
            }),
            (None, None, Some(p)) => Some(Shape::Polygon(p.iter().map(|&v| v.into()).collect())),
            _ => None,
        }
    }
}

impl PlannerFile {
    pub fn resolve(&self) -> PlannerConfig {
        let d = PlannerConfig::default();
        let mut buffers = self.buffers_cells.clone().unwrap_or(d.buffers_cells);
        buffers.sort_unstable();
        PlannerConfig {
            buffers_cells: buffers,
            goal_tolerance_m: self.goal_tolerance_m.unwrap_or(d.goal_tolerance_m),
            near_path_m: self.near_path_m.unwrap_or(d.near_path_m),
            near_goal_m: self.near_goal_m.unwrap_or(d.near_goal_m),
            turn_threshold_deg: self.turn_threshold_deg.unwrap_or(d.turn_threshold_deg),
        }
    }
}

impl ScenarioFile {
    /// The model of an already validated file.
    pub fn into_model(self, default_name: &str) -> Scenario {
        let planner = self.planner.unwrap_or_default().resolve();
        let obstacles = self
            .obstacles
            .into_iter()
            .filter_map(|o| {
                Some(Obstacle {
                    shape: o.shape()?,
                    id: o.id,
                    label: o.label,
                    keepout_m: o.keepout_m,
                })
            })
            .collect();
        let goals = self
            .goals
            .into_iter()
            .map(|g| Goal {
                id: g.id,
                position: g.position.into(),
                label: g.label,
            })
            .collect();
        let footprint = match self.robot.footprint {
            FootprintFile::Circle { radius_m } => Footprint::Circle { radius_m },
            FootprintFile::Rect { length_m, width_m } => Footprint::Rect { length_m, width_m },
        };
        let [x, y, heading_rad] = self.robot.pose;
        Scenario {
            name: self.name.unwrap_or_else(|| default_name.to_string()),
            scene: Scene {
                arena: Arena {
                    size_m: self.arena.size_m,
                    resolution_m: self.arena.resolution_m,
                },
                robot: Robot {
                    pose: Pose2 {
                        position: Point2::new(x, y),
                        heading_rad,
                    },
                    footprint,
                },
                obstacles,
                goals,
            },
            context: self.context,
            mission: self
                .mission
                .into_iter()
                .map(|s| Stage {
                    instruction: s.instruction,
                    expect: s.expect.map(|e| Expect {
                        goal: e.goal,
                        buffer_cells: e.buffer_cells,
                        avoid: e.avoid.map(|a| Avoid {
                            obstacles: a.obstacles,
                            min_distance_m: a.min_distance_m,
                        }),
                    }),
                })
                .collect(),
            planner,
        }
    }

    /// The file form of a model, every planner setting written out.
    pub fn from_model(s: &Scenario) -> ScenarioFile {
        let scene = &s.scene;
        let p = &s.planner;
        ScenarioFile {
            version: 1,
            name: Some(s.name.clone()),
            arena: ArenaFile {
                size_m: scene.arena.size_m,
                resolution_m: scene.arena.resolution_m,
            },
            robot: RobotFile {
                pose: [
                    scene.robot.pose.position.x,
                    scene.robot.pose.position.y,
                    scene.robot.pose.heading_rad,
                ],
                footprint: match scene.robot.footprint {
                    Footprint::Circle { radius_m } => FootprintFile::Circle { radius_m },
                    Footprint::Rect { length_m, width_m } => FootprintFile::Rect { length_m, width_m },
                },
            },
            obstacles: scene.obstacles.iter().map(obstacle_file).collect(),
            goals: scene
                .goals
                .iter()
                .map(|g| GoalFile {
                    id: g.id.clone(),
                    position: g.position.into(),
                    label: g.label.clone(),
                })
                .collect(),
            context: s.context.clone(),
            mission: s
                .mission
                .iter()
                .map(|st| StageFile {
                    instruction: st.instruction.clone(),
                    expect: st.expect.as_ref().map(|e| ExpectFile {
                        goal: e.goal.clone(),
                        buffer_cells: e.buffer_cells,
                        avoid: e.avoid.as_ref().map(|a| AvoidFile {
                            obstacles: a.obstacles.clone(),
                            min_distance_m: a.min_distance_m,
                        }),
                    }),
                })
                .collect(),
            planner: Some(PlannerFile {
                buffers_cells: Some(p.buffers_cells.clone()),
                goal_tolerance_m: Some(p.goal_tolerance_m),
                near_path_m: Some(p.near_path_m),
                near_goal_m: Some(p.near_goal_m),
                turn_threshold_deg: Some(p.turn_threshold_deg),
            }),
        }
    }
}

fn obstacle_file(o: &Obstacle) -> ObstacleFile {
    let mut f = ObstacleFile {
        id: o.id.clone(),
        rect: None,
        circle: None,
        polygon: None,
        label: o.label.clone(),
        keepout_m: o.keepout_m,
    };
    match &o.shape {
        Shape::Rect {
            center,
            size,
            angle_rad,
        } => {
            f.rect = Some(RectFile {
                center: (*center).into(),
                size: *size,
                angle_rad: *angle_rad,
            })
        }
        Shape::Circle { center, radius_m } => {
            f.circle = Some(CircleFile {
                center: (*center).into(),
                radius_m: *radius_m,
            })
        }
        Shape::Polygon(v) => f.polygon = Some(v.iter().map(|&p| p.into()).collect()),
    }
    f
}
