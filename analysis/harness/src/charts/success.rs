//! The success rate chart: per task and approach the share of successful episodes over the
//! seed set, as a bar with its confidence interval as a whisker and the count above it.

use std::path::Path;

use anyhow::bail;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::VPos;
use sim::plot::DrawResult;
use tasks::{Approach, Task};

use super::{
    Chart, Figure, Frame, Groups, SMALL, Swatch, approach_colour, centred, check_fraction,
    check_unique, pixel, write,
};

/// The episodes of one implementation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuccessPoint {
    /// The task.
    pub task: Task,
    /// The approach.
    pub approach: Approach,
    /// Successful episodes.
    pub successes: u32,
    /// Episodes run (more than zero, at least `successes`).
    pub episodes: u32,
    /// The interval's lower bound on the success rate (0 to 1, at most the rate).
    pub low: f64,
    /// The interval's upper bound (0 to 1, at least the rate).
    pub high: f64,
}

/// Success rates per task and approach.
#[derive(Debug, Clone, PartialEq)]
pub struct SuccessChart {
    /// The chart's title.
    pub title: String,
    /// What the whiskers are, for the legend (for example "95% Wilson interval").
    pub interval: String,
    /// At most one point per task and approach, in any order.
    pub points: Vec<SuccessPoint>,
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`: groups of bars per task, one bar per
/// approach, the interval a black whisker, "successes/episodes" above it.
pub fn success_rates(chart: &SuccessChart, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "success rate";
    if chart.points.is_empty() {
        bail!("{WHAT} chart: no points to draw");
    }
    check_unique(WHAT, chart.points.iter().map(|p| (p.task, p.approach)))?;
    for p in &chart.points {
        let name = format!("{} {}", p.task, p.approach);
        if p.episodes == 0 || p.successes > p.episodes {
            bail!(
                "{WHAT} chart: {name} has {} successes in {} episodes",
                p.successes,
                p.episodes
            );
        }
        check_fraction(WHAT, &format!("{name} low"), p.low)?;
        check_fraction(WHAT, &format!("{name} high"), p.high)?;
        let rate = rate(p);
        if p.low > rate || rate > p.high {
            bail!(
                "{WHAT} chart: {name}'s interval {}..{} does not hold its rate {rate}",
                p.low,
                p.high
            );
        }
    }
    write(WHAT, &Rates::new(chart), stem)
}

/// The point's rate, as the report computes it ([`crate::interval::rate`]).
fn rate(p: &SuccessPoint) -> f64 {
    crate::interval::rate(p.successes as usize, p.episodes as usize)
}

/// A checked chart.
struct Rates<'a> {
    chart: &'a SuccessChart,
    groups: Groups,
}

impl<'a> Rates<'a> {
    fn new(chart: &'a SuccessChart) -> Self {
        Rates {
            chart,
            groups: Groups::new(chart.points.iter().map(|p| (p.task, p.approach))),
        }
    }
}

impl Chart for Rates<'_> {
    fn size(&self) -> (u32, u32) {
        (self.groups.width(65), 600)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        let mut legend = self.groups.approach_legend();
        legend.push((self.chart.interval.clone(), Swatch::Whisker));
        let frame = Frame {
            title: &self.chart.title,
            legend,
            y: 0.0..1.1,
            y_desc: "successful episodes",
            y_labels: 12,
            y_format: &|v| format!("{:.0}%", v * 100.0),
            below: 8,
        };
        self.groups.draw(root, frame, |plot, chart| {
            let count_style = centred(plot, SMALL, VPos::Bottom);
            for p in &self.chart.points {
                let (left, right) = self.groups.span(p.task, p.approach);
                let centre = (left + right) / 2.0;
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(left, 0.0), (right, rate(p))],
                    approach_colour(p.approach).filled(),
                )))?;
                let (x, low) = pixel(plot, chart, (centre, p.low));
                let (_, high) = pixel(plot, chart, (centre, p.high));
                plot.draw(&PathElement::new(
                    vec![(x, low), (x, high)],
                    BLACK.stroke_width(2),
                ))?;
                for end in [low, high] {
                    plot.draw(&PathElement::new(
                        vec![(x - 6, end), (x + 6, end)],
                        BLACK.stroke_width(2),
                    ))?;
                }
                plot.draw(&Text::new(
                    format!("{}/{}", p.successes, p.episodes),
                    (x, high - 3),
                    count_style.clone(),
                ))?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{rejected, renders};
    use super::*;

    fn point(task: Task, approach: Approach, successes: u32, low: f64, high: f64) -> SuccessPoint {
        SuccessPoint {
            task,
            approach,
            successes,
            episodes: 20,
            low,
            high,
        }
    }

    fn chart() -> SuccessChart {
        SuccessChart {
            title: "Success rates over seeds 0..20".to_owned(),
            interval: "95% Wilson interval".to_owned(),
            points: vec![
                point(Task::T1, Approach::TopicService, 20, 0.839, 1.0),
                point(Task::T1, Approach::ClassicalBt, 19, 0.764, 0.991),
                point(Task::T1, Approach::StructuralBt, 10, 0.299, 0.701),
                point(Task::T3, Approach::StructuralBt, 0, 0.0, 0.161),
            ],
        }
    }

    #[test]
    fn rates_render_with_intervals_and_byte_stable() {
        let chart = chart();
        let labels = [
            "t1 navigation",
            "t3 exploration",
            "95% Wilson interval",
            "19/20",
            "0/20",
            "classical-bt",
        ];
        renders("success", Rates::new(&chart).size(), &labels, |stem| {
            success_rates(&chart, stem)
        });
    }

    #[test]
    fn empty_or_inconsistent_input_is_an_error() {
        let mut chart = chart();
        chart.points[1].high = 0.9;
        let err = rejected("success-interval", |stem| success_rates(&chart, stem));
        assert!(err.contains("does not hold its rate 0.95"), "{err}");
        chart.points[1].episodes = 0;
        let err = rejected("success-episodes", |stem| success_rates(&chart, stem));
        assert!(err.contains("19 successes in 0 episodes"), "{err}");
        chart.points.clear();
        let err = rejected("success-empty", |stem| success_rates(&chart, stem));
        assert_eq!(err, "success rate chart: no points to draw");
    }
}
