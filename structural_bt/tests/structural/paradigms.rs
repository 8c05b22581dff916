//! The five paradigms (paper Algorithms 1-5) on toy domains that need no simulator.

use std::cell::RefCell;
use std::collections::{HashMap, HashSet, VecDeque};
use std::rc::Rc;

use classical_bt::{NodeSpec, Status, Tree, TreeDocument};
use structural_bt::compose::{handling, plan_act_sense, sense_act, sense_plan};
use structural_bt::paradigms::{
    hierarchical, hybrid, offline_probabilistic, online_probabilistic, reactive,
};
use structural_bt::{
    Act, Actor, ContingentPlan, Framework, NextOperator, Operator, Planner, Sensor, SequentialPlan,
};

use crate::toy::{ListPlanner, Log, entries, log};

type Cell = (i32, i32);

/// A 5 x 5 grid with walls, a robot and, sometimes, a person next to it.
#[derive(Debug, Default)]
struct Grid {
    robot: Cell,
    goal: Cell,
    walls: HashSet<Cell>,
    person: bool,
}

type World = Rc<RefCell<Grid>>;

/// Move the robot by one cell.
#[derive(Clone, Debug, PartialEq)]
struct Step(i32, i32);

impl Operator for Step {
    fn name(&self) -> &str {
        "step"
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Problem {
    start: Cell,
    goal: Cell,
    walls: HashSet<Cell>,
}

struct MapSensor(World);

impl Sensor for MapSensor {
    type Input = ();
    type Output = Problem;

    fn sense(&mut self, _: &()) -> Result<Problem, String> {
        let g = self.0.borrow();
        Ok(Problem {
            start: g.robot,
            goal: g.goal,
            walls: g.walls.clone(),
        })
    }
}

/// Breadth-first search over the 4-connected grid; logs the start it planned from.
struct Bfs(Log);

impl Planner for Bfs {
    type Problem = Problem;
    type Plan = SequentialPlan<Step>;

    fn plan(&mut self, p: &Problem) -> Result<Self::Plan, String> {
        self.0.borrow_mut().push(format!("plan from {:?}", p.start));
        let mut came: HashMap<Cell, Cell> = HashMap::new();
        let mut queue = VecDeque::from([p.start]);
        while let Some(c) = queue.pop_front() {
            if c == p.goal {
                let mut steps = Vec::new();
                let mut at = c;
                while at != p.start {
                    let from = came[&at];
                    steps.push(Step(at.0 - from.0, at.1 - from.1));
                    at = from;
                }
                steps.reverse();
                return Ok(SequentialPlan::new(steps));
            }
            for (dx, dy) in [(1, 0), (0, 1), (-1, 0), (0, -1)] {
                let n = (c.0 + dx, c.1 + dy);
                let inside = (0..5).contains(&n.0) && (0..5).contains(&n.1);
                if inside && !p.walls.contains(&n) && n != p.start && !came.contains_key(&n) {
                    came.insert(n, c);
                    queue.push_back(n);
                }
            }
        }
        Err(format!("no path from {:?} to {:?}", p.start, p.goal))
    }
}

/// Moves one cell in two ticks; logs halts.
struct Stepper(World, Log);

impl Actor for Stepper {
    type Operator = Step;

    fn start(&mut self, _: &Step) -> Act {
        Act::Running
    }

    fn resume(&mut self, step: &Step) -> Act {
        let mut g = self.0.borrow_mut();
        let next = (g.robot.0 + step.0, g.robot.1 + step.1);
        if g.walls.contains(&next) {
            return Act::Failure(format!("wall at {next:?}"));
        }
        g.robot = next;
        Act::Success
    }

    fn halt(&mut self) {
        self.1.borrow_mut().push("halt step".to_owned());
    }
}

fn run(tree: &mut Tree, max_ticks: usize, mut between: impl FnMut(usize)) -> (Status, usize) {
    for tick in 1..=max_ticks {
        let status = tree.tick_once().unwrap();
        if status != Status::Running {
            return (status, tick);
        }
        between(tick);
    }
    (Status::Running, max_ticks)
}

fn grid_framework(world: &World, log: &Log) -> Framework {
    let mut fw = Framework::new();
    let (w1, w2, l1, l2) = (world.clone(), world.clone(), log.clone(), log.clone());
    fw.sensor("SenseMap", move || MapSensor(w1.clone()))
        .planner("PlanPath", move || Bfs(l1.clone()))
        .actor("Move", move || Stepper(w2.clone(), l2.clone()))
        .plan_act_sense::<SequentialPlan<Step>>("FollowPath");
    fw
}

fn walled_world() -> World {
    let walls = [(1, 0), (1, 1), (1, 2), (1, 3)].into_iter().collect();
    Rc::new(RefCell::new(Grid {
        goal: (2, 0),
        walls,
        ..Grid::default()
    }))
}

fn deliberation() -> (NodeSpec, NodeSpec) {
    let sp = sense_plan(NodeSpec::new("SenseMap"), NodeSpec::new("PlanPath"), "path");
    let pa = plan_act_sense(
        "FollowPath",
        "path",
        [handling(NodeSpec::new("Move"), &["step"])],
    );
    (sp, pa)
}

#[test]
fn hierarchical_plans_once_around_the_wall_and_follows_the_path() {
    let (world, log) = (walled_world(), log());
    let fw = grid_framework(&world, &log);
    let (sp, pa) = deliberation();
    let mut tree = fw
        .build(TreeDocument::single("T", hierarchical(sp, pa)))
        .unwrap();
    let (status, ticks) = run(&mut tree, 100, |_| {});
    assert_eq!(status, Status::Success);
    assert_eq!(world.borrow().robot, (2, 0));
    // around the wall: 4 up, 2 right, 4 down = 10 steps of 2 ticks
    assert_eq!(ticks, 20);
    assert_eq!(entries(&log), ["plan from (0, 0)"]);
}

#[test]
fn hybrid_reaction_terminates_only_the_running_step_and_the_plan_resumes() {
    let (world, log) = (walled_world(), log());
    let mut fw = grid_framework(&world, &log);
    let (w1, w2, l1) = (world.clone(), world.clone(), log.clone());
    fw.condition("PersonNear", move || PersonNear(w1.clone()))
        .actor("Wait", move || WaitUntilGone(w2.clone(), l1.clone(), 0));
    let (sp, pa) = deliberation();
    let layer = [sense_act(
        NodeSpec::new("PersonNear"),
        NodeSpec::new("Wait"),
    )];
    let mut tree = fw
        .build(TreeDocument::single("T", hybrid(layer, sp, pa)))
        .unwrap();
    // a person appears after 5 ticks, in the middle of the third step; in the tick the
    // reaction starts, the reaction is ticked first and the running step is halted after
    // it (ReactiveFallback's order)
    let (status, ticks) = run(&mut tree, 100, |tick| {
        if tick == 5 {
            world.borrow_mut().person = true;
        }
    });
    assert_eq!(status, Status::Success);
    assert_eq!(world.borrow().robot, (2, 0));
    // planned once (Algorithm 3): no sensing and planning again after the reaction
    assert_eq!(
        entries(&log),
        ["plan from (0, 0)", "wait", "halt step", "wait", "wait"]
    );
    // 5 ticks, 3 of waiting, then the interrupted third step and the 7 after it, each of
    // 2 ticks (the third starts anew in the tick the person is seen gone)
    assert_eq!(ticks, 5 + 3 + 16);
}

/// What the order test's actors did, and the last command on the shared actuator.
#[derive(Debug, Default)]
struct Base {
    events: Vec<String>,
    command: String,
}

type Shared = Rc<RefCell<Base>>;

/// Commands `name` on every tick; its halt commands `stop` if `stops_on_halt` (the race),
/// else only logs (the pattern: a halt releases, it does not command).
struct Commanding {
    base: Shared,
    name: &'static str,
    stops_on_halt: bool,
}

impl Actor for Commanding {
    type Operator = String;

    fn start(&mut self, _: &String) -> Act {
        let mut base = self.base.borrow_mut();
        base.events.push(format!("{} start", self.name));
        base.command = self.name.to_owned();
        Act::Running
    }

    fn resume(&mut self, _: &String) -> Act {
        self.base.borrow_mut().command = self.name.to_owned();
        Act::Running
    }

    fn halt(&mut self) {
        let mut base = self.base.borrow_mut();
        base.events.push(format!("{} halt", self.name));
        if self.stops_on_halt {
            base.command = "stop".to_owned();
        }
    }
}

struct Obstacle(Rc<RefCell<bool>>);

impl Sensor for Obstacle {
    type Input = ();
    type Output = Option<String>;

    fn sense(&mut self, _: &()) -> Result<Option<String>, String> {
        Ok(self.0.borrow().then(|| "evade".to_owned()))
    }
}

struct OneStep;

impl Sensor for OneStep {
    type Input = ();
    type Output = Vec<String>;

    fn sense(&mut self, _: &()) -> Result<Vec<String>, String> {
        Ok(vec!["drive".to_owned()])
    }
}

/// A hybrid tree whose plan drives and whose one reaction evades an obstacle.
fn drive_and_evade(stops_on_halt: bool) -> (Tree, Shared, Rc<RefCell<bool>>) {
    let base = Shared::default();
    let obstacle = Rc::new(RefCell::new(false));
    let mut fw = Framework::new();
    let (b1, b2, o) = (base.clone(), base.clone(), obstacle.clone());
    fw.sensor("Goal", || OneStep)
        .planner("Plan", || ListPlanner { log: log() })
        .condition("ObstacleNear", move || Obstacle(o.clone()))
        .actor("Evade", move || Commanding {
            base: b1.clone(),
            name: "evade",
            stops_on_halt,
        })
        .actor("Drive", move || Commanding {
            base: b2.clone(),
            name: "drive",
            stops_on_halt,
        })
        .plan_act_sense::<SequentialPlan<String>>("Execute");
    let sp = sense_plan(NodeSpec::new("Goal"), NodeSpec::new("Plan"), "plan");
    let pa = plan_act_sense(
        "Execute",
        "plan",
        [handling(NodeSpec::new("Drive"), &["drive"])],
    );
    let layer = [sense_act(
        NodeSpec::new("ObstacleNear"),
        NodeSpec::new("Evade"),
    )];
    let tree = fw
        .build(TreeDocument::single("T", hybrid(layer, sp, pa)))
        .unwrap();
    (tree, base, obstacle)
}

#[test]
fn in_the_tick_a_reaction_starts_the_preempted_actor_is_halted_after_its_first_command() {
    for stops_on_halt in [true, false] {
        let (mut tree, base, obstacle) = drive_and_evade(stops_on_halt);
        tree.tick_once().unwrap();
        *obstacle.borrow_mut() = true;
        tree.tick_once().unwrap();
        assert_eq!(
            base.borrow().events,
            ["drive start", "evade start", "drive halt"]
        );
        // a halt that commands undoes the reaction's first command; one that releases
        // leaves it
        let last = if stops_on_halt { "stop" } else { "evade" };
        assert_eq!(base.borrow().command, last);
        tree.tick_once().unwrap();
        assert_eq!(base.borrow().command, "evade");
        // the condition no longer holds: the reaction is halted first, then the
        // interrupted operator starts anew, in the same tick
        *obstacle.borrow_mut() = false;
        tree.tick_once().unwrap();
        assert_eq!(base.borrow().events[3..], ["evade halt", "drive start"]);
        assert_eq!(base.borrow().command, "drive");
    }
}

struct PersonNear(World);

impl Sensor for PersonNear {
    type Input = ();
    type Output = Option<String>;

    fn sense(&mut self, _: &()) -> Result<Option<String>, String> {
        Ok(self.0.borrow().person.then(|| "wait".to_owned()))
    }
}

/// Waits three ticks, then the person has gone.
struct WaitUntilGone(World, Log, usize);

impl Actor for WaitUntilGone {
    type Operator = String;

    fn start(&mut self, operator: &String) -> Act {
        self.2 = 0;
        self.resume(operator)
    }

    fn resume(&mut self, operator: &String) -> Act {
        self.1.borrow_mut().push(operator.clone());
        self.2 += 1;
        if self.2 == 3 {
            self.0.borrow_mut().person = false;
            return Act::Success;
        }
        Act::Running
    }
}

/// A corridor robot: position, heading, battery.
#[derive(Debug)]
struct Corridor {
    x: i32,
    heading: i32,
    battery: i32,
}

/// A reactive rule: the reaction it picks when its condition holds.
type RuleFn = fn(&Corridor) -> Option<&'static str>;

/// Senses the corridor and applies a rule.
struct Rule(Rc<RefCell<Corridor>>, RuleFn);

impl Sensor for Rule {
    type Input = ();
    type Output = Option<String>;

    fn sense(&mut self, _: &()) -> Result<Option<String>, String> {
        Ok((self.1)(&self.0.borrow()).map(str::to_owned))
    }
}

/// Executes corridor reactions: `forward` (uses battery when it starts, moves on its second
/// tick), `turn` (at once), `recharge` (two ticks).
struct Motor(Rc<RefCell<Corridor>>, Log);

impl Actor for Motor {
    type Operator = String;

    fn start(&mut self, operator: &String) -> Act {
        self.1.borrow_mut().push(format!("start {operator}"));
        let mut c = self.0.borrow_mut();
        match operator.as_str() {
            "turn" => {
                c.heading = -c.heading;
                return Act::Success;
            }
            "forward" => c.battery -= 1,
            _ => {}
        }
        Act::Running
    }

    fn resume(&mut self, operator: &String) -> Act {
        let mut c = self.0.borrow_mut();
        match operator.as_str() {
            "forward" => c.x += c.heading,
            _ => c.battery = 3,
        }
        Act::Success
    }

    fn halt(&mut self) {
        self.1.borrow_mut().push("halt".to_owned());
    }
}

#[test]
fn reactive_rules_are_prioritized_and_preempt_lower_ones() {
    let corridor = Rc::new(RefCell::new(Corridor {
        x: 0,
        heading: 1,
        battery: 3,
    }));
    let log = log();
    let mut fw = Framework::new();
    let rules: [(&str, RuleFn); 3] = [
        ("LowBattery", |c| (c.battery <= 0).then_some("recharge")),
        ("WallAhead", |c| {
            (c.x + c.heading).abs().gt(&2).then_some("turn")
        }),
        ("Free", |_| Some("forward")),
    ];
    for (id, rule) in rules {
        let c = corridor.clone();
        fw.condition(id, move || Rule(c.clone(), rule));
    }
    let (c, l) = (corridor.clone(), log.clone());
    fw.actor("Motor", move || Motor(c.clone(), l.clone()));
    let pipelines = ["LowBattery", "WallAhead", "Free"]
        .map(|id| sense_act(NodeSpec::new(id), NodeSpec::new("Motor")));
    let mut tree = fw
        .build(TreeDocument::single("T", reactive(pipelines)))
        .unwrap();
    let mut positions = Vec::new();
    for _ in 0..10 {
        tree.tick_once().unwrap();
        positions.push(corridor.borrow().x);
    }
    // forward, forward, then the wall rule turns it; the battery runs out as the third
    // step starts, and recharging preempts it: the running step is halted
    assert_eq!(positions, [0, 1, 1, 2, 2, 2, 2, 2, 2, 1]);
    assert_eq!(
        entries(&log),
        [
            "start forward",
            "start forward",
            "start turn",
            "start forward",
            "start recharge",
            "halt",
            "start forward",
        ]
    );
}

/// Exploration operators: look into an area (sensing) or go to it (actuating).
#[derive(Clone, Debug, PartialEq)]
enum Explore {
    Look(usize),
    Go(usize),
}

impl Operator for Explore {
    fn name(&self) -> &str {
        match self {
            Explore::Look(_) => "look",
            Explore::Go(_) => "go",
        }
    }
}

/// Where the target is, and where the robot went.
#[derive(Debug, Default)]
struct Areas {
    target: usize,
    robot: Option<usize>,
}

struct CountAreas;

impl Sensor for CountAreas {
    type Input = ();
    type Output = usize;

    fn sense(&mut self, _: &()) -> Result<usize, String> {
        Ok(2)
    }
}

/// look(0): seen -> go(0), not seen -> go(1).
struct TwoBranchPolicy;

impl Planner for TwoBranchPolicy {
    type Problem = usize;
    type Plan = ContingentPlan<Explore, bool>;

    fn plan(&mut self, areas: &usize) -> Result<Self::Plan, String> {
        let mut plan = ContingentPlan::new();
        let look = plan.add(Explore::Look(0));
        let here = plan.add(Explore::Go(0));
        let there = plan.add(Explore::Go(areas - 1));
        plan.on(look, true, here).on(look, false, there);
        Ok(plan)
    }
}

struct LookInto(Rc<RefCell<Areas>>, Log);

impl Sensor for LookInto {
    type Input = Explore;
    type Output = bool;

    fn sense(&mut self, op: &Explore) -> Result<bool, String> {
        self.1.borrow_mut().push(format!("{op:?}"));
        match op {
            Explore::Look(area) => Ok(self.0.borrow().target == *area),
            Explore::Go(_) => Err("cannot look by going".to_owned()),
        }
    }
}

struct GoTo(Rc<RefCell<Areas>>, Log);

impl Actor for GoTo {
    type Operator = Explore;

    fn resume(&mut self, op: &Explore) -> Act {
        self.1.borrow_mut().push(format!("{op:?}"));
        match op {
            Explore::Go(area) => {
                self.0.borrow_mut().robot = Some(*area);
                Act::Success
            }
            Explore::Look(_) => Act::Failure("cannot go by looking".to_owned()),
        }
    }
}

#[test]
fn offline_probabilistic_executes_the_branch_the_observation_selects() {
    for target in [0, 1] {
        let areas = Rc::new(RefCell::new(Areas {
            target,
            robot: None,
        }));
        let log = log();
        let mut fw = Framework::new();
        let (a1, a2, l1, l2) = (areas.clone(), areas.clone(), log.clone(), log.clone());
        fw.sensor("CountAreas", || CountAreas)
            .planner("Policy", || TwoBranchPolicy)
            .sensor("Look", move || LookInto(a1.clone(), l1.clone()))
            .actor("Go", move || GoTo(a2.clone(), l2.clone()))
            .plan_act_sense::<ContingentPlan<Explore, bool>>("Explore");
        let sp = sense_plan(
            NodeSpec::new("CountAreas"),
            NodeSpec::new("Policy"),
            "policy",
        );
        let pas = plan_act_sense(
            "Explore",
            "policy",
            [
                handling(NodeSpec::new("Go"), &["go"]),
                handling(NodeSpec::new("Look"), &["look"]),
            ],
        );
        let root = offline_probabilistic(sp, pas);
        let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
        let (status, ticks) = run(&mut tree, 10, |_| {});
        assert_eq!((status, ticks), (Status::Success, 2));
        assert_eq!(areas.borrow().robot, Some(target));
        assert_eq!(
            entries(&log),
            ["Look(0)".to_owned(), format!("Go({target})")]
        );
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Hear {
    Left,
    Right,
}

/// The Tiger problem's policy for a listening accuracy: listen until two agreeing
/// observations, open the other door, and start over (a cyclic policy graph).
struct TigerPolicy;

impl Planner for TigerPolicy {
    type Problem = f64;
    type Plan = ContingentPlan<String, Hear>;

    fn plan(&mut self, accuracy: &f64) -> Result<Self::Plan, String> {
        if *accuracy <= 0.5 {
            return Err("listening is useless".to_owned());
        }
        let mut plan = ContingentPlan::new();
        let root = plan.add("listen".to_owned());
        let heard_left = plan.add("listen".to_owned());
        let heard_right = plan.add("listen".to_owned());
        let open_right = plan.add("open-right".to_owned());
        let open_left = plan.add("open-left".to_owned());
        plan.on(root, Hear::Left, heard_left)
            .on(root, Hear::Right, heard_right);
        plan.on(heard_left, Hear::Left, open_right)
            .on(heard_left, Hear::Right, root);
        plan.on(heard_right, Hear::Right, open_left)
            .on(heard_right, Hear::Left, root);
        plan.then(open_right, root).then(open_left, root);
        Ok(plan)
    }
}

struct Accuracy;

impl Sensor for Accuracy {
    type Input = ();
    type Output = f64;

    fn sense(&mut self, _: &()) -> Result<f64, String> {
        Ok(0.85)
    }
}

struct Listen(VecDeque<Hear>, Log);

impl Sensor for Listen {
    type Input = String;
    type Output = Hear;

    fn sense(&mut self, _: &String) -> Result<Hear, String> {
        let heard = self.0.pop_front().ok_or("the script has ended")?;
        self.1.borrow_mut().push(format!("listen {heard:?}"));
        Ok(heard)
    }
}

struct Door(Log);

impl Actor for Door {
    type Operator = String;

    fn resume(&mut self, door: &String) -> Act {
        self.0.borrow_mut().push(door.clone());
        Act::Success
    }
}

#[test]
fn a_cyclic_tiger_policy_runs_for_several_rounds() {
    use Hear::{Left as L, Right as R};
    let log = log();
    let mut fw = Framework::new();
    let (l1, l2) = (log.clone(), log.clone());
    let heard = [L, L, R, R, L, R, L, L];
    fw.sensor("Accuracy", || Accuracy)
        .planner("Tiger", || TigerPolicy)
        .sensor("Listen", move || Listen(heard.into(), l1.clone()))
        .actor("Door", move || Door(l2.clone()))
        .plan_act_sense::<ContingentPlan<String, Hear>>("Execute");
    let sp = sense_plan(NodeSpec::new("Accuracy"), NodeSpec::new("Tiger"), "policy");
    let pas = plan_act_sense(
        "Execute",
        "policy",
        [
            handling(NodeSpec::new("Listen"), &["listen"]),
            handling(NodeSpec::new("Door"), &["open-left", "open-right"]),
        ],
    );
    let mut tree = fw
        .build(TreeDocument::single("T", offline_probabilistic(sp, pas)))
        .unwrap();
    for _ in 0..11 {
        assert_eq!(tree.tick_once().unwrap(), Status::Running);
    }
    assert_eq!(
        entries(&log),
        [
            "listen Left",
            "listen Left",
            "open-right",
            "listen Right",
            "listen Right",
            "open-left",
            "listen Left",
            "listen Right",
            "listen Left",
            "listen Left",
            "open-right",
        ]
    );
    // the policy is back at its root: the next listen finds the script ended
    let status = tree.tick_once().unwrap();
    assert_eq!(status, Status::Failure);
}

/// A robot on a line that slips (does not move) on its second move.
#[derive(Debug, Default)]
struct Line {
    x: i32,
    goal: i32,
    moves: usize,
}

struct Where(Rc<RefCell<Line>>);

impl Sensor for Where {
    type Input = ();
    type Output = (i32, i32);

    fn sense(&mut self, _: &()) -> Result<(i32, i32), String> {
        let line = self.0.borrow();
        Ok((line.x, line.goal))
    }
}

struct AtGoal(Rc<RefCell<Line>>);

impl Sensor for AtGoal {
    type Input = ();
    type Output = Option<()>;

    fn sense(&mut self, _: &()) -> Result<Option<()>, String> {
        let line = self.0.borrow();
        Ok((line.x == line.goal).then_some(()))
    }
}

/// One-step lookahead: the move that brings the robot closest to the goal.
struct Lookahead(Log);

impl Planner for Lookahead {
    type Problem = (i32, i32);
    type Plan = NextOperator<String>;

    fn plan(&mut self, &(x, goal): &(i32, i32)) -> Result<Self::Plan, String> {
        self.0.borrow_mut().push(format!("plan at {x}"));
        let best = [("left", -1), ("right", 1)]
            .into_iter()
            .min_by_key(|(_, d)| (x + d - goal).abs())
            .map(|(name, _)| name.to_owned());
        best.map(NextOperator).ok_or_else(|| "no move".to_owned())
    }
}

struct Drive(Rc<RefCell<Line>>);

impl Actor for Drive {
    type Operator = String;

    fn start(&mut self, _: &String) -> Act {
        Act::Running
    }

    fn resume(&mut self, dir: &String) -> Act {
        let mut line = self.0.borrow_mut();
        line.moves += 1;
        if line.moves != 2 {
            line.x += if dir == "left" { -1 } else { 1 };
        }
        Act::Success
    }
}

#[test]
fn online_probabilistic_senses_plans_one_step_and_acts_until_the_goal_holds() {
    let line = Rc::new(RefCell::new(Line {
        goal: 3,
        ..Line::default()
    }));
    let log = log();
    let mut fw = Framework::new();
    let (w1, w2, w3, l) = (line.clone(), line.clone(), line.clone(), log.clone());
    fw.sensor("Where", move || Where(w1.clone()))
        .condition("AtGoal", move || AtGoal(w2.clone()))
        .planner("Lookahead", move || Lookahead(l.clone()))
        .actor("Drive", move || Drive(w3.clone()))
        .plan_act_sense::<NextOperator<String>>("Do");
    let sp = sense_plan(NodeSpec::new("Where"), NodeSpec::new("Lookahead"), "next");
    let pa = plan_act_sense(
        "Do",
        "next",
        [handling(NodeSpec::new("Drive"), &["left", "right"])],
    );
    let root = online_probabilistic(NodeSpec::new("AtGoal"), sp, pa);
    let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
    let (status, ticks) = run(&mut tree, 50, |_| {});
    assert_eq!(status, Status::Success);
    assert_eq!(line.borrow().x, 3);
    // the slip costs one more sense-plan-act cycle, each of two ticks
    assert_eq!(
        entries(&log),
        ["plan at 0", "plan at 1", "plan at 1", "plan at 2"]
    );
    assert_eq!(ticks, 4 * 2 + 1);
}
