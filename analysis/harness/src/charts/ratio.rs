//! The reuse ratio chart: one bar per task and approach for a ratio of the analysis (the
//! Table 1 component rule, the reachability headline or a variant), with the paper's Table 1
//! values marked across the bars.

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

/// The ratio of one implementation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatioPoint {
    /// The task.
    pub task: Task,
    /// The approach.
    pub approach: Approach,
    /// Our measured ratio (0 to 1); `None` where it is not measured (no implementation yet,
    /// or a zero denominator): the bar is left out and marked "n/a".
    pub ours: Option<f64>,
    /// The paper's value to mark across the bar (0 to 1; [`crate::report::paper::ratio`] for the
    /// component rule), `None` for a rule the paper does not report.
    pub paper: Option<f64>,
}

/// A reuse ratio per task and approach.
#[derive(Debug, Clone, PartialEq)]
pub struct RatioChart {
    /// The chart's title.
    pub title: String,
    /// What the ratio is, for the y axis (for example "C / (C + G + D + T)").
    pub rule: String,
    /// One point per task and approach shown; at most one per pair, in any order.
    pub points: Vec<RatioPoint>,
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`: groups of bars per task, one bar per
/// approach with its value written above ("n/a" on the axis where it is not measured), the
/// paper's value a black bar across it.
pub fn reuse_ratio(chart: &RatioChart, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "reuse ratio";
    if chart.points.is_empty() {
        bail!("{WHAT} chart: no points to draw");
    }
    check_unique(WHAT, chart.points.iter().map(|p| (p.task, p.approach)))?;
    for p in &chart.points {
        for (name, value) in [("ours", p.ours), ("paper", p.paper)] {
            if let Some(v) = value {
                check_fraction(WHAT, &format!("{} {} {name}", p.task, p.approach), v)?;
            }
        }
    }
    write(WHAT, &Ratios::new(chart), stem)
}

/// A checked ratio chart.
struct Ratios<'a> {
    chart: &'a RatioChart,
    groups: Groups,
}

impl<'a> Ratios<'a> {
    fn new(chart: &'a RatioChart) -> Self {
        Ratios {
            chart,
            groups: Groups::new(chart.points.iter().map(|p| (p.task, p.approach))),
        }
    }
}

impl Chart for Ratios<'_> {
    fn size(&self) -> (u32, u32) {
        (self.groups.width(65), 620)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        let mut legend = self.groups.approach_legend();
        if self.chart.points.iter().any(|p| p.paper.is_some()) {
            legend.push(("the paper's value (Table 1)".to_owned(), Swatch::Tick));
        }
        let frame = Frame {
            title: &self.chart.title,
            legend,
            y: 0.0..1.08,
            y_desc: &self.chart.rule,
            y_labels: 12,
            y_format: &|v| format!("{v:.1}"),
            below: 8,
        };
        self.groups.draw(root, frame, |plot, chart| {
            let value_style = centred(plot, SMALL, VPos::Bottom);
            for p in &self.chart.points {
                let (left, right) = self.groups.span(p.task, p.approach);
                if let Some(v) = p.ours {
                    chart.draw_series(std::iter::once(Rectangle::new(
                        [(left, 0.0), (right, v)],
                        approach_colour(p.approach).filled(),
                    )))?;
                }
                if let Some(v) = p.paper {
                    let (x0, y) = pixel(plot, chart, (left, v));
                    let (x1, _) = pixel(plot, chart, (right, v));
                    plot.draw(&Rectangle::new(
                        [(x0 - 3, y - 2), (x1 + 3, y + 2)],
                        BLACK.filled(),
                    ))?;
                }
                let centre = (left + right) / 2.0;
                let (text, at) = match p.ours {
                    Some(v) => (format!("{v:.3}"), pixel(plot, chart, (centre, v))),
                    None => ("n/a".to_owned(), pixel(plot, chart, (centre, 0.0))),
                };
                // Above the bar, or above the paper's mark where the mark would cross it.
                let mut bottom = at.1 - 4;
                if let Some(v) = p.paper {
                    let (_, mark) = pixel(plot, chart, (centre, v));
                    if mark <= at.1 + 3 && mark >= bottom - SMALL as i32 - 3 {
                        bottom = mark - 5;
                    }
                }
                plot.draw(&Text::new(text, (at.0, bottom), value_style.clone()))?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{rejected, renders};
    use super::*;

    fn table1(tasks: &[Task]) -> RatioChart {
        let mut points = Vec::new();
        for &task in tasks.iter().rev() {
            for approach in Approach::ALL {
                points.push(RatioPoint {
                    task,
                    approach,
                    ours: (task == Task::T1).then_some(match approach {
                        Approach::TopicService => 0.31,
                        Approach::ClassicalBt => 0.052,
                        Approach::StructuralBt => 0.874,
                    }),
                    paper: crate::report::paper::ratio(task, approach),
                });
            }
        }
        RatioChart {
            title: "Component reuse ratio (the paper's Table 1 rule)".to_owned(),
            rule: "C / (C + G + D + T)".to_owned(),
            points,
        }
    }

    #[test]
    fn ratios_render_with_the_paper_marked_and_byte_stable() {
        let chart = table1(&Task::ALL);
        let labels = [
            "t1 navigation",
            "t4 chasing",
            "structural-bt",
            "0.874",
            "n/a",
            "Table 1",
            "C / (C + G + D + T)",
        ];
        renders("ratio", Ratios::new(&chart).size(), &labels, |stem| {
            reuse_ratio(&chart, stem)
        });
    }

    #[test]
    fn empty_repeated_or_out_of_range_input_is_an_error() {
        let chart = table1(&[]);
        let err = rejected("ratio-empty", |stem| reuse_ratio(&chart, stem));
        assert_eq!(err, "reuse ratio chart: no points to draw");
        let chart = table1(&[Task::T1, Task::T1]);
        let err = rejected("ratio-twice", |stem| reuse_ratio(&chart, stem));
        assert!(err.contains("(T1, TopicService) is given twice"), "{err}");
        let mut chart = table1(&[Task::T1]);
        chart.points[0].ours = Some(1.5);
        let err = rejected("ratio-range", |stem| reuse_ratio(&chart, stem));
        assert!(
            err.contains("t1 topic-service ours is 1.5, not a fraction"),
            "{err}"
        );
        chart.points[0].ours = Some(0.5);
        let err = rejected("ratio-folder", |stem| {
            reuse_ratio(&chart, &stem.with_file_name("missing").join("ratio"))
        });
        assert!(err.starts_with("reuse ratio chart: cannot write "), "{err}");
        assert!(err.ends_with("missing/ratio.svg"), "{err}");
    }
}
