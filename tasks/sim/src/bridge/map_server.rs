//! The map server of the topic-service approach: it latches the map a task lets its
//! software know on `/map` (reliable, transient local, keep last 1, as ROS's map_server
//! latches its occupancy grid), so a node that subscribes at any time receives it; and the
//! launch parameters that carry the exported model parameters and the seed to the nodes
//! (what a ROS launch file would set).
//!
//! `/map` is a `sim_msgs/msg/KnownMap`: the world's extent and wall thickness, the walls as
//! segments, the named areas as rectangles, the named passages as segments and the
//! revealed objects as named points, all in the `map` frame.

use std::time::Duration;

use nalgebra::Point2;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use topic_service::msg::geometry_msgs::Point;
use topic_service::msg::std_msgs::Header;
use topic_service::{Executor, Message, Node, NodeOptions, ParameterValue, Publisher, Qos};

use super::convert;
use crate::params::ModelParams;
use crate::world::{Area, KnownMap, Passage, Wall, WorldObject};

/// The map server node's name.
pub const NODE_NAME: &str = "map_server";
/// The topic of the latched map.
pub const MAP_TOPIC: &str = "/map";
/// The launch parameter holding the episode's seed (an integer).
pub const SEED_PARAMETER: &str = "seed";

/// `sim_msgs/msg/NamedSegment`: a wall (empty name) or a passage.
///
/// As `.msg`: `string name`, `geometry_msgs/Point a`, `geometry_msgs/Point b`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NamedSegment {
    /// The passage's name, empty for a wall.
    pub name: String,
    /// One end.
    pub a: Point,
    /// The other end.
    pub b: Point,
}

/// `sim_msgs/msg/NamedArea`: an axis-aligned named area.
///
/// As `.msg`: `string name`, `string kind`, `geometry_msgs/Point min`,
/// `geometry_msgs/Point max`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NamedArea {
    /// Unique name.
    pub name: String,
    /// Kind, for example `room`.
    pub kind: String,
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
}

/// `sim_msgs/msg/NamedObject`: a revealed static object.
///
/// As `.msg`: `string name`, `string kind`, `geometry_msgs/Point position`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NamedObject {
    /// Unique name.
    pub name: String,
    /// Kind, for example `target`.
    pub kind: String,
    /// Position.
    pub position: Point,
}

/// `sim_msgs/msg/KnownMap`: the map as the task lets its software know it.
///
/// As `.msg`: `std_msgs/Header header`, `float64 width`, `float64 height`,
/// `float64 wall_thickness`, `NamedSegment[] walls`, `NamedArea[] areas`,
/// `NamedSegment[] passages`, `NamedObject[] objects`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct KnownMapMsg {
    /// Time and frame (`map`).
    pub header: Header,
    /// Extent along x, metres.
    pub width: f64,
    /// Extent along y, metres.
    pub height: f64,
    /// Wall thickness, metres.
    pub wall_thickness: f64,
    /// The walls.
    pub walls: Vec<NamedSegment>,
    /// The named areas.
    pub areas: Vec<NamedArea>,
    /// The named passages.
    pub passages: Vec<NamedSegment>,
    /// The revealed objects.
    pub objects: Vec<NamedObject>,
}

impl Message for NamedSegment {
    const TYPE_NAME: &'static str = "sim_msgs/msg/NamedSegment";
}
impl Message for NamedArea {
    const TYPE_NAME: &'static str = "sim_msgs/msg/NamedArea";
}
impl Message for NamedObject {
    const TYPE_NAME: &'static str = "sim_msgs/msg/NamedObject";
}
impl Message for KnownMapMsg {
    const TYPE_NAME: &'static str = "sim_msgs/msg/KnownMap";
}

fn point(p: &Point2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

fn planar(p: &Point) -> Point2<f64> {
    Point2::new(p.x, p.y)
}

impl KnownMapMsg {
    /// The message of `map`.
    pub fn from_map(map: &KnownMap) -> Self {
        KnownMapMsg {
            header: Header {
                stamp: convert::stamp(0.0),
                frame_id: convert::MAP_FRAME.to_owned(),
            },
            width: map.width,
            height: map.height,
            wall_thickness: map.wall_thickness,
            walls: map
                .walls
                .iter()
                .map(|w| NamedSegment {
                    name: String::new(),
                    a: point(&w.a),
                    b: point(&w.b),
                })
                .collect(),
            areas: map
                .areas
                .iter()
                .map(|a| NamedArea {
                    name: a.name.clone(),
                    kind: a.kind.clone(),
                    min: point(&a.min),
                    max: point(&a.max),
                })
                .collect(),
            passages: map
                .passages
                .iter()
                .map(|p| NamedSegment {
                    name: p.name.clone(),
                    a: point(&p.a),
                    b: point(&p.b),
                })
                .collect(),
            objects: map
                .objects
                .iter()
                .map(|o| NamedObject {
                    name: o.name.clone(),
                    kind: o.kind.clone(),
                    position: point(&o.position),
                })
                .collect(),
        }
    }

    /// The map the message carries.
    pub fn to_map(&self) -> KnownMap {
        KnownMap {
            width: self.width,
            height: self.height,
            wall_thickness: self.wall_thickness,
            walls: self
                .walls
                .iter()
                .map(|w| Wall {
                    a: planar(&w.a),
                    b: planar(&w.b),
                })
                .collect(),
            areas: self
                .areas
                .iter()
                .map(|a| Area {
                    name: a.name.clone(),
                    kind: a.kind.clone(),
                    min: planar(&a.min),
                    max: planar(&a.max),
                })
                .collect(),
            passages: self
                .passages
                .iter()
                .map(|p| Passage {
                    name: p.name.clone(),
                    a: planar(&p.a),
                    b: planar(&p.b),
                })
                .collect(),
            objects: self
                .objects
                .iter()
                .map(|o| WorldObject {
                    name: o.name.clone(),
                    kind: o.kind.clone(),
                    position: planar(&o.position),
                })
                .collect(),
        }
    }
}

/// The map server: a node that latched the map once on `/map`.
pub struct MapServer {
    node: Node,
    map: Publisher<KnownMapMsg>,
}

impl std::fmt::Debug for MapServer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MapServer")
            .field("node", &self.node.fully_qualified_name())
            .finish_non_exhaustive()
    }
}

