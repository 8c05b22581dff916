//! The change-cost chart: per change (`t1 -> t5`) a group of bars, one per approach, in two
//! panels, code lines and tokens; each bar runs up by what the change added and down by what
//! it deleted, with both numbers written at its ends and the files it touched under it.

use std::path::Path;

use analysis::reuse::report::Churn;
use anyhow::bail;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::VPos;
use sim::plot::{DrawResult, FONT};
use tasks::Approach;

use super::{
    Chart, Figure, LABEL, SMALL, Swatch, TITLE, approach_colour, bar_span, centred, check_unique,
    group_labels, legend, pixel, write,
};

/// What one change cost in one approach.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChangeBar {
    /// The change as the report names it (`t1 -> t5`).
    pub change: String,
    /// The approach.
    pub approach: Approach,
    /// Code lines added and deleted.
    pub lines: Churn,
    /// Tokens added and deleted.
    pub tokens: Churn,
    /// Files touched.
    pub files_touched: usize,
}

/// The costs of the changes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChangeChart {
    /// The chart's title.
    pub title: String,
    /// At most one bar per change and approach; the changes are drawn in the order they
    /// first appear.
    pub bars: Vec<ChangeBar>,
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`.
pub fn change_costs(chart: &ChangeChart, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "change cost";
    if chart.bars.is_empty() {
        bail!("{WHAT} chart: no bars to draw");
    }
    check_unique(
        WHAT,
        chart.bars.iter().map(|b| (b.change.clone(), b.approach)),
    )?;
    write(WHAT, &Panels::new(chart), stem)
}

/// A checked chart with its groups.
struct Panels<'a> {
    chart: &'a ChangeChart,
    changes: Vec<String>,
    approaches: Vec<Approach>,
}

impl<'a> Panels<'a> {
    fn new(chart: &'a ChangeChart) -> Self {
        let mut changes: Vec<String> = Vec::new();
        for b in &chart.bars {
            if !changes.contains(&b.change) {
                changes.push(b.change.clone());
            }
        }
        let approaches = Approach::ALL
            .into_iter()
            .filter(|a| chart.bars.iter().any(|b| b.approach == *a))
            .collect();
        Panels {
            chart,
            changes,
            approaches,
        }
    }

    /// The left and right x of a bar.
    fn span(&self, bar: &ChangeBar) -> (f64, f64) {
        let group = self.changes.iter().position(|c| *c == bar.change);
        let slot = self.approaches.iter().position(|a| *a == bar.approach);
        bar_span(
            group.expect("every change is a group"),
            slot.expect("every approach has a slot"),
            self.approaches.len(),
        )
    }

    /// One panel: `unit` is the y axis's description, `churn` what a bar shows.
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        unit: &str,
        churn: fn(&ChangeBar) -> Churn,
        files: bool,
    ) -> DrawResult<(), DB> {
        let up = self.chart.bars.iter().map(|b| churn(b).added).max();
        let down = self.chart.bars.iter().map(|b| churn(b).deleted).max();
        let (up, down) = (up.unwrap_or(0).max(1) as f64, down.unwrap_or(0) as f64);
        // room for the numbers at the bars' ends and the files under them
        let y = -(down * 1.25 + up * 0.12)..up * 1.15;
        let below = SMALL as i32 + 8;
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(20)
            .x_label_area_size(below + 30)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..self.changes.len() as f64, y.clone())?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .y_labels(8)
            .y_label_formatter(&|v: &f64| format!("{:.0}", v.abs()))
            .y_desc(unit)
            .axis_desc_style((FONT, LABEL))
            .label_style((FONT, SMALL))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (self.changes.len() as f64, 0.0)],
            BLACK.stroke_width(1),
        )))?;
        for b in &self.chart.bars {
            let (left, right) = self.span(b);
            let centre = (left + right) / 2.0;
            let colour = approach_colour(b.approach);
            let c = churn(b);
            let (added, deleted) = (c.added as f64, c.deleted as f64);
            chart.draw_series([
                Rectangle::new([(left, 0.0), (right, added)], colour.filled()),
                Rectangle::new([(left, -deleted), (right, 0.0)], colour.mix(0.45).filled()),
            ])?;
            let (x, top) = pixel(area, &chart, (centre, added));
            area.draw(&Text::new(
                format!("+{}", c.added),
                (x, top - 3),
                centred(area, SMALL, VPos::Bottom),
            ))?;
            let (_, bottom) = pixel(area, &chart, (centre, -deleted));
            area.draw(&Text::new(
                format!("-{}", c.deleted),
                (x, bottom + 3),
                centred(area, SMALL, VPos::Top),
            ))?;
            if files {
                let noun = if b.files_touched == 1 {
                    "file"
                } else {
                    "files"
                };
                area.draw(&Text::new(
                    format!("{} {noun}", b.files_touched),
                    (x, bottom + SMALL as i32 + 8),
                    centred(area, SMALL, VPos::Top),
                ))?;
            }
        }
        group_labels(area, &chart, y.start, 6, &self.changes)
    }
}

impl Chart for Panels<'_> {
    fn size(&self) -> (u32, u32) {
        let per_group = 70 + 60 * self.approaches.len() as u32;
        (
            ((per_group * self.changes.len() as u32 + 120) * 2).max(1000),
            640,
        )
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        root.fill(&WHITE)?;
        let area = root.titled(&self.chart.title, (FONT, TITLE))?;
        let mut entries: Vec<(String, Swatch)> = self
            .approaches
            .iter()
            .map(|&a| (a.to_string(), Swatch::Bar(approach_colour(a))))
            .collect();
        entries.push((
            "up: added, down (lighter): deleted".to_owned(),
            Swatch::Blank,
        ));
        let used = legend(&area, &entries)?;
        let (_, plots) = area.split_vertically(used + 10);
        let (lines, tokens) = plots.split_horizontally(plots.dim_in_pixel().0 / 2);
        self.panel(&lines, "code lines (G's lines)", |b| b.lines, true)?;
        self.panel(&tokens, "tokens (G's tokens)", |b| b.tokens, false)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{rejected, renders};
    use super::*;

    fn bar(change: &str, approach: Approach, lines: (usize, usize), files: usize) -> ChangeBar {
        ChangeBar {
            change: change.to_owned(),
            approach,
            lines: Churn {
                added: lines.0,
                deleted: lines.1,
            },
            tokens: Churn {
                added: lines.0 * 7,
                deleted: lines.1 * 6,
            },
            files_touched: files,
        }
    }

    fn chart() -> ChangeChart {
        ChangeChart {
            title: "What a change costs".to_owned(),
            bars: vec![
                bar("t1 -> t5", Approach::TopicService, (310, 120), 1),
                bar("t1 -> t5", Approach::ClassicalBt, (150, 60), 2),
                bar("t1 -> t5", Approach::StructuralBt, (90, 40), 1),
                bar("t4 -> t4-greedy", Approach::StructuralBt, (12, 30), 1),
            ],
        }
    }

    #[test]
    fn costs_render_up_and_down_and_byte_stable() {
        let chart = chart();
        let labels = [
            "t1 -> t5",
            "t4 -> t4-greedy",
            "+310",
            "-120",
            "+2170",
            "2 files",
            "structural-bt",
            "up: added, down (lighter): deleted",
        ];
        renders("change", Panels::new(&chart).size(), &labels, |stem| {
            change_costs(&chart, stem)
        });
    }

    #[test]
    fn empty_or_repeated_input_is_an_error() {
        let mut chart = chart();
        chart.bars.push(chart.bars[0].clone());
        let err = rejected("change-twice", |stem| change_costs(&chart, stem));
        assert!(err.contains("\"t1 -> t5\""), "{err}");
        chart.bars.clear();
        let err = rejected("change-empty", |stem| change_costs(&chart, stem));
        assert_eq!(err, "change cost chart: no bars to draw");
    }
}
