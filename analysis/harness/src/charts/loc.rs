//! The lines-of-code chart (the analogue of the paper's Figure 18): per task and approach
//! one bar of the code lines the analysis counts, stacked by category (docs/metrics.md):
//! the named components' code C and the rest of the framework code reached (F - C), glue G,
//! task domain D, skills T and solvers L.

use std::path::Path;

use analysis::reuse::report::Lines;
use anyhow::bail;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::VPos;
use sim::plot::DrawResult;
use tasks::{Approach, Task};

use super::{Chart, Figure, Frame, Groups, SMALL, Swatch, centred, check_unique, pixel, write};

/// The code lines of one implementation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LocBar {
    /// The task.
    pub task: Task,
    /// The approach.
    pub approach: Approach,
    /// Code lines per category (function-granularity reachability), as the analysis
    /// reports them.
    pub lines: Lines,
    /// C: the lines of `lines.framework` that are the named components' own code (the
    /// Table 1 components; at most `lines.framework`).
    pub components: usize,
}

/// Code lines by category per task and approach.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LocChart {
    /// The chart's title.
    pub title: String,
    /// At most one bar per task and approach, in any order.
    pub bars: Vec<LocBar>,
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`: groups of stacked bars per task, one
/// bar per approach (labelled under it), each segment's lines written in it where it is
/// tall enough and each bar's total above it.
pub fn loc_by_category(chart: &LocChart, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "lines of code";
    if chart.bars.is_empty() {
        bail!("{WHAT} chart: no bars to draw");
    }
    check_unique(WHAT, chart.bars.iter().map(|b| (b.task, b.approach)))?;
    for b in &chart.bars {
        if b.components > b.lines.framework {
            bail!(
                "{WHAT} chart: {} {} has C = {} lines of named components but only F = {} \
                 lines of framework code",
                b.task,
                b.approach,
                b.components,
                b.lines.framework
            );
        }
    }
    write(WHAT, &Stacks::new(chart), stem)
}

/// A category of code lines as the chart stacks it.
struct Category {
    /// The legend's text.
    name: &'static str,
    /// The segment's colour.
    colour: RGBColor,
    /// The colour of the number written in the segment.
    ink: RGBColor,
    /// The category's lines in a bar.
    lines: fn(&LocBar) -> usize,
}

/// The categories, bottom to top.
const CATEGORIES: [Category; 6] = [
    Category {
        name: "C: named components",
        colour: RGBColor(0, 90, 160),
        ink: WHITE,
        lines: |b| b.components,
    },
    Category {
        name: "F - C: other framework code",
        colour: RGBColor(120, 180, 225),
        ink: BLACK,
        lines: |b| b.lines.framework - b.components,
    },
    Category {
        name: "G: glue",
        colour: RGBColor(213, 94, 0),
        ink: WHITE,
        lines: |b| b.lines.glue,
    },
    Category {
        name: "D: task domain",
        colour: RGBColor(240, 170, 60),
        ink: BLACK,
        lines: |b| b.lines.domain,
    },
    Category {
        name: "T: skills",
        colour: RGBColor(0, 150, 110),
        ink: WHITE,
        lines: |b| b.lines.skills,
    },
    Category {
        name: "L: solvers",
        colour: RGBColor(150, 150, 150),
        ink: BLACK,
        lines: |b| b.lines.solvers,
    },
];

/// An approach's short name under its bar.
fn short(approach: Approach) -> &'static str {
    match approach {
        Approach::TopicService => "T/S",
        Approach::ClassicalBt => "BT",
        Approach::StructuralBt => "S-BT",
    }
}

/// A checked chart.
struct Stacks<'a> {
    chart: &'a LocChart,
    groups: Groups,
}

impl<'a> Stacks<'a> {
    fn new(chart: &'a LocChart) -> Self {
        Stacks {
            chart,
            groups: Groups::new(chart.bars.iter().map(|b| (b.task, b.approach))),
        }
    }
}

impl Chart for Stacks<'_> {
    fn size(&self) -> (u32, u32) {
        (self.groups.width(90), 700)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        let mut legend: Vec<(String, Swatch)> = CATEGORIES
            .iter()
            .map(|c| (c.name.to_owned(), Swatch::Bar(c.colour)))
            .collect();
        legend.extend(
            self.groups
                .approaches
                .iter()
                .map(|&a| (format!("{} = {a}", short(a)), Swatch::Blank)),
        );
        let total = |b: &LocBar| CATEGORIES.iter().map(|c| (c.lines)(b)).sum::<usize>();
        let max = self.chart.bars.iter().map(total).max().unwrap_or(0).max(1);
        let frame = Frame {
            title: &self.chart.title,
            legend,
            y: 0.0..max as f64 * 1.08,
            y_desc: "code lines (tokei, rustfmt-formatted)",
            y_labels: 10,
            y_format: &|v| format!("{v:.0}"),
            below: SMALL as i32 + 14,
        };
        self.groups.draw(root, frame, |plot, chart| {
            for b in &self.chart.bars {
                let (left, right) = self.groups.span(b.task, b.approach);
                let centre = (left + right) / 2.0;
                let mut base = 0.0;
                for Category {
                    colour, ink, lines, ..
                } in CATEGORIES
                {
                    let n = lines(b) as f64;
                    if n == 0.0 {
                        continue;
                    }
                    chart.draw_series(std::iter::once(Rectangle::new(
                        [(left, base), (right, base + n)],
                        colour.filled(),
                    )))?;
                    let (x, y0) = pixel(plot, chart, (centre, base));
                    let (_, y1) = pixel(plot, chart, (centre, base + n));
                    if y0 - y1 >= SMALL as i32 + 4 {
                        plot.draw(&Text::new(
                            format!("{n}"),
                            (x, (y0 + y1) / 2),
                            centred(plot, SMALL, VPos::Center).color(&ink),
                        ))?;
                    }
                    base += n;
                }
                let (x, top) = pixel(plot, chart, (centre, base));
                plot.draw(&Text::new(
                    format!("{base}"),
                    (x, top - 3),
                    centred(plot, SMALL, VPos::Bottom),
                ))?;
                let (_, axis) = pixel(plot, chart, (centre, 0.0));
                plot.draw(&Text::new(
                    short(b.approach),
                    (x, axis + 6),
                    centred(plot, SMALL, VPos::Top),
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

    fn bar(task: Task, approach: Approach, f: usize, c: usize, g: usize) -> LocBar {
        LocBar {
            task,
            approach,
            lines: Lines {
                framework: f,
                glue: g,
                domain: 40,
                skills: 120,
                solvers: 300,
                interface: 0,
            },
            components: c,
        }
    }

    fn chart() -> LocChart {
        LocChart {
            title: "Code lines by category".to_owned(),
            bars: vec![
                bar(Task::T2, Approach::StructuralBt, 1500, 700, 60),
                bar(Task::T1, Approach::TopicService, 900, 300, 250),
                bar(Task::T1, Approach::ClassicalBt, 2000, 90, 120),
                bar(Task::T1, Approach::StructuralBt, 1600, 800, 5),
            ],
        }
    }

    #[test]
    fn lines_render_stacked_and_byte_stable() {
        let chart = chart();
        let labels = [
            "t1 navigation",
            "t2 searching",
            "C: named components",
            "L: solvers",
            "S-BT = structural-bt",
            "2580",
            "700",
        ];
        renders("loc", Stacks::new(&chart).size(), &labels, |stem| {
            loc_by_category(&chart, stem)
        });
    }

    #[test]
    fn empty_or_inconsistent_input_is_an_error() {
        let mut chart = chart();
        chart.bars[0].components = 1501;
        let err = rejected("loc-components", |stem| loc_by_category(&chart, stem));
        assert!(err.contains("t2 structural-bt has C = 1501"), "{err}");
        chart.bars.clear();
        let err = rejected("loc-empty", |stem| loc_by_category(&chart, stem));
        assert_eq!(err, "lines of code chart: no bars to draw");
    }
}
