//! The reuse frequency chart (the paper's Figure 17): per approach a panel with, for each
//! of its named components, one bar per task giving how many instances of the component
//! the task's implementation creates.

use std::path::Path;

use anyhow::bail;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::VPos;
use sim::plot::{DrawResult, FONT};
use tasks::{Approach, Task};

use super::{
    Chart, Figure, LABEL, SMALL, Swatch, TITLE, bar_span, centred, check_unique, group_labels,
    legend, pixel, task_colour, task_label, write,
};

/// How often one implementation instantiates one component.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrequencyPoint {
    /// The task of the implementation.
    pub task: Task,
    /// The approach of the implementation, and the panel the component is drawn in.
    pub approach: Approach,
    /// The named component (as the analysis names it, for example "Topic" or "P-A/S").
    pub component: String,
    /// The instances of the component the implementation creates (the analysis's reuse
    /// frequency).
    pub frequency: u32,
}

/// Reuse frequencies per component, task and approach.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrequencyChart {
    /// The chart's title.
    pub title: String,
    /// At most one point per task, approach and component. Panels follow the approaches'
    /// order, components within a panel the order of their first point, bars the tasks'
    /// order.
    pub points: Vec<FrequencyPoint>,
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`: one panel per approach, the frequency
/// written above each bar (so a zero shows as "0").
pub fn reuse_frequency(chart: &FrequencyChart, stem: &Path) -> anyhow::Result<Figure> {
    const WHAT: &str = "reuse frequency";
    if chart.points.is_empty() {
        bail!("{WHAT} chart: no points to draw");
    }
    check_unique(
        WHAT,
        chart
            .points
            .iter()
            .map(|p| (p.task, p.approach, p.component.as_str())),
    )?;
    write(WHAT, &Frequencies::new(chart), stem)
}

/// One approach's panel: its components and the tasks that have points.
struct Panel {
    approach: Approach,
    components: Vec<String>,
    tasks: Vec<Task>,
}

/// A checked frequency chart, cut into panels.
struct Frequencies<'a> {
    chart: &'a FrequencyChart,
    tasks: Vec<Task>,
    panels: Vec<Panel>,
}

const PANEL_HEIGHT: u32 = 300;
const HEADER: u32 = 90;

impl<'a> Frequencies<'a> {
    fn new(chart: &'a FrequencyChart) -> Self {
        let tasks: Vec<Task> = Task::ALL
            .into_iter()
            .filter(|t| chart.points.iter().any(|p| p.task == *t))
            .collect();
        let panels = Approach::ALL
            .into_iter()
            .filter_map(|approach| {
                let mut components: Vec<String> = Vec::new();
                for p in chart.points.iter().filter(|p| p.approach == approach) {
                    if !components.contains(&p.component) {
                        components.push(p.component.clone());
                    }
                }
                let tasks = tasks
                    .iter()
                    .copied()
                    .filter(|t| {
                        chart
                            .points
                            .iter()
                            .any(|p| p.approach == approach && p.task == *t)
                    })
                    .collect();
                (!components.is_empty()).then_some(Panel {
                    approach,
                    components,
                    tasks,
                })
            })
            .collect();
        Frequencies {
            chart,
            tasks,
            panels,
        }
    }

    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &Panel,
    ) -> DrawResult<(), DB> {
        let points = || {
            self.chart
                .points
                .iter()
                .filter(move |p| p.approach == panel.approach)
        };
        let max = points().map(|p| p.frequency).max().unwrap_or(0);
        let top = max + max.div_ceil(6).max(1);
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{}: named components", panel.approach),
                (FONT, LABEL + 2),
            )
            .margin(10)
            .margin_right(20)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..panel.components.len() as f64, 0u32..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .y_labels((top as usize + 1).min(8))
            .y_desc("instances created")
            .axis_desc_style((FONT, LABEL))
            .label_style((FONT, SMALL))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        let value_style = centred(area, SMALL, VPos::Bottom);
        for p in points() {
            let g = panel
                .components
                .iter()
                .position(|c| *c == p.component)
                .expect("listed");
            let s = panel
                .tasks
                .iter()
                .position(|&t| t == p.task)
                .expect("listed");
            let (left, right) = bar_span(g, s, panel.tasks.len());
            chart.draw_series(std::iter::once(Rectangle::new(
                [(left, 0), (right, p.frequency)],
                task_colour(p.task).filled(),
            )))?;
            let (x, y) = pixel(area, &chart, ((left + right) / 2.0, p.frequency));
            area.draw(&Text::new(
                p.frequency.to_string(),
                (x, y - 3),
                value_style.clone(),
            ))?;
        }
        group_labels(area, &chart, 0, 8, &panel.components)
    }
}

impl Chart for Frequencies<'_> {
    fn size(&self) -> (u32, u32) {
        let widest = self
            .panels
            .iter()
            .map(|p| p.components.len() as u32 * (40 + 30 * p.tasks.len() as u32))
            .max()
            .unwrap_or(0);
        (
            widest.max(900) + 100,
            HEADER + PANEL_HEIGHT * self.panels.len() as u32,
        )
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB> {
        root.fill(&WHITE)?;
        let area = root.titled(&self.chart.title, (FONT, TITLE))?;
        let entries: Vec<(String, Swatch)> = self
            .tasks
            .iter()
            .map(|&t| (task_label(t).to_owned(), Swatch::Bar(task_colour(t))))
            .collect();
        legend(&area, &entries)?;
        let (_, panels) = area.split_vertically(HEADER - 40);
        let panels = panels.split_evenly((self.panels.len(), 1));
        for (area, panel) in panels.iter().zip(&self.panels) {
            self.draw_panel(area, panel)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{rejected, renders};
    use super::*;

    fn point(task: Task, approach: Approach, component: &str, frequency: u32) -> FrequencyPoint {
        FrequencyPoint {
            task,
            approach,
            component: component.to_owned(),
            frequency,
        }
    }

    fn figure_17() -> FrequencyChart {
        let mut points = Vec::new();
        for (task, k) in [(Task::T1, 1), (Task::T2, 2), (Task::T4, 0)] {
            for (c, component) in ["Topic", "Service", "Timer", "Action"].iter().enumerate() {
                points.push(point(task, Approach::TopicService, component, k * c as u32));
            }
            for component in [
                "Sequence",
                "Fallback",
                "Parallel",
                "Decorators",
                "Blackboard",
            ] {
                points.push(point(task, Approach::ClassicalBt, component, 3 * k));
            }
            for component in ["S-P", "P-A/S", "S-A", "S/P/A nodes"] {
                points.push(point(task, Approach::StructuralBt, component, 11 + k));
            }
        }
        FrequencyChart {
            title: "Reuse frequency of the named components".to_owned(),
            points,
        }
    }

    #[test]
    fn frequencies_render_one_panel_per_approach_and_byte_stable() {
        let chart = figure_17();
        let drawn = Frequencies::new(&chart);
        assert_eq!(drawn.panels.len(), 3);
        assert_eq!(drawn.panels[1].components[4], "Blackboard");
        let labels = [
            "topic-service: named components",
            "structural-bt: named components",
            "P-A/S",
            "Blackboard",
            "t4 chasing",
            "13",
        ];
        renders("frequency", drawn.size(), &labels, |stem| {
            reuse_frequency(&chart, stem)
        });
    }

    #[test]
    fn empty_or_repeated_input_is_an_error() {
        let mut chart = figure_17();
        chart.points.clear();
        let err = rejected("frequency-empty", |stem| reuse_frequency(&chart, stem));
        assert_eq!(err, "reuse frequency chart: no points to draw");
        chart.points = vec![
            point(Task::T1, Approach::TopicService, "Topic", 1),
            point(Task::T1, Approach::TopicService, "Topic", 2),
        ];
        let err = rejected("frequency-twice", |stem| reuse_frequency(&chart, stem));
        assert!(err.contains("\"Topic\") is given twice"), "{err}");
    }
}
