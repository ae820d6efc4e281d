//! The ROS side's parameters: domain, node name, frame, topic names, timeouts. ros2-client has no
//! parameter files or `--ros-args`, so they come from the project's config file (YAML, the `ros:` section;
//! every key optional) and the environment (`ROS_DOMAIN_ID`, as every ROS2 tool reads it).

use std::path::Path;

use serde::Deserialize;

/// The largest domain id ROS2 allows on Linux.
pub const MAX_DOMAIN_ID: u16 = 232;

/// Topic names.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Topics {
    /// The occupancy grid (`nav_msgs/OccupancyGrid`, latched).
    pub map: String,
    /// The keepout layer (`nav_msgs/OccupancyGrid`, latched): 100 where the robot's footprint must
    /// not go for an obstacle's own keepout, 0 elsewhere, as a Nav2 keepout filter mask.
    pub keepout: String,
    /// The path to execute (`nav_msgs/Path`, latched; an empty path means stop).
    pub plan: String,
    /// Prefix of the candidates' topics: candidate k is `<prefix>/c<k>` (`nav_msgs/Path`, latched).
    pub candidates: String,
    /// Each decision as JSON (`std_msgs/String`, latched).
    pub decision: String,
    /// The robot's pose, from perception or localisation (`geometry_msgs/PoseStamped`).
    pub pose: String,
    /// The goals as JSON (`std_msgs/String`, latched): `[{"id": "A", "x_m": 0.8, "y_m": 0.2, "label":
    /// "charging dock"}]`.
    pub goals: String,
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            map: "/map".into(),
            keepout: "/keepout".into(),
            plan: "/plan".into(),
            candidates: "/candidates".into(),
            decision: "/decision".into(),
            pose: "/pose".into(),
            goals: "/goals".into(),
        }
    }
}

/// The ROS side's parameters.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RosConfig {
    /// DDS domain; `None` takes `ROS_DOMAIN_ID`, else 0.
    pub domain_id: Option<u16>,
    /// Node namespace.
    pub namespace: String,
    /// Node name.
    pub node_name: String,
    /// The frame of the map, paths and poses.
    pub frame_id: String,
    /// Topic names.
    pub topics: Topics,
    /// Candidate topics published (candidates beyond are not), at most.
    pub max_candidate_topics: usize,
    /// Poses older than this stop the robot, seconds.
    pub pose_timeout_s: f64,
    /// How long to wait for the first pose before a mission starts, seconds.
    pub first_pose_wait_s: f64,
    /// How long a path may take at most, seconds (paths also get three times their walk at
    /// `walk_speed_mps`).
    pub execute_timeout_s: f64,
    /// The robot's expected walking speed, m/s, for the path timeout.
    pub walk_speed_mps: f64,
}

impl Default for RosConfig {
    fn default() -> Self {
        RosConfig {
            domain_id: None,
            namespace: "/".into(),
            node_name: "semnav".into(),
            frame_id: "map".into(),
            topics: Topics::default(),
            max_candidate_topics: 16,
            pose_timeout_s: 1.0,
            first_pose_wait_s: 10.0,
            execute_timeout_s: 60.0,
            walk_speed_mps: 0.07,
        }
    }
}

/// A config file or environment setting that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("reading {path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// The file is not a valid config.
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: String,
        /// What is wrong, and where.
        message: String,
    },
    /// A value is out of range.
    #[error("{what}: {message}")]
    Invalid {
        /// Which setting (`ros.domain_id`, `ROS_DOMAIN_ID`, ...).
        what: String,
        /// What is wrong.
        message: String,
    },
}

/// The project's config file: only the `ros:` section is read here; other sections belong to others.
#[derive(Deserialize, Default)]
struct ConfigFile {
    #[serde(default)]
    ros: RosConfig,
}

