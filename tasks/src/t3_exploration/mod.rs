//! Task 3, target exploration (the offline probabilistic paradigm): the scenario. World
//! `t3`: two areas to explore, `explore_a` and `explore_b`, one holding the target and the
//! other a look-alike decoy the camera confuses with it, more often the farther it is.
//! The implementations solve the exploration POMDP of [`domain`] offline to a policy graph
//! and execute it: moves by path planning and following, looks by summarizing camera
//! frames, and finally declaring an area and approaching its object.
//!
//! - Seeded variation: the scenario's own random stream ([`sim::streams::SCENARIO`])
//!   draws which area holds the target; when it is `explore_b`, the target and the decoy
//!   swap places.
//! - Knowledge: the map with its areas and passages; neither object is revealed.
//! - Success: the implementation declares the area holding the target and ends its run
//!   with its true centre within [`REACH`] of the target, no collision, within
//!   [`TIME_LIMIT`]. Ending at the decoy or declaring the other area is a failure.
//! - Metrics: the declared and the true area, the final distance to the target, and the
//!   model's value at the initial belief with its solution's figures
//!   ([`domain::ContingentPlan::metrics`], solved from the knowledge as the implementations
//!   solve it).

pub mod classical_bt;
pub mod domain;
pub mod online;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use rand::RngExt;
use serde_json::json;
use sim::{Sim, World, streams};

use crate::interface::Claim;
use crate::scenario::{Judgement, Scenario, SetupError};
use domain::{AREAS, ContingentPlan};

/// The robot has reached an object when its true centre comes this close, metres.
pub const REACH: f64 = 0.6;
/// The episode's time limit, simulated seconds: twice the longest episode of a pilot (61.3
/// s, structural-bt and topic-service over seeds 0..250).
pub const TIME_LIMIT: f64 = 120.0;

/// The task-3 episode of one seed.
#[derive(Debug)]
pub struct Exploration {
    world: World,
    seed: u64,
    target_area: &'static str,
    last: Option<Point2<f64>>,
}

impl Exploration {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Exploration, SetupError> {
        let mut world = World::builtin("t3")?;
        let mut rng = streams::stream(seed, streams::SCENARIO);
        let in_b = rng.random_bool(0.5);
        let position = |world: &World, name: &str| {
            world
                .object(name)
                .map(|o| o.position)
                .ok_or(SetupError::Placement)
        };
        let (target, decoy) = (position(&world, "target")?, position(&world, "decoy")?);
        if in_b {
            world.place_object("target", "target", decoy)?;
            world.place_object("decoy", "decoy", target)?;
        }
        let target_area = if in_b { AREAS[1] } else { AREAS[0] };
        let holds = |name: &str| {
            world
                .area(target_area)
                .is_some_and(|a| world.object(name).is_some_and(|o| a.contains(&o.position)))
        };
        if !holds("target") || holds("decoy") {
            return Err(SetupError::Placement);
        }
        Ok(Exploration {
            world,
            seed,
            target_area,
            last: None,
        })
    }

    /// The area holding the target in this episode.
    pub fn target_area(&self) -> &str {
        self.target_area
    }

    fn distance_to(&self, name: &str) -> Option<f64> {
        let object = self.world.object(name)?;
        Some(nalgebra::distance(&object.position, &self.last?))
    }
}

impl Scenario for Exploration {
    fn world(&self) -> &World {
        &self.world
    }

    fn seed(&self) -> u64 {
        self.seed
    }

    fn time_limit(&self) -> f64 {
        TIME_LIMIT
    }

    fn observe(&mut self, sim: &Sim) {
        self.last = Some(sim.true_pose().position);
    }

