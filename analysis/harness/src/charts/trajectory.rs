//! The trajectory plot of a task: its seeded world (drawn by `sim::plot::draw_world`:
//! walls, areas, objects, the robot's start) with the robot's ground-truth path of one
//! episode per approach, all on the same seed, and the target's and moving obstacles' paths.

use std::path::Path;

use anyhow::bail;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use sim::plot::{DrawResult, ROBOT_COLOUR, draw_world, plot_size};
use sim::{Trace, World};
use tasks::{Approach, TaskId};

use super::{Chart, Figure, Swatch, approach_colour, check_unique, legend, task_label, write};

/// One approach's episode.
#[derive(Debug, Clone, Copy)]
pub struct TrajectoryEpisode<'a> {
    /// The approach that ran it.
    pub approach: Approach,
    /// Whether the scenario judged it a success.
    pub success: bool,
    /// The simulated seconds it lasted.
    pub sim_time: f64,
    /// Its ground-truth trace (`RunResult::trace` of a run with `RunOptions::trace`).
    pub trace: &'a Trace,
}

/// One episode per approach of a task on one seed.
#[derive(Debug, Clone)]
pub struct TrajectoryPlot<'a> {
    /// The task or variant of a task.
    pub task: TaskId,
    /// The seed all the episodes ran with.
    pub seed: u64,
    /// The seeded world they ran in (`RunResult::world`, the same for every approach on a
    /// seed).
    pub world: &'a World,
    /// At most one episode per approach, in any order.
    pub episodes: Vec<TrajectoryEpisode<'a>>,
}

/// Draws `plot` to `<stem>.svg` and `<stem>.png`: each approach's robot path in its colour
/// (drawn widest first, so paths that coincide stay visible), the target's path dashed in
/// the colour of the episode it fled from, obstacles' paths faint red, collisions as
/// crosses, and a legend with each episode's outcome below the map.
pub fn trajectories(plot: &TrajectoryPlot<'_>, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "trajectory";
    if plot.episodes.is_empty() {
        bail!(
            "{WHAT} chart: {} seed {} has no episodes to draw",
            plot.task,
            plot.seed
        );
    }
    check_unique(WHAT, plot.episodes.iter().map(|e| e.approach))?;
    if let Some(e) = plot.episodes.iter().find(|e| e.trace.robot.is_empty()) {
        bail!(
            "{WHAT} chart: the {} {} episode's trace has no robot positions",
            plot.task,
            e.approach
        );
    }
    let mut episodes = plot.episodes.clone();
    episodes.sort_by_key(|e| e.approach);
    write(WHAT, &Paths { plot, episodes }, stem)
}

/// The plot's title: the task, or the task and the variant, and the seed.
fn title(task: TaskId, seed: u64) -> String {
    let task = match task {
        TaskId::Task(task) => task_label(task).to_owned(),
        TaskId::Variant(v) => format!("{} ({} variant)", task_label(v.task()), v.name()),
    };
    format!("{task}: one episode per approach, seed {seed}")
}

/// A checked plot, its episodes in the approaches' order.
struct Paths<'a> {
    plot: &'a TrajectoryPlot<'a>,
    episodes: Vec<TrajectoryEpisode<'a>>,
}

const LEGEND_HEIGHT: u32 = 56;
/// The colour of collisions.
const OBSTACLE: RGBColor = RGBColor(200, 30, 30);
/// The colour of moving obstacles' paths (the collision red, faded).
const OBSTACLE_PATH: RGBColor = RGBColor(228, 142, 142);

impl Paths<'_> {
    fn legend_entries(&self) -> Vec<(String, Swatch)> {
        let k = self.episodes.len();
        let mut entries: Vec<(String, Swatch)> = self
            .episodes
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let collisions = e.trace.collisions.len();
                (
                    format!(
                        "{}: {}, {:.0} s{}",
                        e.approach,
                        if e.success { "success" } else { "failure" },
                        e.sim_time,
                        match collisions {
                            0 => String::new(),
                            1 => ", 1 collision".to_owned(),
                            n => format!(", {n} collisions"),
                        }
                    ),
                    Swatch::Line(approach_colour(e.approach), width(i, k)),
                )
            })
            .collect();
        entries.push(("robot's start".to_owned(), Swatch::Ring(ROBOT_COLOUR)));
        if self.episodes.iter().any(|e| !e.trace.target.is_empty()) {
            entries.push((
                "target's path".to_owned(),
                Swatch::Dashed(RGBColor(90, 90, 90)),
            ));
        }
        if self.episodes.iter().any(|e| !e.trace.obstacles.is_empty()) {
            entries.push((
                "moving obstacles".to_owned(),
                Swatch::Line(OBSTACLE_PATH, 1),
            ));
        }
        if self.episodes.iter().any(|e| !e.trace.collisions.is_empty()) {
            entries.push(("collision".to_owned(), Swatch::Cross(OBSTACLE)));
        }
        entries
    }
}

