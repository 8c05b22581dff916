//! The rapier2d world behind the simulator: walls, the robot's dynamic disc, kinematic
//! obstacles and target, passage blockers, contact queries and ray casts. rapier's glam
//! types stay in this module; everything it returns is in f64 and nalgebra.

use nalgebra::{Point2, Vector2};
use rapier2d::prelude::*;

use crate::types::Pose2;
use crate::world::{Wall, World};

/// What a ray cast may hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum RayTargets {
    /// Everything but the robot (the laser).
    AllButRobot,
    /// Only walls and passage blockers (camera occlusion, line of sight).
    Walls,
    /// Walls, blockers and obstacles, but neither the robot nor the given mover (its own
    /// path checks): `None` for the target, `Some(i)` for obstacle `i`.
    ForMover(Option<usize>),
}

pub(crate) struct Physics {
    world: PhysicsWorld,
    robot: RigidBodyHandle,
    robot_collider: ColliderHandle,
    obstacles: Vec<RigidBodyHandle>,
    target: Option<RigidBodyHandle>,
    blockers: Vec<(String, ColliderHandle)>,
    wall_thickness: f64,
}

fn v2(p: Point2<f64>) -> Vector {
    Vector::new(p.x as f32, p.y as f32)
}

fn segment_collider(a: Point2<f64>, b: Point2<f64>, thickness: f64) -> Collider {
    let d = b - a;
    let length = d.norm();
    let mid = nalgebra::center(&a, &b);
    let angle = d.y.atan2(d.x);
    ColliderBuilder::cuboid(
        ((length + thickness) / 2.0) as f32,
        (thickness / 2.0) as f32,
    )
    .position(Pose::new(v2(mid), angle as f32))
    .friction(0.0)
    .build()
}

