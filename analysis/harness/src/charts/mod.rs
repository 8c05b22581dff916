//! The report's charts, each written as SVG and PNG with the embedded DejaVu font (no
//! system fonts): reuse frequency per component ([`frequency`]), a reuse ratio per task and
//! approach with the paper's values ([`ratio`]), lines of code stacked by category
//! ([`loc`]), success rates with their intervals ([`success`]), one trajectory plot per
//! task ([`trajectory`]) and the costs of the configured changes ([`change`]).
//!
//! Each chart takes a plain input struct the report fills from its data and a path stem:
//! `charts::ratio::reuse_ratio(&chart, Path::new("reports/figures/reuse_ratio"))` writes
//! `reuse_ratio.svg` and `reuse_ratio.png` (the folder must exist) and returns both paths.
//! Empty or inconsistent input is an error naming the chart, never a panic. The PNG's text is
//! rasterized from the embedded font; the SVG's text is laid out with its metrics and names
//! it first ([`sim::plot::FONT`]). Output depends only on the input (tasks
//! and approaches are drawn in their fixed order whatever the input's order), so the same
//! input gives the same bytes. This file holds what the charts share: writing both formats,
//! colours, fonts, the grouped-bar axis and the legend row.

pub mod change;
pub mod frequency;
pub mod loc;
pub mod ratio;
pub mod success;
pub mod trajectory;

use std::collections::BTreeSet;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow, bail};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use sim::plot::{DrawResult, FONT, register_font};
use tasks::{Approach, Task};

/// The two files a chart was written to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Figure {
    /// The vector image (`<stem>.svg`).
    pub svg: PathBuf,
    /// The raster image (`<stem>.png`).
    pub png: PathBuf,
}

/// A chart ready to draw: its input has been checked.
trait Chart {
    /// The chart's pixel size (width, height).
    fn size(&self) -> (u32, u32);

    /// Draws the whole chart on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<(), DB>;
}

/// Writes `chart` to `<stem>.svg` and `<stem>.png`; `what` names the chart in errors.
fn write(what: &str, chart: &impl Chart, stem: &Path) -> anyhow::Result<Figure> {
    register_font();
    let with_ext = |ext: &str| {
        let mut name = OsString::from(stem.as_os_str());
        name.push(".");
        name.push(ext);
        PathBuf::from(name)
    };
    let figure = Figure {
        svg: with_ext("svg"),
        png: with_ext("png"),
    };
    let size = chart.size();
    let fail =
        |path: &Path, e: String| anyhow!("{what} chart: cannot draw {}: {e}", path.display());
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        chart
            .draw(&root)
            .map_err(|e| fail(&figure.svg, e.to_string()))?;
        root.present()
            .map_err(|e| fail(&figure.svg, e.to_string()))?;
    }
    std::fs::write(&figure.svg, svg)
        .with_context(|| format!("{what} chart: cannot write {}", figure.svg.display()))?;
    {
        let root = BitMapBackend::new(&figure.png, size).into_drawing_area();
        chart
            .draw(&root)
            .map_err(|e| fail(&figure.png, e.to_string()))?;
        root.present()
            .map_err(|e| fail(&figure.png, e.to_string()))?;
    }
    Ok(figure)
}

/// The title's font size.
const TITLE: u32 = 22;
/// The size of axis descriptions and legend entries.
const LABEL: u32 = 16;
/// The size of tick labels and values written on bars.
const SMALL: u32 = 14;

/// The colour of an approach, the same in every chart (Okabe-Ito, safe for colour blindness).
fn approach_colour(approach: Approach) -> RGBColor {
    match approach {
        Approach::TopicService => RGBColor(230, 159, 0),
        Approach::ClassicalBt => RGBColor(0, 158, 115),
        Approach::StructuralBt => RGBColor(0, 114, 178),
    }
}

/// The colour of a task where bars are per task.
fn task_colour(task: Task) -> RGBColor {
    match task {
        Task::T1 => RGBColor(86, 180, 233),
        Task::T2 => RGBColor(213, 94, 0),
        Task::T3 => RGBColor(204, 121, 167),
        Task::T4 => RGBColor(80, 80, 80),
        Task::T5 => RGBColor(0, 158, 115),
    }
}

/// A task as the charts name it (the paper's task names).
fn task_label(task: Task) -> &'static str {
    match task {
        Task::T1 => "t1 navigation",
        Task::T2 => "t2 searching",
        Task::T3 => "t3 exploration",
        Task::T4 => "t4 chasing",
        Task::T5 => "t5 patrol",
    }
}

