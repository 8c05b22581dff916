//! Task 2 in Structural-BT: the reactive paradigm, three S-A pipelines in priority order
//! (evade an obstacle the map does not explain, approach the recognized target, search the
//! floor). The task writes only the sensing conditions and the actors; the tree succeeds
//! only when the approach actor reaches the target (the other actors keep running).

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{Factory, NodeSpec, TreeDocument};
use nalgebra::Point2;
use planning::skills::command::VelocityCommand;
use planning::skills::coverage::Coverage;
use planning::skills::goal_seeking::{GoalSeeker, SeekStatus};
use planning::skills::hazard::{Hazard, HazardDetector};
use planning::skills::sighting::TargetSighting;
use planning::solvers::grid::OccupancyGrid;
use sim::Twist;
use structural_bt::compose::sense_act;
use structural_bt::paradigms::reactive;
use structural_bt::{Act, Actor, Framework, Sensor};

use super::domain;
use crate::common::scan::scan;
use crate::common::{grid, hazard};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

fn drive(robot: &Robot, cmd: VelocityCommand) {
    robot
        .borrow_mut()
        .command(Twist::new(cmd.linear, cmd.angular));
}

/// `ObstacleNear`: the laser sees an object the map does not explain nearby, or nothing.
struct ObstacleNear {
    robot: Robot,
    detector: HazardDetector,
}

impl Sensor for ObstacleNear {
    type Input = ();
    type Output = Option<Hazard>;

    fn sense(&mut self, _: &()) -> Result<Option<Hazard>, String> {
        let robot = self.robot.borrow();
        let scan = scan(robot.scan());
        Ok(self.detector.detect(&scan, &robot.pose().pose.isometry()))
    }
}

/// `Evade`: drives away from the hazard (stands still while blind); runs until preempted.
struct Evade {
    robot: Robot,
    log: EventLog,
}

impl Actor for Evade {
    type Operator = Hazard;

    fn resume(&mut self, hazard: &Hazard) -> Act {
        self.log.rule_holds(hazard::EVADE);
        let scan = scan(self.robot.borrow().scan());
        drive(&self.robot, hazard::evade(hazard, &scan));
        Act::Running
    }
}

/// `TargetSeen`: the camera's detections confirm the target; its estimated position.
struct TargetSeen {
    robot: Robot,
    sighting: TargetSighting,
}

impl Sensor for TargetSeen {
    type Input = ();
    type Output = Option<Point2<f64>>;

    fn sense(&mut self, _: &()) -> Result<Option<Point2<f64>>, String> {
        let robot = self.robot.borrow();
        let seen = domain::target_detections(robot.detections());
        let pose = robot.pose().pose.isometry();
        self.sighting.update(robot.time(), &pose, &seen);
        Ok(self.sighting.confirmed())
    }
}

/// `Approach`: drives to the target's estimated position; succeeds there.
struct Approach {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    seeker: GoalSeeker,
}

impl Actor for Approach {
    type Operator = Point2<f64>;

    fn resume(&mut self, target: &Point2<f64>) -> Act {
        self.log.rule_holds(domain::APPROACH);
        let pose = self.robot.borrow().pose().pose.isometry();
        match self.seeker.step(&self.grid, &pose, *target) {
            SeekStatus::Driving(cmd) => {
                drive(&self.robot, cmd);
                Act::Running
            }
            SeekStatus::Arrived => {
                drive(&self.robot, VelocityCommand::STOP);
                Act::Success
            }
            SeekStatus::Unreachable(reason) => Act::Failure(reason),
        }
    }

    fn halt(&mut self) {
        self.seeker.reset();
    }
}

/// `SearchGoal`: marks what the camera sees and picks the search wander's goal.
struct SearchGoal {
    robot: Robot,
    grid: Rc<OccupancyGrid>,
    coverage: Rc<RefCell<Coverage>>,
}

impl Sensor for SearchGoal {
    type Input = ();
    type Output = Option<Point2<f64>>;

