//! Worlds as data: walls, rooms and other named areas, passages, objects, moving obstacles
//! and the evasive target, loaded from TOML files (`worlds/t1.toml` .. `t4.toml` are built
//! in). Errors name the file, line and column.

use std::ops::Range;
use std::path::Path;

use nalgebra::Point2;
use serde::Deserialize;
use toml::Spanned;

use crate::error::SimError;
use crate::types::Pose2;

/// A straight wall from `a` to `b` (its thickness is the world's `wall_thickness`).
#[derive(Debug, Clone, PartialEq)]
pub struct Wall {
    /// One end, metres.
    pub a: Point2<f64>,
    /// The other end, metres.
    pub b: Point2<f64>,
}

/// An axis-aligned named area (a room, a corridor, a search area).
#[derive(Debug, Clone, PartialEq)]
pub struct Area {
    /// Unique name.
    pub name: String,
    /// Free-form kind, for example `room` or `corridor`.
    pub kind: String,
    /// Lower-left corner.
    pub min: Point2<f64>,
    /// Upper-right corner.
    pub max: Point2<f64>,
}

impl Area {
    /// Whether the point lies inside the area (borders included).
    pub fn contains(&self, p: &Point2<f64>) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }

    /// The centre of the area.
    pub fn center(&self) -> Point2<f64> {
        nalgebra::center(&self.min, &self.max)
    }
}

/// A named opening (a door) that a blocked-passage fault can close: the segment across it.
#[derive(Debug, Clone, PartialEq)]
pub struct Passage {
    /// Unique name.
    pub name: String,
    /// One side of the opening.
    pub a: Point2<f64>,
    /// The other side.
    pub b: Point2<f64>,
}

/// A static object the camera can detect (a target, a decoy, a landmark).
#[derive(Debug, Clone, PartialEq)]
pub struct WorldObject {
    /// Unique name.
    pub name: String,
    /// What the object is; the detector reports it as its label.
    pub kind: String,
    /// Position, metres.
    pub position: Point2<f64>,
}

/// How a moving obstacle moves; obstacles never react to the robot.
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleMotion {
    /// Walk the waypoints in order, then back to the first, forever.
    Patrol(Vec<Point2<f64>>),
    /// Move straight from `start` and reflect off walls and other obstacles.
    Bounce {
        /// Start position.
        start: Point2<f64>,
        /// Initial heading, radians.
        heading: f64,
    },
}

/// A kinematic moving obstacle (a disc).
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleSpec {
    /// Unique name.
    pub name: String,
    /// Disc radius, metres.
    pub radius: f64,
    /// Speed, m/s; must be below the robot's maximum speed.
    pub speed: f64,
    /// The motion pattern.
    pub motion: ObstacleMotion,
    /// Where a patrol starts, as the fraction of its closed loop already walked, in
    /// `[0, 1)`: 0 starts at the first waypoint. Always 0 for a bouncing obstacle.
    pub phase: f64,
}

impl ObstacleSpec {
    /// Sets where a patrol starts along its loop (see [`ObstacleSpec::phase`]); an error
    /// for a phase outside `[0, 1)` or a nonzero phase of a bouncing obstacle.
    pub fn set_phase(&mut self, phase: f64) -> Result<(), String> {
        if !(0.0..1.0).contains(&phase) {
            return Err(format!("phase {phase} must lie in [0, 1)"));
        }
        if phase != 0.0 && matches!(self.motion, ObstacleMotion::Bounce { .. }) {
            return Err("a bouncing obstacle has no phase (set its start instead)".to_owned());
        }
        self.phase = phase;
        Ok(())
    }
}

/// The moving target that evades the robot when it sees it (task 4).
#[derive(Debug, Clone, PartialEq)]
pub struct TargetSpec {
    /// Name, also the kind the detector reports.
    pub name: String,
    /// Start position.
    pub start: Point2<f64>,
    /// Disc radius, metres.
    pub radius: f64,
}