impl RosConfig {
    /// The `ros:` section of the YAML config at `path` (absent keys take their defaults), checked.
    pub fn load(path: &Path) -> Result<RosConfig, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: path.display().to_string(),
            source,
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The `ros:` section of config text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<RosConfig, ConfigError> {
        let file: ConfigFile = serde_norway::from_str(text).map_err(|e| ConfigError::Parse {
            path: origin.to_string(),
            message: e.to_string(),
        })?;
        file.ros.check()?;
        Ok(file.ros)
    }

    /// Every value in range.
    pub fn check(&self) -> Result<(), ConfigError> {
        let invalid = |what: &str, message: String| {
            Err(ConfigError::Invalid {
                what: format!("ros.{what}"),
                message,
            })
        };
        if let Some(id) = self.domain_id.filter(|&id| id > MAX_DOMAIN_ID) {
            return invalid("domain_id", format!("{id} is above {MAX_DOMAIN_ID}"));
        }
        for (what, seconds) in [
            ("pose_timeout_s", self.pose_timeout_s),
            ("first_pose_wait_s", self.first_pose_wait_s),
            ("execute_timeout_s", self.execute_timeout_s),
            ("walk_speed_mps", self.walk_speed_mps),
        ] {
            if !(seconds.is_finite() && seconds > 0.0) {
                return invalid(what, format!("must be a positive number, not {seconds}"));
            }
        }
        Ok(())
    }

    /// The domain to join: the config's, else `ROS_DOMAIN_ID` (`env` is its value), else 0.
    pub fn domain(&self, env: Option<&str>) -> Result<u16, ConfigError> {
        if let Some(id) = self.domain_id {
            return Ok(id);
        }
        match env.map(str::trim).filter(|s| !s.is_empty()) {
            None => Ok(0),
            Some(text) => match text.parse::<u16>() {
                Ok(id) if id <= MAX_DOMAIN_ID => Ok(id),
                _ => Err(ConfigError::Invalid {
                    what: "ROS_DOMAIN_ID".into(),
                    message: format!("{text:?} is not a domain id (0 to {MAX_DOMAIN_ID})"),
                }),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absent_keys_take_their_defaults_and_other_sections_are_left_alone() -> Result<(), ConfigError> {
        let config = RosConfig::parse(
            "eval: {jobs: 2}\nros:\n  frame_id: arena\n  topics: {pose: /bittle/pose}\n",
            "semnav.yaml",
        )?;
        assert_eq!(config.frame_id, "arena");
        assert_eq!(config.topics.pose, "/bittle/pose");
        assert_eq!(config.topics.map, "/map");
        assert_eq!(config.node_name, "semnav");
        Ok(())
    }

    #[test]
    fn unknown_keys_and_bad_values_are_named() {
        let unknown = RosConfig::parse("ros:\n  frame: arena\n", "semnav.yaml");
        let text = unknown
            .map(|_| ())
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(text.contains("semnav.yaml") && text.contains("frame"), "{text}");

        let slow = RosConfig::parse("ros:\n  pose_timeout_s: 0\n", "semnav.yaml");
        let text = slow.map(|_| ()).err().map(|e| e.to_string()).unwrap_or_default();
        assert!(text.contains("ros.pose_timeout_s"), "{text}");

        let domain = RosConfig::parse("ros:\n  domain_id: 300\n", "semnav.yaml");
        let text = domain
            .map(|_| ())
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(text.contains("ros.domain_id") && text.contains("300"), "{text}");
    }

    #[test]
    fn the_domain_comes_from_the_config_then_the_environment_then_zero() -> Result<(), ConfigError> {
        let config = RosConfig::default();
        assert_eq!(config.domain(None)?, 0);
        assert_eq!(config.domain(Some("7"))?, 7);
        assert!(config.domain(Some("seven")).is_err());
        assert!(config.domain(Some("233")).is_err());
        let pinned = RosConfig {
            domain_id: Some(3),
            ..RosConfig::default()
        };
        assert_eq!(pinned.domain(Some("7"))?, 3);
        Ok(())
    }
}