/// An error when `keys` repeats one, naming the chart and the repeated key.
fn check_unique<K: Ord + std::fmt::Debug>(
    what: &str,
    keys: impl IntoIterator<Item = K>,
) -> anyhow::Result<()> {
    let mut seen = BTreeSet::new();
    for key in keys {
        if let Some(again) = seen.replace(key) {
            bail!("{what} chart: {again:?} is given twice");
        }
    }
    Ok(())
}

/// An error when `value` is not a number in `0..=1`.
fn check_fraction(what: &str, name: &str, value: f64) -> anyhow::Result<()> {
    if !(0.0..=1.0).contains(&value) {
        bail!("{what} chart: {name} is {value}, not a fraction between 0 and 1");
    }
    Ok(())
}

/// A chart in f64 coordinates on both axes.
type Plane<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Where `point` of `chart` lies in pixels relative to `area`, the area it was built on.
fn pixel<DB: DrawingBackend, X: Ranged, Y: Ranged>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    point: (X::ValueType, Y::ValueType),
) -> (i32, i32) {
    let (x, y) = chart.backend_coord(&point);
    let (bx, by) = area.get_base_pixel();
    (x - bx, y - by)
}

/// A text style of `size` anchored at `pos` horizontally centred.
fn centred<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    size: u32,
    pos: VPos,
) -> TextStyle<'a> {
    (FONT, size)
        .into_font()
        .into_text_style(area)
        .pos(Pos::new(HPos::Center, pos))
}

/// Where bar `slot` of `slots` sits in group `group` of a grouped-bar chart whose x axis
/// runs over `0..groups` (group `g` spans `g..g + 1`): its left and right x.
fn bar_span(group: usize, slot: usize, slots: usize) -> (f64, f64) {
    const MARGIN: f64 = 0.12;
    let width = (1.0 - 2.0 * MARGIN) / slots as f64;
    let left = group as f64 + MARGIN + slot as f64 * width;
    (left, left + width)
}

/// Writes `labels[g]` centred under group `g` of a grouped-bar `chart` drawn on `area`,
/// whose x axis runs over `0..labels.len()` and y axis starts at `y0`, `below` pixels under
/// the axis.
fn group_labels<DB: DrawingBackend, Y: Ranged>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, Y>>,
    y0: Y::ValueType,
    below: i32,
    labels: &[String],
) -> DrawResult<(), DB>
where
    Y::ValueType: Clone,
{
    let style = centred(area, LABEL, VPos::Top);
    for (g, label) in labels.iter().enumerate() {
        let (x, y) = pixel(area, chart, (g as f64 + 0.5, y0.clone()));
        area.draw(&Text::new(label.clone(), (x, y + below), style.clone()))?;
    }
    Ok(())
}

/// The groups of a chart with a group of bars per task and a bar per approach: the tasks
/// and approaches that have data, in their fixed order.
struct Groups {
    tasks: Vec<Task>,
    approaches: Vec<Approach>,
}

impl Groups {
    /// The groups of the (task, approach) pairs `pairs`.
    fn new(pairs: impl Iterator<Item = (Task, Approach)> + Clone) -> Self {
        Groups {
            tasks: Task::ALL
                .into_iter()
                .filter(|t| pairs.clone().any(|(task, _)| task == *t))
                .collect(),
            approaches: Approach::ALL
                .into_iter()
                .filter(|a| pairs.clone().any(|(_, approach)| approach == *a))
                .collect(),
        }
    }

    /// The left and right x of the bar of `task` and `approach`.
    fn span(&self, task: Task, approach: Approach) -> (f64, f64) {
        let index = |found: Option<usize>| found.expect("the groups list every pair");
        bar_span(
            index(self.tasks.iter().position(|&t| t == task)),
            index(self.approaches.iter().position(|&a| a == approach)),
            self.approaches.len(),
        )
    }

    /// The legend's entries for bars coloured by approach.
    fn approach_legend(&self) -> Vec<(String, Swatch)> {
        self.approaches
            .iter()
            .map(|&a| (a.to_string(), Swatch::Bar(approach_colour(a))))
            .collect()
    }

    /// The chart's width in pixels for `per_bar` pixels of each bar (at least 900, which
    /// leaves the legend room).
    fn width(&self, per_bar: u32) -> u32 {
        ((70 + per_bar * self.approaches.len() as u32) * self.tasks.len() as u32 + 220).max(900)
    }