impl Physics {
    /// Builds the physics world: walls, the robot at `robot_start`, one kinematic disc per
    /// obstacle start and the target (a sensor disc: the laser sees it, nothing collides
    /// with it).
    pub(crate) fn new(
        world: &World,
        robot_start: &Pose2,
        robot_radius: f64,
        dt: f64,
        obstacles: &[(Point2<f64>, f64)],
        target: Option<(Point2<f64>, f64)>,
    ) -> Self {
        let mut pw = PhysicsWorld::new();
        pw.gravity = Vector::ZERO;
        pw.integration_parameters.dt = dt as f32;
        for Wall { a, b } in &world.walls {
            pw.insert_collider(segment_collider(*a, *b, world.wall_thickness), None);
        }
        let (robot, robot_collider) = pw.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::new(
                    v2(robot_start.position),
                    robot_start.heading as f32,
                ))
                .linear_damping(0.0)
                .angular_damping(0.0),
            ColliderBuilder::ball(robot_radius as f32)
                .friction(0.0)
                .restitution(0.0),
        );
        let obstacles = obstacles
            .iter()
            .map(|(p, r)| {
                pw.insert(
                    RigidBodyBuilder::kinematic_position_based().translation(v2(*p)),
                    ColliderBuilder::ball(*r as f32).friction(0.0),
                )
                .0
            })
            .collect();
        let target = target.map(|(p, r)| {
            pw.insert(
                RigidBodyBuilder::kinematic_position_based().translation(v2(p)),
                ColliderBuilder::ball(r as f32).sensor(true),
            )
            .0
        });
        pw.detect_collisions(&(), &());
        Self {
            world: pw,
            robot,
            robot_collider,
            obstacles,
            target,
            blockers: Vec::new(),
            wall_thickness: world.wall_thickness,
        }
    }

    /// The robot's true pose.
    pub(crate) fn robot_pose(&self) -> Pose2 {
        let body = &self.world.bodies[self.robot];
        let t = body.translation();
        Pose2::new(t.x as f64, t.y as f64, body.rotation().angle() as f64)
    }

    /// Sets the robot's velocity for the next step: forward speed `v` along its heading and
    /// turn rate `omega`.
    pub(crate) fn set_robot_velocity(&mut self, v: f64, omega: f64) {
        let body = &mut self.world.bodies[self.robot];
        let heading = body.rotation().angle() as f64;
        let lin = Vector::new((v * heading.cos()) as f32, (v * heading.sin()) as f32);
        body.set_linvel(lin, true);
        body.set_angvel(omega as f32, true);
    }

    /// Moves obstacle `i` to `p` during the next step.
    pub(crate) fn move_obstacle(&mut self, i: usize, p: Point2<f64>) {
        self.world.bodies[self.obstacles[i]].set_next_kinematic_translation(v2(p));
    }

    /// Moves the target to `p` during the next step.
    pub(crate) fn move_target(&mut self, p: Point2<f64>) {
        if let Some(h) = self.target {
            self.world.bodies[h].set_next_kinematic_translation(v2(p));
        }
    }

    /// Closes a passage with a wall across it (no-op when already closed).
    pub(crate) fn block(&mut self, name: &str, a: Point2<f64>, b: Point2<f64>) {
        if self.blockers.iter().any(|(n, _)| n == name) {
            return;
        }
        let h = self
            .world
            .insert_collider(segment_collider(a, b, self.wall_thickness), None);
        self.blockers.push((name.to_owned(), h));
    }

    /// Opens a blocked passage again (no-op when open).
    pub(crate) fn unblock(&mut self, name: &str) {
        if let Some(i) = self.blockers.iter().position(|(n, _)| n == name) {
            let (_, h) = self.blockers.remove(i);
            self.world.remove_collider(h);
        }
    }

    /// The names of the blocked passages.
    pub(crate) fn blocked(&self) -> impl Iterator<Item = &str> {
        self.blockers.iter().map(|(n, _)| n.as_str())
    }

    /// Advances the physics by one fixed step.
    pub(crate) fn step(&mut self) {
        self.world.step();
    }

    /// The solid colliders in contact with the robot (any contact point), sorted.
    pub(crate) fn robot_contacts(&self) -> Vec<ColliderHandle> {
        let mut out: Vec<ColliderHandle> = self
            .world
            .contact_pairs_with(self.robot_collider)
            .filter(|pair| pair.manifolds().iter().any(|m| !m.points.is_empty()))
            .map(|pair| {
                if pair.collider1 == self.robot_collider {
                    pair.collider2
                } else {
                    pair.collider1
                }
            })
            .collect();
        out.sort_by_key(|h| h.into_raw_parts());
        out
    }

    /// Casts a ray from `origin` along the unit vector `dir` up to `max` metres: the
    /// distance to the first hit.
    pub(crate) fn cast(
        &self,
        origin: Point2<f64>,
        dir: Vector2<f64>,
        max: f64,
        targets: RayTargets,
    ) -> Option<f64> {
        let ray = Ray::new(v2(origin), Vector::new(dir.x as f32, dir.y as f32));
        self.with_filter(targets, |qp| qp.cast_ray(&ray, max as f32, true))
            .map(|(_, toi)| toi as f64)
    }

    /// Like [`Physics::cast`], also returning the surface normal at the hit.
    pub(crate) fn cast_with_normal(
        &self,
        origin: Point2<f64>,
        dir: Vector2<f64>,
        max: f64,
        targets: RayTargets,
    ) -> Option<(f64, Vector2<f64>)> {
        let ray = Ray::new(v2(origin), Vector::new(dir.x as f32, dir.y as f32));
        self.with_filter(targets, |qp| {
            qp.cast_ray_and_get_normal(&ray, max as f32, true)
        })
        .map(|(_, hit)| {
            (
                hit.time_of_impact as f64,
                Vector2::new(hit.normal.x as f64, hit.normal.y as f64),
            )
        })
    }

    /// Runs `f` with a query pipeline filtered for `targets`; for the laser, many rays can
    /// share one pipeline through [`Physics::laser_pipeline`].
    fn with_filter<R>(&self, targets: RayTargets, f: impl FnOnce(&QueryPipeline<'_>) -> R) -> R {
        let filter = match targets {
            RayTargets::AllButRobot => QueryFilter::default().exclude_rigid_body(self.robot),
            RayTargets::Walls => QueryFilter::only_fixed(),
            RayTargets::ForMover(mover) => {
                let f = QueryFilter::default()
                    .exclude_rigid_body(self.robot)
                    .exclude_sensors();
                match mover {
                    Some(i) => f.exclude_rigid_body(self.obstacles[i]),
                    None => f,
                }
            }
        };
        f(&self.world.query_pipeline_with_filter(filter))
    }

    /// Casts many rays from one origin for the laser: for each unit direction, the distance
    /// to the first hit within `max`, or `None`.
    pub(crate) fn laser_pipeline(
        &self,
        origin: Point2<f64>,
        dirs: impl Iterator<Item = Vector2<f64>>,
        max: f64,
        mut out: impl FnMut(Option<f64>),
    ) {
        self.with_filter(RayTargets::AllButRobot, |qp| {
            for d in dirs {
                let ray = Ray::new(v2(origin), Vector::new(d.x as f32, d.y as f32));
                out(qp.cast_ray(&ray, max as f32, true).map(|(_, t)| t as f64));
            }
        });
    }
}