/// A whole world.
#[derive(Debug, Clone, PartialEq)]
pub struct World {
    /// Name (`t1` .. `t4` for the built-in worlds).
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Extent along x, metres (the world spans `[0, width] x [0, height]`).
    pub width: f64,
    /// Extent along y, metres.
    pub height: f64,
    /// Thickness of every wall, metres.
    pub wall_thickness: f64,
    /// The walls.
    pub walls: Vec<Wall>,
    /// Where the robot starts.
    pub robot_start: Pose2,
    /// Named areas.
    pub areas: Vec<Area>,
    /// Named passages.
    pub passages: Vec<Passage>,
    /// Static detectable objects.
    pub objects: Vec<WorldObject>,
    /// Moving obstacles.
    pub obstacles: Vec<ObstacleSpec>,
    /// The evasive target, if the world has one.
    pub target: Option<TargetSpec>,
}

/// The map as a task lets its software know it (what a map server would serve): the
/// world's extent, walls, named areas and passages, and the static objects the task
/// reveals (its targets in task 1, none in the others). Never the moving obstacles or
/// the evasive target.
#[derive(Debug, Clone, PartialEq)]
pub struct KnownMap {
    /// Extent along x, metres.
    pub width: f64,
    /// Extent along y, metres.
    pub height: f64,
    /// Thickness of every wall, metres.
    pub wall_thickness: f64,
    /// The walls.
    pub walls: Vec<Wall>,
    /// Named areas.
    pub areas: Vec<Area>,
    /// Named passages.
    pub passages: Vec<Passage>,
    /// The revealed static objects.
    pub objects: Vec<WorldObject>,
}

/// The names of the built-in worlds.
pub const BUILTIN_WORLDS: [&str; 4] = ["t1", "t2", "t3", "t4"];

impl World {
    /// A built-in world by name (`t1` .. `t4`).
    pub fn builtin(name: &str) -> Result<World, SimError> {
        let text = match name {
            "t1" => include_str!("../worlds/t1.toml"),
            "t2" => include_str!("../worlds/t2.toml"),
            "t3" => include_str!("../worlds/t3.toml"),
            "t4" => include_str!("../worlds/t4.toml"),
            _ => return Err(SimError::UnknownWorld(name.to_owned())),
        };
        World::parse(text, &format!("worlds/{name}.toml"))
    }

    /// Loads a world file.
    pub fn load(path: &Path) -> Result<World, SimError> {
        let text = std::fs::read_to_string(path).map_err(|source| SimError::ReadWorld {
            path: path.to_owned(),
            source,
        })?;
        World::parse(&text, &path.display().to_string())
    }

    /// Parses world TOML text; `file` names the source in error messages.
    pub fn parse(text: &str, file: &str) -> Result<World, SimError> {
        let ctx = Ctx { text, file };
        let raw: RawWorld = toml::from_str(text).map_err(|e| {
            let pos = e.span().map_or(0, |s| s.start);
            ctx.error(pos..pos, e.message().to_owned())
        })?;
        raw.validate(&ctx)
    }

    /// An area by name.
    pub fn area(&self, name: &str) -> Option<&Area> {
        self.areas.iter().find(|a| a.name == name)
    }

    /// The first area containing the point, if any.
    pub fn area_at(&self, p: &Point2<f64>) -> Option<&Area> {
        self.areas.iter().find(|a| a.contains(p))
    }

    /// An object by name.
    pub fn object(&self, name: &str) -> Option<&WorldObject> {
        self.objects.iter().find(|o| o.name == name)
    }

    /// A passage by name.
    pub fn passage(&self, name: &str) -> Option<&Passage> {
        self.passages.iter().find(|p| p.name == name)
    }

    /// The map of this world as software may know it, revealing the objects for which
    /// `reveal` holds.
    pub fn known_map(&self, reveal: impl Fn(&WorldObject) -> bool) -> KnownMap {
        KnownMap {
            width: self.width,
            height: self.height,
            wall_thickness: self.wall_thickness,
            walls: self.walls.clone(),
            areas: self.areas.clone(),
            passages: self.passages.clone(),
            objects: self.objects.iter().filter(|o| reveal(o)).cloned().collect(),
        }
    }