    fn judge(&self, claim: Option<&Claim>) -> Judgement {
        let declared = match claim {
            Some(Claim::Area(area)) => Some(area.as_str()),
            _ => None,
        };
        let to_target = self.distance_to("target");
        let reason = match claim {
            None => None,
            Some(Claim::Area(area)) if area != self.target_area => Some(format!(
                "declared {area}, but the target is in {}",
                self.target_area
            )),
            Some(Claim::Area(_)) if self.distance_to("decoy").is_some_and(|d| d <= REACH) => {
                Some("ended at the decoy".to_owned())
            }
            Some(Claim::Area(_)) if to_target.is_none_or(|d| d > REACH) => Some(format!(
                "ended {:.2} m from the target (reach {REACH} m)",
                to_target.unwrap_or(f64::INFINITY)
            )),
            Some(Claim::Area(_)) => None,
            Some(other) => Some(format!("claimed {other:?} instead of an area")),
        };
        let mut metrics = json!({
            "declared_area": declared,
            "target_area": self.target_area,
            "final_distance_to_target": to_target,
        });
        let knowledge = self.knowledge();
        match ContingentPlan::solve(&knowledge.map, &knowledge.params.camera) {
            Ok(plan) => {
                if let (Some(m), Some(p)) = (metrics.as_object_mut(), plan.metrics().as_object()) {
                    m.extend(p.clone());
                }
            }
            Err(e) => metrics["model_error"] = json!(e.to_string()),
        }
        Judgement { reason, metrics }
    }
}

#[cfg(test)]
mod tests {
    use sim::{SimConfig, World};

    use super::*;

    fn sim_at(scenario: &Exploration, position: Point2<f64>) -> Sim {
        let mut world = scenario.world().clone();
        world.robot_start.position = position;
        Sim::new(world, SimConfig::with_seed(scenario.seed)).unwrap()
    }

    #[test]
    fn the_seed_draws_either_area_and_the_objects_follow() {
        let areas: Vec<String> = (0..40)
            .map(|seed| Exploration::new(seed).unwrap().target_area().to_owned())
            .collect();
        for area in AREAS {
            let n = areas.iter().filter(|a| *a == area).count();
            assert!((10..=30).contains(&n), "{area}: {n} of 40");
        }
        for seed in 0..40 {
            let e = Exploration::new(seed).unwrap();
            let target = e.world().object("target").unwrap().position;
            let decoy = e.world().object("decoy").unwrap().position;
            assert!(e.world().area(e.target_area()).unwrap().contains(&target));
            assert!(!e.world().area(e.target_area()).unwrap().contains(&decoy));
            assert!(
                e.knowledge().map.objects.is_empty(),
                "no object is revealed"
            );
        }
        assert_eq!(
            Exploration::new(3).unwrap().target_area,
            Exploration::new(3).unwrap().target_area
        );
    }

    #[test]
    fn only_the_right_declaration_at_the_target_succeeds() {
        let mut e = Exploration::new(0).unwrap();
        let right = e.target_area().to_owned();
        let wrong = AREAS.iter().find(|a| **a != right).unwrap().to_string();
        let target = e.world().object("target").unwrap().position;
        let decoy = e.world().object("decoy").unwrap().position;
        e.observe(&sim_at(&e, target + nalgebra::Vector2::new(0.4, 0.0)));
        assert_eq!(e.judge(Some(&Claim::Area(right.clone()))).reason, None);
        let j = e.judge(Some(&Claim::Area(wrong.clone())));
        assert!(j.reason.unwrap().contains("declared"));
        assert_eq!(j.metrics["declared_area"], wrong.as_str());
        assert!(e.judge(Some(&Claim::Done)).reason.is_some());
        e.observe(&sim_at(&e, decoy + nalgebra::Vector2::new(0.4, 0.0)));
        let j = e.judge(Some(&Claim::Area(right.clone())));
        assert_eq!(j.reason.as_deref(), Some("ended at the decoy"));
        e.observe(&sim_at(
            &e,
            World::builtin("t3").unwrap().robot_start.position,
        ));
        let j = e.judge(Some(&Claim::Area(right)));
        assert!(
            j.reason.unwrap().contains("from the target"),
            "{:?}",
            j.metrics
        );
    }
}