    /// Draws the frame of the chart on `root`: `title`, the `legend` rows, the axes with `y`
    /// as the y range described as `y_desc` with `y_labels` labels, and the tasks' names
    /// `below` pixels under the x axis; `bars` draws the bars on the plotting area and chart.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        frame: Frame<'_>,
        bars: impl FnOnce(&DrawingArea<DB, Shift>, &mut Plane<'_, DB>) -> DrawResult<(), DB>,
    ) -> DrawResult<(), DB> {
        root.fill(&WHITE)?;
        let area = root.titled(frame.title, (FONT, TITLE))?;
        let used = legend(&area, &frame.legend)?;
        let (_, plot) = area.split_vertically(used + 10);
        let mut chart = ChartBuilder::on(&plot)
            .margin(10)
            .margin_right(20)
            .x_label_area_size(frame.below + 40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..self.tasks.len() as f64, frame.y.clone())?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .y_labels(frame.y_labels)
            .y_label_formatter(frame.y_format)
            .y_desc(frame.y_desc)
            .axis_desc_style((FONT, LABEL))
            .label_style((FONT, SMALL))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        bars(&plot, &mut chart)?;
        let labels: Vec<String> = self
            .tasks
            .iter()
            .map(|&t| task_label(t).to_owned())
            .collect();
        group_labels(&plot, &chart, frame.y.start, frame.below, &labels)
    }
}

/// What surrounds the bars of a [`Groups`] chart.
struct Frame<'a> {
    /// The title.
    title: &'a str,
    /// The legend's entries.
    legend: Vec<(String, Swatch)>,
    /// The y axis's range.
    y: std::ops::Range<f64>,
    /// The y axis's description.
    y_desc: &'a str,
    /// How many labels the y axis gets at most.
    y_labels: usize,
    /// How a y label is written.
    y_format: &'a dyn Fn(&f64) -> String,
    /// Pixels between the x axis and the tasks' names.
    below: i32,
}

/// What a legend entry shows beside its text.
#[derive(Debug, Clone, Copy)]
enum Swatch {
    /// A filled box (a bar).
    Bar(RGBColor),
    /// A line of the given width (a path).
    Line(RGBColor, u32),
    /// A dashed line (a path drawn dashed).
    Dashed(RGBColor),
    /// A short thick black bar across a box (a marked reference value).
    Tick,
    /// A vertical whisker (an interval).
    Whisker,
    /// A cross (an event at a place).
    Cross(RGBColor),
    /// A ring (a place).
    Ring(RGBColor),
    /// Nothing (an entry that explains a name).
    Blank,
}

/// Draws `entries` as legend rows centred in `area`, wrapping to a new row when one is
/// full; returns the height used.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Swatch)],
) -> DrawResult<u32, DB> {
    const SWATCH: i32 = 26;
    const GAP: i32 = 22;
    const ROW: i32 = 24;
    let font = (FONT, LABEL).into_font().into_text_style(area);
    let width = area.dim_in_pixel().0 as i32;
    let mut rows: Vec<Vec<(&str, Swatch, i32)>> = vec![Vec::new()];
    let mut used = 0;
    for (text, swatch) in entries {
        let (w, _) = area.estimate_text_size(text, &font)?;
        let entry = SWATCH + 6 + w as i32;
        if used > 0 && used + GAP + entry > width - 20 {
            rows.push(Vec::new());
            used = 0;
        }
        used += if used > 0 { GAP } else { 0 } + entry;
        rows.last_mut()
            .expect("one row at least")
            .push((text, *swatch, w as i32));
    }
    let style = font.pos(Pos::new(HPos::Left, VPos::Center));
    for (r, row) in rows.iter().enumerate() {
        let total: i32 =
            row.iter().map(|(_, _, w)| SWATCH + 6 + w).sum::<i32>() + GAP * (row.len() as i32 - 1);
        let mut x = (width - total) / 2;
        let y = ROW / 2 + r as i32 * ROW;
        for (text, swatch, w) in row {
            draw_swatch(area, *swatch, x, y, SWATCH)?;
            area.draw(&Text::new(
                text.to_string(),
                (x + SWATCH + 6, y),
                style.clone(),
            ))?;
            x += SWATCH + 6 + w + GAP;
        }
    }
    Ok((rows.len() as i32 * ROW) as u32)
}