    /// Whether a point lies inside the world's extent.
    pub fn contains(&self, p: &Point2<f64>) -> bool {
        p.x.is_finite()
            && p.y.is_finite()
            && (0.0..=self.width).contains(&p.x)
            && (0.0..=self.height).contains(&p.y)
    }

    /// Places the static object `name` at `position` (a scenario's seeded placement of
    /// targets and decoys): moves it when the world has it, adds it with `kind` otherwise.
    pub fn place_object(
        &mut self,
        name: &str,
        kind: &str,
        position: Point2<f64>,
    ) -> Result<(), SimError> {
        if !self.contains(&position) {
            return Err(SimError::Config(format!(
                "object {name:?} placed at ({}, {}) outside world {}",
                position.x, position.y, self.name
            )));
        }
        match self.objects.iter_mut().find(|o| o.name == name) {
            Some(object) => {
                object.kind = kind.to_owned();
                object.position = position;
            }
            None => self.objects.push(WorldObject {
                name: name.to_owned(),
                kind: kind.to_owned(),
                position,
            }),
        }
        Ok(())
    }

    /// Sets where the evasive target starts.
    pub fn set_target_start(&mut self, start: Point2<f64>) -> Result<(), SimError> {
        let inside = self.contains(&start);
        let name = self.name.clone();
        let target = self
            .target
            .as_mut()
            .ok_or_else(|| SimError::Config(format!("world {name} has no target")))?;
        if !inside {
            return Err(SimError::Config(format!(
                "target start ({}, {}) outside world {name}",
                start.x, start.y
            )));
        }
        target.start = start;
        Ok(())
    }

    /// Sets the starting phase of the moving obstacle `name` (see [`ObstacleSpec::phase`]).
    pub fn set_obstacle_phase(&mut self, name: &str, phase: f64) -> Result<(), SimError> {
        let world = self.name.clone();
        let obstacle = self
            .obstacles
            .iter_mut()
            .find(|o| o.name == name)
            .ok_or_else(|| SimError::Config(format!("world {world} has no obstacle {name:?}")))?;
        obstacle
            .set_phase(phase)
            .map_err(|m| SimError::Config(format!("obstacle {name:?}: {m}")))
    }
}

struct Ctx<'a> {
    text: &'a str,
    file: &'a str,
}

impl Ctx<'_> {
    fn error(&self, span: Range<usize>, message: String) -> SimError {
        let start = span.start.min(self.text.len());
        let before = &self.text[..start];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        SimError::WorldFile {
            file: self.file.to_owned(),
            line,
            column,
            message,
        }
    }
}

type P2 = [f64; 2];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWorld {
    name: String,
    #[serde(default)]
    description: String,
    width: Spanned<f64>,
    height: Spanned<f64>,
    #[serde(default = "default_thickness")]
    wall_thickness: f64,
    robot_start: Spanned<[f64; 3]>,
    walls: Vec<Spanned<[f64; 4]>>,
    #[serde(default)]
    area: Vec<Spanned<RawArea>>,
    #[serde(default)]
    passage: Vec<Spanned<RawPassage>>,
    #[serde(default)]
    object: Vec<Spanned<RawObject>>,
    #[serde(default)]
    obstacle: Vec<Spanned<RawObstacle>>,
    target: Option<Spanned<RawTarget>>,
}