impl MapServer {
    /// Creates the node in `executor` and latches `map` on `/map`.
    pub fn new(executor: &Executor, map: &KnownMap) -> Result<MapServer, topic_service::Error> {
        let node =
            executor.create_node_with_options(NODE_NAME, NodeOptions::new().use_sim_time(false))?;
        let publisher = node.create_publisher(MAP_TOPIC, Qos::latched())?;
        publisher.publish(&KnownMapMsg::from_map(map))?;
        Ok(MapServer {
            node,
            map: publisher,
        })
    }

    /// Over DDS, waits until `subscribers` subscriptions have matched `/map` (in-process:
    /// checks at once).
    pub fn wait_for_subscribers(
        &self,
        subscribers: usize,
        timeout: Duration,
    ) -> Result<(), topic_service::Error> {
        self.map.wait_for_subscriptions(subscribers, timeout)
    }
}

/// The launch parameters of a task's nodes: every model parameter under its dotted JSON
/// path (`robot.radius`, `laser.beams`, ...: numbers as doubles, counts as integers, labels
/// as strings) and the seed as [`SEED_PARAMETER`].
pub fn launch_parameters(params: &ModelParams, seed: u64) -> Vec<(String, ParameterValue)> {
    fn flatten(prefix: &str, value: &Value, out: &mut Vec<(String, ParameterValue)>) {
        let name = |key: &str| {
            if prefix.is_empty() {
                key.to_owned()
            } else {
                format!("{prefix}.{key}")
            }
        };
        match value {
            Value::Object(fields) => {
                for (key, v) in fields {
                    flatten(&name(key), v, out);
                }
            }
            Value::Number(n) => out.push((
                prefix.to_owned(),
                match n.as_i64() {
                    Some(i) if !n.is_f64() => ParameterValue::Integer(i),
                    _ => ParameterValue::Double(n.as_f64().unwrap_or(f64::NAN)),
                },
            )),
            Value::String(s) => out.push((prefix.to_owned(), ParameterValue::String(s.clone()))),
            Value::Bool(b) => out.push((prefix.to_owned(), ParameterValue::Bool(*b))),
            Value::Array(_) | Value::Null => {}
        }
    }
    let mut out = Vec::new();
    if let Ok(value) = serde_json::to_value(params) {
        flatten("", &value, &mut out);
    }
    out.push((
        SEED_PARAMETER.to_owned(),
        ParameterValue::Integer(seed as i64),
    ));
    out
}

#[cfg(test)]
mod tests {
    use topic_service::Transport;

    use super::*;
    use crate::world::World;

    #[test]
    fn a_late_subscriber_receives_the_latched_map_and_the_message_round_trips() {
        let world = World::builtin("t1").unwrap();
        let map = world.known_map(|o| o.kind == "target");
        let executor = Executor::new(Transport::InProcess);
        let _server = MapServer::new(&executor, &map).unwrap();
        let node = executor.create_node("late").unwrap();
        let got = std::rc::Rc::new(std::cell::RefCell::new(None));
        let sink = got.clone();
        let _sub = node
            .create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
                *sink.borrow_mut() = Some(m.to_map())
            })
            .unwrap();
        executor.spin_some(usize::MAX).unwrap();
        assert_eq!(got.borrow().as_ref(), Some(&map));
        let bytes = topic_service::cdr::encode(&KnownMapMsg::from_map(&map)).unwrap();
        let back: KnownMapMsg = topic_service::cdr::decode(&bytes).unwrap();
        assert_eq!(back.to_map(), map);
    }

    #[test]
    fn launch_parameters_carry_every_model_parameter_and_the_seed() {
        let params = ModelParams::default();
        let launch = launch_parameters(&params, 42);
        let get = |name: &str| {
            launch
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.clone())
        };
        assert_eq!(
            get("robot.radius"),
            Some(ParameterValue::Double(params.robot.radius))
        );
        assert_eq!(
            get("laser.beams"),
            Some(ParameterValue::Integer(params.laser.beams as i64))
        );
        assert_eq!(get("seed"), Some(ParameterValue::Integer(42)));
    }
}