    fn sense(&mut self, _: &()) -> Result<Option<Point2<f64>>, String> {
        let robot = self.robot.borrow();
        let pose = robot.pose().pose.isometry();
        let mut coverage = self.coverage.borrow_mut();
        coverage.observe(&pose);
        Ok(coverage.goal(&self.grid, &pose, robot.time()))
    }
}

/// `Search`: drives to the search goal; gives up goals it cannot reach; runs until
/// preempted.
struct Search {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    coverage: Rc<RefCell<Coverage>>,
    seeker: GoalSeeker,
}

impl Actor for Search {
    type Operator = Point2<f64>;

    fn resume(&mut self, goal: &Point2<f64>) -> Act {
        self.log.rule_holds(domain::SEARCH);
        let pose = self.robot.borrow().pose().pose.isometry();
        match self.seeker.step(&self.grid, &pose, *goal) {
            SeekStatus::Driving(cmd) => drive(&self.robot, cmd),
            SeekStatus::Arrived => drive(&self.robot, VelocityCommand::STOP),
            SeekStatus::Unreachable(_) => {
                self.coverage.borrow_mut().abandon_goal();
                drive(&self.robot, VelocityCommand::STOP);
            }
        }
        Act::Running
    }

    fn halt(&mut self) {
        self.seeker.reset();
    }
}

/// Registers the task's sensing conditions and actors, composes the reactive paradigm
/// and builds the tree.
pub fn build(setup: &TreeSetup) -> Result<TreeImplementation, String> {
    let TreeSetup {
        knowledge,
        robot,
        log,
        ..
    } = setup;
    let (map, params) = (&knowledge.map, &knowledge.params);
    let grid = Rc::new(grid::crowded(map, params.robot.radius).map_err(|e| e.to_string())?);
    let coverage = Rc::new(RefCell::new(
        domain::coverage(map, &grid, params, knowledge.seed).map_err(|e| e.to_string())?,
    ));
    let detector = hazard::hazard_detector(map, params);
    let (sighting, approach, search) = (
        domain::sighting(params),
        domain::approach_seeker(params),
        domain::search_seeker(params),
    );
    let failure = Rc::new(RefCell::new(None));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let mut framework = Framework::with_factory(factory);
    let (r1, r2, r3, r4, r5, r6) = (
        robot.clone(),
        robot.clone(),
        robot.clone(),
        robot.clone(),
        robot.clone(),
        robot.clone(),
    );
    let (g1, g2, c1, g3, c2) = (grid.clone(), grid.clone(), coverage.clone(), grid, coverage);
    let f = failure.clone();
    let (l1, l2, l3) = (log.clone(), log.clone(), log.clone());
    framework
        .condition("ObstacleNear", move || ObstacleNear {
            robot: r1.clone(),
            detector: detector.clone(),
        })
        .actor("Evade", move || Evade {
            robot: r2.clone(),
            log: l1.clone(),
        })
        .condition("TargetSeen", move || TargetSeen {
            robot: r3.clone(),
            sighting: sighting.clone(),
        })
        .actor("Approach", move || Approach {
            robot: r4.clone(),
            log: l2.clone(),
            grid: g1.clone(),
            seeker: approach.clone(),
        })
        .condition("SearchGoal", move || SearchGoal {
            robot: r5.clone(),
            grid: g2.clone(),
            coverage: c1.clone(),
        })
        .actor("Search", move || Search {
            robot: r6.clone(),
            log: l3.clone(),
            grid: g3.clone(),
            coverage: c2.clone(),
            seeker: search.clone(),
        })
        .on_failure(move |failure| *f.borrow_mut() = Some(failure.to_string()));
    let root = reactive([
        sense_act(NodeSpec::new("ObstacleNear"), NodeSpec::new("Evade")),
        sense_act(NodeSpec::new("TargetSeen"), NodeSpec::new("Approach")),
        sense_act(NodeSpec::new("SearchGoal"), NodeSpec::new("Search")),
    ]);
    let tree = framework
        .build(TreeDocument::single("Searching", root))
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Observed(failure),
        claim: Box::new(|_| Ok(Claim::Done)),
    })
}