fn draw_swatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    swatch: Swatch,
    x: i32,
    y: i32,
    size: i32,
) -> DrawResult<(), DB> {
    match swatch {
        Swatch::Bar(colour) => area.draw(&Rectangle::new(
            [(x + 4, y - 8), (x + size - 4, y + 8)],
            colour.filled(),
        )),
        Swatch::Line(colour, width) => area.draw(&PathElement::new(
            vec![(x, y), (x + size, y)],
            colour.stroke_width(width),
        )),
        Swatch::Dashed(colour) => area.draw(&DashedPathElement::new(
            vec![(x, y), (x + size, y)],
            5,
            4,
            colour.stroke_width(2),
        )),
        Swatch::Tick => {
            area.draw(&Rectangle::new(
                [(x + 4, y - 8), (x + size - 4, y + 8)],
                RGBColor(200, 200, 200).filled(),
            ))?;
            area.draw(&Rectangle::new(
                [(x, y - 2), (x + size, y + 2)],
                BLACK.filled(),
            ))
        }
        Swatch::Whisker => {
            let mid = x + size / 2;
            area.draw(&PathElement::new(
                vec![(mid, y - 9), (mid, y + 9)],
                BLACK.stroke_width(2),
            ))?;
            for end in [y - 9, y + 9] {
                area.draw(&PathElement::new(
                    vec![(mid - 5, end), (mid + 5, end)],
                    BLACK.stroke_width(2),
                ))?;
            }
            Ok(())
        }
        Swatch::Cross(colour) => {
            area.draw(&Cross::new((x + size / 2, y), 6, colour.stroke_width(2)))
        }
        Swatch::Ring(colour) => {
            area.draw(&Circle::new((x + size / 2, y), 8, colour.stroke_width(2)))
        }
        Swatch::Blank => Ok(()),
    }
}

#[cfg(test)]
pub(crate) mod testing {
    //! Checks of written figures the chart tests share.

    use std::path::{Path, PathBuf};

    use super::Figure;

    /// A fresh scratch directory for one test.
    fn scratch(test: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("harness-charts-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Renders a chart with `render` (given a path stem) twice and checks both files: the PNG
    /// decodes to `size` with more than one colour, the SVG parses and its text holds each of
    /// `labels`, and the second rendering has the same bytes as the first. With
    /// `CHARTS_KEEP` set in the environment the files stay in the temporary directory, to be
    /// looked at.
    pub fn renders(
        test: &str,
        size: (u32, u32),
        labels: &[&str],
        render: impl Fn(&Path) -> anyhow::Result<Figure>,
    ) {
        let dir = scratch(test);
        let figure = render(&dir.join(test)).unwrap();
        check(&figure, size, labels);
        let again = render(&dir.join("again")).unwrap();
        for (a, b) in [(&figure.svg, &again.svg), (&figure.png, &again.png)] {
            assert!(
                std::fs::read(a).unwrap() == std::fs::read(b).unwrap(),
                "{} changed when drawn again",
                a.display()
            );
        }
        if std::env::var_os("CHARTS_KEEP").is_none() {
            std::fs::remove_dir_all(&dir).unwrap();
        }
    }

    /// The error `render` gives, checking that it wrote nothing.
    pub fn rejected(test: &str, render: impl Fn(&Path) -> anyhow::Result<Figure>) -> String {
        let dir = scratch(test);
        let err = render(&dir.join("x")).expect_err("the input is rejected");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "{test} wrote files"
        );
        std::fs::remove_dir_all(&dir).unwrap();
        err.to_string()
    }

    fn check(figure: &Figure, size: (u32, u32), labels: &[&str]) {
        let decoder = png::Decoder::new(std::io::BufReader::new(
            std::fs::File::open(&figure.png).unwrap(),
        ));
        let mut reader = decoder.read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut pixels).unwrap();
        assert_eq!((info.width, info.height), size, "{}", figure.png.display());
        let first = &pixels[..3];
        assert!(
            pixels.chunks(3).any(|p| p != first),
            "{} is blank",
            figure.png.display()
        );
        let svg = std::fs::read_to_string(&figure.svg).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        assert!(
            doc.descendants()
                .filter(|n| n.has_tag_name("text"))
                .all(|n| n.attribute("font-family") == Some(sim::plot::FONT)),
            "{} names another font",
            figure.svg.display()
        );
        let text: String = doc
            .descendants()
            .filter_map(|n| n.text())
            .collect::<Vec<_>>()
            .join("\n");
        for label in labels {
            assert!(
                text.contains(label),
                "{} lacks {label:?}",
                figure.svg.display()
            );
        }
    }
}