fn default_thickness() -> f64 {
    0.1
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawArea {
    name: String,
    kind: String,
    rect: [f64; 4],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPassage {
    name: String,
    segment: [f64; 4],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObject {
    name: String,
    kind: String,
    position: P2,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObstacle {
    name: String,
    radius: f64,
    speed: f64,
    patrol: Option<Vec<P2>>,
    bounce_start: Option<P2>,
    bounce_heading: Option<f64>,
    #[serde(default)]
    phase: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTarget {
    name: String,
    start: P2,
    radius: f64,
}

fn pt(p: P2) -> Point2<f64> {
    Point2::new(p[0], p[1])
}

impl RawWorld {
    fn validate(self, ctx: &Ctx<'_>) -> Result<World, SimError> {
        let (width, height) = (*self.width.get_ref(), *self.height.get_ref());
        if !(width > 0.0 && width.is_finite()) {
            return Err(ctx.error(self.width.span(), "width must be positive".into()));
        }
        if !(height > 0.0 && height.is_finite()) {
            return Err(ctx.error(self.height.span(), "height must be positive".into()));
        }
        let inside = |p: &Point2<f64>| {
            p.x.is_finite()
                && p.y.is_finite()
                && p.x >= 0.0
                && p.x <= width
                && p.y >= 0.0
                && p.y <= height
        };
        let mut names: Vec<String> = Vec::new();
        let mut unique = |name: &str, span: Range<usize>| {
            if names.iter().any(|n| n == name) {
                Err(ctx.error(span, format!("duplicate name {name:?}")))
            } else {
                names.push(name.to_owned());
                Ok(())
            }
        };
        let s = self.robot_start.get_ref();
        let robot_start = Pose2::new(s[0], s[1], s[2]);
        if !inside(&robot_start.position) || !s[2].is_finite() {
            return Err(ctx.error(
                self.robot_start.span(),
                "robot_start must lie inside the world".into(),
            ));
        }
        let mut walls = Vec::new();
        for w in &self.walls {
            let v = w.get_ref();
            let (a, b) = (Point2::new(v[0], v[1]), Point2::new(v[2], v[3]));
            if !inside(&a) || !inside(&b) {
                return Err(ctx.error(w.span(), "wall end outside the world".into()));
            }
            if nalgebra::distance(&a, &b) < 1e-6 {
                return Err(ctx.error(w.span(), "wall has zero length".into()));
            }
            walls.push(Wall { a, b });
        }
        let mut areas = Vec::new();
        for a in &self.area {
            let r = a.get_ref();
            unique(&r.name, a.span())?;
            let (min, max) = (
                Point2::new(r.rect[0], r.rect[1]),
                Point2::new(r.rect[2], r.rect[3]),
            );
            if !inside(&min) || !inside(&max) || min.x >= max.x || min.y >= max.y {
                return Err(ctx.error(
                    a.span(),
                    format!(
                        "area {:?}: rect must be [xmin, ymin, xmax, ymax] inside the world",
                        r.name
                    ),
                ));
            }
            areas.push(Area {
                name: r.name.clone(),
                kind: r.kind.clone(),
                min,
                max,
            });
        }
        let mut passages = Vec::new();
        for p in &self.passage {
            let r = p.get_ref();
            unique(&r.name, p.span())?;
            let (a, b) = (
                Point2::new(r.segment[0], r.segment[1]),
                Point2::new(r.segment[2], r.segment[3]),
            );
            if !inside(&a) || !inside(&b) || nalgebra::distance(&a, &b) < 1e-6 {
                return Err(ctx.error(
                    p.span(),
                    format!("passage {:?}: segment must be inside the world", r.name),
                ));
            }
            passages.push(Passage {
                name: r.name.clone(),
                a,
                b,
            });
        }
        let mut objects = Vec::new();
        for o in &self.object {
            let r = o.get_ref();
            unique(&r.name, o.span())?;
            let position = pt(r.position);
            if !inside(&position) {
                return Err(ctx.error(
                    o.span(),
                    format!("object {:?} lies outside the world", r.name),
                ));
            }
            objects.push(WorldObject {
                name: r.name.clone(),
                kind: r.kind.clone(),
                position,
            });
        }
        let mut obstacles = Vec::new();
        for o in &self.obstacle {
            let r = o.get_ref();
            unique(&r.name, o.span())?;
            let err = |m: &str| ctx.error(o.span(), format!("obstacle {:?}: {m}", r.name));
            if !(r.radius > 0.0 && r.radius.is_finite()) {
                return Err(err("radius must be positive"));
            }
            if !(r.speed > 0.0 && r.speed.is_finite()) {
                return Err(err("speed must be positive"));
            }
            let motion = match (&r.patrol, r.bounce_start, r.bounce_heading) {
                (Some(points), None, None) => {
                    if points.len() < 2 {
                        return Err(err("patrol needs at least two waypoints"));
                    }
                    let points: Vec<_> = points.iter().copied().map(pt).collect();
                    if points.iter().any(|p| !inside(p)) {
                        return Err(err("patrol waypoint outside the world"));
                    }
                    ObstacleMotion::Patrol(points)
                }
                (None, Some(start), Some(heading)) => {
                    let start = pt(start);
                    if !inside(&start) || !heading.is_finite() {
                        return Err(err("bounce_start must lie inside the world"));
                    }
                    ObstacleMotion::Bounce { start, heading }
                }
                _ => {
                    return Err(err(
                        "give either `patrol` or both `bounce_start` and `bounce_heading`",
                    ));
                }
            };
            let mut spec = ObstacleSpec {
                name: r.name.clone(),
                radius: r.radius,
                speed: r.speed,
                motion,
                phase: 0.0,
            };
            spec.set_phase(r.phase).map_err(|m| err(&m))?;
            obstacles.push(spec);
        }
        let target = match &self.target {
            None => None,
            Some(t) => {
                let r = t.get_ref();
                unique(&r.name, t.span())?;
                let start = pt(r.start);
                if !(inside(&start) && r.radius > 0.0 && r.radius.is_finite()) {
                    return Err(ctx.error(
                        t.span(),
                        "target needs a start inside the world and a positive radius".into(),
                    ));
                }
                Some(TargetSpec {
                    name: r.name.clone(),
                    start,
                    radius: r.radius,
                })
            }
        };
        if !(self.wall_thickness > 0.0 && self.wall_thickness.is_finite()) {
            return Err(ctx.error(0..0, "wall_thickness must be positive".into()));
        }
        Ok(World {
            name: self.name,
            description: self.description,
            width,
            height,
            wall_thickness: self.wall_thickness,
            walls,
            robot_start,
            areas,
            passages,
            objects,
            obstacles,
            target,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = r#"
name = "box"
width = 4.0
height = 3.0
robot_start = [1.0, 1.0, 0.0]
walls = [
  [0.0, 0.0, 4.0, 0.0],
  [4.0, 0.0, 4.0, 3.0],
]

[[object]]
name = "t"
kind = "target"
position = [3.0, 2.0]
"#;

    #[test]
    fn a_small_world_parses() {
        let w = World::parse(SMALL, "small.toml").unwrap();
        assert_eq!(w.walls.len(), 2);
        assert_eq!(w.object("t").unwrap().position, Point2::new(3.0, 2.0));
        assert_eq!(w.wall_thickness, 0.1);
    }

    #[test]
    fn syntax_errors_name_file_and_line() {
        let bad = SMALL.replace("height = 3.0", "height = = 3.0");
        let e = World::parse(&bad, "small.toml").unwrap_err().to_string();
        assert!(e.starts_with("small.toml:4:"), "{e}");
    }

    #[test]
    fn semantic_errors_name_the_offending_line() {
        let bad = SMALL.replace("[4.0, 0.0, 4.0, 3.0]", "[4.0, 0.0, 9.0, 3.0]");
        let e = World::parse(&bad, "small.toml").unwrap_err().to_string();
        assert!(e.starts_with("small.toml:8:"), "{e}");
        assert!(e.contains("outside"), "{e}");
        let dup =
            format!("{SMALL}\n[[object]]\nname = \"t\"\nkind = \"x\"\nposition = [1.0, 1.0]\n");
        let e = World::parse(&dup, "small.toml").unwrap_err().to_string();
        assert!(e.starts_with("small.toml:16:"), "{e}");
        assert!(e.contains("duplicate"), "{e}");
    }

    #[test]
    fn unknown_keys_are_rejected() {
        let bad = SMALL.replace("kind = \"target\"", "kind = \"target\"\ncolour = 3");
        let e = World::parse(&bad, "small.toml").unwrap_err().to_string();
        assert!(e.contains("colour"), "{e}");
    }

    #[test]
    fn all_builtin_worlds_load() {
        for name in BUILTIN_WORLDS {
            let w = World::builtin(name).unwrap();
            assert_eq!(w.name, name);
            assert!((w.width - 20.0).abs() < 1e-9 && (w.height - 15.0).abs() < 1e-9);
            assert!(w.walls.len() > 10);
        }
        assert!(World::builtin("t9").is_err());
    }
}
