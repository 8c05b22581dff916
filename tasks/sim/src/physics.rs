//! The rapier2d world behind the simulator: walls, the robot's dynamic disc, kinematic
//! obstacles and target, passage blockers, contact queries and ray casts. rapier's glam
//! types stay in this module; everything it returns is in f64 and nalgebra.

use std::f64::consts::TAU;

use nalgebra::{Point2, Vector2};
use rapier2d::parry::bounding_volume::{Aabb, BoundingVolume};
use rapier2d::parry::query::PointQuery;
use rapier2d::prelude::*;

use crate::types::Pose2;
use crate::world::{Wall, World};

/// What a ray cast may hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum RayTargets {
    /// Everything but the robot (what the laser sees; [`Physics::laser_scan`] casts its
    /// beams without the query pipeline, and the tests compare it with this).
    #[cfg(test)]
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
    /// Colliders inserted since the last step: rapier's query pipeline (its broad phase)
    /// does not see them yet, and neither does the laser, to give the same results.
    unindexed: Vec<ColliderHandle>,
    /// The solid colliders touching the robot after the last step, sorted.
    contacts: Vec<ColliderHandle>,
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
            unindexed: Vec::new(),
            contacts: Vec::new(),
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
        self.unindexed.push(h);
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

    /// Advances the physics by one fixed step: the number of solid colliders that touch
    /// the robot now and did not before the step (the collisions that began).
    pub(crate) fn step(&mut self) -> u32 {
        self.world.step();
        self.unindexed.clear();
        let contacts = self.robot_contacts();
        let began = contacts
            .iter()
            .filter(|c| !self.contacts.contains(c))
            .count() as u32;
        self.contacts = contacts;
        began
    }

    /// Whether a solid collider touches the robot after the last step.
    pub(crate) fn in_contact(&self) -> bool {
        !self.contacts.is_empty()
    }

    /// The solid colliders in contact with the robot (any contact point), sorted.
    fn robot_contacts(&self) -> Vec<ColliderHandle> {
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

    /// Runs `f` with a query pipeline filtered for `targets`.
    fn with_filter<R>(&self, targets: RayTargets, f: impl FnOnce(&QueryPipeline<'_>) -> R) -> R {
        let filter = match targets {
            #[cfg(test)]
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

    /// Casts the laser's beams from one origin: beam `i` points at `first + i * increment`
    /// (radians, world frame); for each, in order, `out` gets the distance to the first hit
    /// within `max`, or `None`. Everything but the robot is seen.
    ///
    /// The result is bit for bit that of rapier's query pipeline (see the test), but each
    /// beam is tested only against the colliders whose bounding box lies within range and
    /// within the beam's angle, nearest first, stopping once the nearest remaining box is
    /// farther than the best hit: the same shape ray casts, far fewer of them.
    pub(crate) fn laser_scan(
        &self,
        origin: Point2<f64>,
        first: f64,
        increment: f64,
        beams: usize,
        max: f64,
        mut out: impl FnMut(Option<f64>),
    ) {
        let o = v2(origin);
        let max = max as f32;
        let mut candidates: Vec<BeamCandidate<'_>> = self
            .world
            .colliders
            .iter()
            .filter(|(h, co)| {
                co.is_enabled() && co.parent() != Some(self.robot) && !self.unindexed.contains(h)
            })
            .filter_map(|(_, co)| {
                let aabb = co.compute_aabb().loosened(LASER_MARGIN);
                let near = aabb.distance_to_local_point(o, true);
                (near <= max).then(|| BeamCandidate {
                    shape: co.shape(),
                    pose: co.position(),
                    near,
                    beams: beam_range(&aabb, origin, near, first, increment, beams),
                })
            })
            .collect();
        candidates.sort_by(|a, b| a.near.total_cmp(&b.near));
        // Per beam, the candidates' indices nearest first (a counting sort by beam).
        let mut start = vec![0u32; beams + 1];
        for c in &candidates {
            c.for_each_beam(beams, |i| start[i + 1] += 1);
        }
        for i in 0..beams {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut lists = vec![0u32; start[beams] as usize];
        for (k, c) in candidates.iter().enumerate() {
            c.for_each_beam(beams, |i| {
                lists[fill[i] as usize] = k as u32;
                fill[i] += 1;
            });
        }
        for i in 0..beams {
            let a = first + i as f64 * increment;
            let ray = Ray::new(o, Vector::new(a.cos() as f32, a.sin() as f32));
            // As rapier's best-first search: a hit counts when strictly nearer than the best
            // so far (at first `max`).
            let mut best: Option<f32> = None;
            let mut bound = max;
            for &k in &lists[start[i] as usize..start[i + 1] as usize] {
                let c = &candidates[k as usize];
                if c.near > bound {
                    break;
                }
                if let Some(t) = c.shape.cast_ray(c.pose, &ray, bound, true)
                    && t < bound
                {
                    best = Some(t);
                    bound = t;
                }
            }
            out(best.map(f64::from));
        }
    }
}

/// How much the laser enlarges bounding boxes, metres, so that rounding never makes a box
/// look nearer or narrower than its shape.
const LASER_MARGIN: f32 = 1e-3;

/// How much the laser widens a box's angular extent, radians (far more than the rounding
/// of a beam's direction).
const LASER_ANGLE_MARGIN: f64 = 1e-4;

/// A collider the laser may hit.
struct BeamCandidate<'a> {
    shape: &'a dyn Shape,
    pose: &'a Pose,
    /// Distance from the scan's origin to the collider's enlarged bounding box (0 inside).
    near: f32,
    /// The beams that may hit it: `None` for all, else inclusive index ranges (at most
    /// three, for the box's angular extent shifted by -2 pi, 0 and 2 pi).
    beams: Option<[(usize, usize); 3]>,
}

impl BeamCandidate<'_> {
    fn for_each_beam(&self, beams: usize, mut f: impl FnMut(usize)) {
        match self.beams {
            None => (0..beams).for_each(f),
            Some(ranges) => {
                for (lo, hi) in ranges {
                    (lo..=hi).filter(|&i| i < beams).for_each(&mut f);
                }
            }
        }
    }
}

/// The beams (`first + i * increment`, `i < beams`) whose direction lies within the angular
/// extent of `aabb` seen from `origin` (widened by [`LASER_ANGLE_MARGIN`]); `None` for all
/// beams (origin in or at the box, or a single beam).
fn beam_range(
    aabb: &Aabb,
    origin: Point2<f64>,
    near: f32,
    first: f64,
    increment: f64,
    beams: usize,
) -> Option<[(usize, usize); 3]> {
    if near <= LASER_MARGIN || increment <= 0.0 || beams < 2 {
        return None;
    }
    let angle = |p: Vector| (p.y as f64 - origin.y).atan2(p.x as f64 - origin.x);
    let centre = angle(aabb.center());
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for corner in aabb.vertices() {
        let d = crate::types::normalize_angle(angle(corner) - centre);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    let (lo, hi) = (
        centre + lo - LASER_ANGLE_MARGIN,
        centre + hi + LASER_ANGLE_MARGIN,
    );
    let last = (beams - 1) as f64;
    let mut ranges = [(1, 0); 3];
    for (range, shift) in ranges.iter_mut().zip([-TAU, 0.0, TAU]) {
        let i_lo = ((lo + shift - first) / increment).ceil().max(0.0);
        let i_hi = ((hi + shift - first) / increment).floor().min(last);
        if i_lo <= i_hi {
            *range = (i_lo as usize, i_hi as usize);
        }
    }
    Some(ranges)
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::laser::beam_layout;
    use crate::params::LaserParams;
    use crate::world::World;

    /// The laser's beams cast one by one through rapier's query pipeline.
    fn pipeline_scan(physics: &Physics, pose: &Pose2, p: &LaserParams) -> Vec<Option<u64>> {
        let (angle_min, increment) = beam_layout(p);
        (0..p.beams)
            .map(|i| {
                let a = pose.heading + angle_min + i as f64 * increment;
                physics
                    .cast(
                        pose.position,
                        Vector2::new(a.cos(), a.sin()),
                        p.range_max,
                        RayTargets::AllButRobot,
                    )
                    .map(f64::to_bits)
            })
            .collect()
    }

    fn fast_scan(physics: &Physics, pose: &Pose2, p: &LaserParams) -> Vec<Option<u64>> {
        let (angle_min, increment) = beam_layout(p);
        let mut out = Vec::new();
        physics.laser_scan(
            pose.position,
            pose.heading + angle_min,
            increment,
            p.beams,
            p.range_max,
            |hit| out.push(hit.map(f64::to_bits)),
        );
        out
    }

    /// Random poses all over each world (in walls too), several layouts (full circle, a
    /// narrow field of view, one beam, long range), a passage closed just now: the laser's
    /// own caster gives the query pipeline's results bit for bit.
    #[test]
    fn the_laser_caster_gives_the_query_pipelines_results_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let defaults = LaserParams {
            beams: 360,
            field_of_view: TAU,
            range_min: 0.1,
            range_max: 8.0,
            noise_sigma: 0.0,
            dropout_probability: 0.0,
        };
        let layouts = [
            defaults.clone(),
            LaserParams {
                beams: 97,
                field_of_view: 1.3,
                ..defaults.clone()
            },
            LaserParams {
                beams: 1,
                field_of_view: 0.0,
                ..defaults.clone()
            },
            LaserParams {
                beams: 720,
                range_max: 30.0,
                ..defaults.clone()
            },
        ];
        let mut hits = 0;
        let mut misses = 0;
        for name in crate::world::BUILTIN_WORLDS {
            let world = World::builtin(name).unwrap();
            let obstacles: Vec<(Point2<f64>, f64)> = world
                .obstacles
                .iter()
                .map(|o| match &o.motion {
                    crate::world::ObstacleMotion::Patrol(points) => (points[0], o.radius),
                    crate::world::ObstacleMotion::Bounce { start, .. } => (*start, o.radius),
                })
                .collect();
            let target = world.target.as_ref().map(|t| (t.start, t.radius));
            let mut physics =
                Physics::new(&world, &world.robot_start, 0.2, 0.05, &obstacles, target);
            for round in 0..2 {
                if let (1, Some(p)) = (round, world.passages.first()) {
                    // Closed after the last step: neither caster sees it yet.
                    physics.block(&p.name, p.a, p.b);
                }
                for _ in 0..150 {
                    let pose = Pose2::new(
                        rng.random_range(-0.5..world.width + 0.5),
                        rng.random_range(-0.5..world.height + 0.5),
                        rng.random_range(-4.0..4.0),
                    );
                    for p in &layouts {
                        let expected = pipeline_scan(&physics, &pose, p);
                        hits += expected.iter().filter(|h| h.is_some()).count();
                        misses += expected.iter().filter(|h| h.is_none()).count();
                        assert_eq!(fast_scan(&physics, &pose, p), expected, "{name} {pose:?}");
                    }
                }
                for (i, (p, _)) in obstacles.iter().enumerate() {
                    physics.move_obstacle(i, p + Vector2::new(0.3, -0.2));
                }
                physics.step();
            }
        }
        assert!(
            hits > 10_000 && misses > 10_000,
            "{hits} hits, {misses} misses"
        );
    }
}