/// The stroke width of episode `i` of `k`: the first widest, the last 2 pixels.
fn width(i: usize, k: usize) -> u32 {
    2 + 2 * (k - 1 - i) as u32
}

impl Chart for Paths<'_> {
    fn size(&self) -> (u32, u32) {
        let (w, h) = plot_size(self.plot.world);
        (w, h + LEGEND_HEIGHT)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        let (map, below) = root.split_vertically(plot_size(self.plot.world).1);
        below.fill(&WHITE)?;
        let mut chart = draw_world(
            &map,
            self.plot.world,
            &title(self.plot.task, self.plot.seed),
        )?;
        let obstacles = self
            .episodes
            .iter()
            .map(|e| &e.trace.obstacles)
            .max_by_key(|o| o.iter().map(Vec::len).sum::<usize>())
            .expect("episodes were checked");
        for path in obstacles {
            chart.draw_series(std::iter::once(PathElement::new(
                path.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                OBSTACLE_PATH.stroke_width(1),
            )))?;
        }
        let k = self.episodes.len();
        for (i, e) in self.episodes.iter().enumerate() {
            let colour = approach_colour(e.approach);
            if !e.trace.target.is_empty() {
                chart.draw_series(std::iter::once(DashedPathElement::new(
                    e.trace
                        .target
                        .iter()
                        .map(|p| (p.x, p.y))
                        .collect::<Vec<_>>(),
                    6,
                    4,
                    colour.stroke_width(2),
                )))?;
            }
            chart.draw_series(std::iter::once(PathElement::new(
                e.trace.robot.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                colour.stroke_width(width(i, k)),
            )))?;
        }
        for e in &self.episodes {
            chart.draw_series(
                e.trace
                    .collisions
                    .iter()
                    .map(|p| Cross::new((p.x, p.y), 7, OBSTACLE.stroke_width(2))),
            )?;
        }
        legend(&below, &self.legend_entries())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Point2;

    use super::super::testing::{rejected, renders};
    use super::*;
    use tasks::{Task, Variant};

    #[test]
    fn a_variants_title_names_its_task_and_the_variant() {
        let online = TaskId::Variant(Variant::Online);
        assert_eq!(
            title(online, 0),
            "t3 exploration (online variant): one episode per approach, seed 0"
        );
    }

    fn trace(points: &[(f64, f64)], collisions: usize) -> Trace {
        let robot: Vec<Point2<f64>> = points.iter().map(|&(x, y)| Point2::new(x, y)).collect();
        Trace {
            collisions: robot.iter().take(collisions).copied().collect(),
            robot,
            ..Trace::default()
        }
    }

    #[test]
    fn episodes_render_on_the_world_and_byte_stable() {
        let world = World::builtin("t1").unwrap();
        let corridor = [(1.5, 7.5), (10.0, 7.5), (10.0, 12.0)];
        let mut chased = trace(&[(1.5, 7.5), (17.0, 7.5), (17.0, 3.0)], 1);
        chased.target = trace(&[(16.0, 3.0), (18.0, 1.0)], 0).robot;
        chased.obstacles = vec![trace(&[(5.0, 2.0), (5.0, 5.0), (8.0, 5.0)], 0).robot];
        let traces = [trace(&corridor, 0), trace(&corridor, 0), chased];
        let plot = TrajectoryPlot {
            task: TaskId::Task(Task::T1),
            seed: 3,
            world: &world,
            episodes: Approach::ALL
                .into_iter()
                .zip(&traces)
                .rev()
                .map(|(approach, trace)| TrajectoryEpisode {
                    approach,
                    success: approach != Approach::StructuralBt,
                    sim_time: 61.26,
                    trace,
                })
                .collect(),
        };
        let (w, h) = plot_size(&world);
        let labels = [
            "t1 navigation: one episode per approach, seed 3",
            "topic-service: success, 61 s",
            "structural-bt: failure, 61 s, 1 collision",
            "collision",
            "robot's start",
            "target's path",
            "moving obstacles",
            &world.areas[0].name,
        ];
        renders("trajectory", (w, h + LEGEND_HEIGHT), &labels, |stem| {
            trajectories(&plot, stem)
        });
    }

    #[test]
    fn no_episodes_or_an_empty_trace_is_an_error() {
        let world = World::builtin("t1").unwrap();
        let empty = Trace::default();
        let mut plot = TrajectoryPlot {
            task: TaskId::Task(Task::T2),
            seed: 7,
            world: &world,
            episodes: Vec::new(),
        };
        let err = rejected("trajectory-none", |stem| trajectories(&plot, stem));
        assert_eq!(err, "trajectory chart: t2 seed 7 has no episodes to draw");
        plot.episodes.push(TrajectoryEpisode {
            approach: Approach::ClassicalBt,
            success: false,
            sim_time: 0.0,
            trace: &empty,
        });
        let err = rejected("trajectory-empty", |stem| trajectories(&plot, stem));
        assert!(
            err.contains("t2 classical-bt episode's trace has no robot"),
            "{err}"
        );
    }
}
