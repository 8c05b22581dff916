//! Plots of a world or an episode (PNG or SVG, by the file's extension): walls, named
//! areas, objects, the robot's start and path, obstacles' and the target's paths. Text uses
//! the embedded DejaVu Sans font, so it renders on a machine without fonts.

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::SimError;
use crate::trace::Trace;
use crate::world::World;

/// The font family name plots use: DejaVu Sans, registered under this name from the `dejavu`
/// crate for raster output. The name is a CSS font list, so an SVG viewer draws DejaVu Sans,
/// whose metrics laid the text out, where it has it, and another sans-serif font otherwise.
pub const FONT: &str = "DejaVu Sans, sans-serif";

static REGISTER: Once = Once::new();

/// Registers the embedded font with plotters (idempotent).
pub fn register_font() {
    REGISTER.call_once(|| {
        // The font bytes are a valid TrueType font shipped by the dejavu crate.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// Plot scale: pixels per metre of the world.
pub const PIXELS_PER_METRE: f64 = 50.0;

/// A chart in the world's coordinates (metres), as [`draw_world`] returns it.
pub type WorldChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The pixel size of a plot of `world` ([`PIXELS_PER_METRE`] plus room for title and axes).
pub fn plot_size(world: &World) -> (u32, u32) {
    (
        (world.width * PIXELS_PER_METRE) as u32 + 90,
        (world.height * PIXELS_PER_METRE) as u32 + 110,
    )
}

/// Draws `world` and, if given, an episode's `trace` into `path` (`.png` or `.svg`).
pub fn plot(
    world: &World,
    trace: Option<&Trace>,
    title: &str,
    path: &Path,
) -> Result<(), SimError> {
    let size = plot_size(world);
    let err = |e: String| SimError::Plot {
        path: path.to_owned(),
        message: e,
    };
    match path.extension().and_then(|e| e.to_str()) {
        Some("png") => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw(&root, world, trace, title).map_err(|e| err(e.to_string()))?;
            root.present().map_err(|e| err(e.to_string()))
        }
        Some("svg") => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            draw(&root, world, trace, title).map_err(|e| err(e.to_string()))?;
            root.present().map_err(|e| err(e.to_string()))
        }
        _ => Err(err("the file name must end in .png or .svg".to_owned())),
    }
}

/// The result of drawing on a backend `DB`.
pub type DrawResult<T, DB> = Result<T, DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Draws the still parts of `world` on `root` under `title`: a white background, axes in
/// metres, the named areas, walls, passages, objects and the robot's start pose. Returns
/// the chart, in metres, on which a caller draws an episode's paths (registers the font).
pub fn draw_world<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    world: &World,
    title: &str,
) -> DrawResult<WorldChart<'a, DB>, DB> {
    register_font();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 22))
        .margin(10)
        .margin_right(20)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(0.0..world.width, 0.0..world.height)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .label_style((FONT, 14))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let area_colour = RGBColor(70, 130, 200);
    for a in &world.areas {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(a.min.x, a.min.y), (a.max.x, a.max.y)],
            area_colour.mix(0.06).filled(),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            a.name.clone(),
            (a.min.x + 0.15, a.max.y - 0.2),
            (FONT, 13).into_font().color(&area_colour),
        )))?;
    }
    let wall_px = ((world.wall_thickness * PIXELS_PER_METRE).round() as u32).max(2);
    for w in &world.walls {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(w.a.x, w.a.y), (w.b.x, w.b.y)],
            BLACK.stroke_width(wall_px),
        )))?;
    }
    for p in &world.passages {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(p.a.x, p.a.y), (p.b.x, p.b.y)],
            RGBColor(160, 160, 160).stroke_width(1),
        )))?;
    }
    let object_colour = RGBColor(230, 140, 20);
    for o in &world.objects {
        chart.draw_series(std::iter::once(Circle::new(
            (o.position.x, o.position.y),
            6,
            object_colour.filled(),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            o.name.clone(),
            (o.position.x + 0.15, o.position.y + 0.15),
            (FONT, 12).into_font(),
        )))?;
    }
    let s = world.robot_start;
    chart.draw_series(std::iter::once(Circle::new(
        (s.position.x, s.position.y),
        (0.2 * PIXELS_PER_METRE) as i32,
        ROBOT_COLOUR.stroke_width(2),
    )))?;
    chart.draw_series(std::iter::once(PathElement::new(
        vec![
            (s.position.x, s.position.y),
            (
                s.position.x + 0.4 * s.heading.cos(),
                s.position.y + 0.4 * s.heading.sin(),
            ),
        ],
        ROBOT_COLOUR.stroke_width(2),
    )))?;
    Ok(chart)
}

/// The colour of the robot's start pose (drawn by [`draw_world`]) and path.
pub const ROBOT_COLOUR: RGBColor = RGBColor(30, 60, 200);

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    world: &World,
    trace: Option<&Trace>,
    title: &str,
) -> DrawResult<(), DB> {
    let mut chart = draw_world(root, world, title)?;
    let obstacle_colour = RGBColor(200, 30, 30);
    let target_colour = RGBColor(30, 160, 60);
    let robot_colour = ROBOT_COLOUR;
    match trace {
        Some(t) => {
            for path in &t.obstacles {
                chart.draw_series(std::iter::once(PathElement::new(
                    path.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                    obstacle_colour.mix(0.5).stroke_width(1),
                )))?;
            }
            if !t.target.is_empty() {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        t.target.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                        target_colour.stroke_width(2),
                    )))?
                    .label("target")
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], target_colour)
                    });
            }
            chart
                .draw_series(std::iter::once(PathElement::new(
                    t.robot.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                    robot_colour.stroke_width(2),
                )))?
                .label("robot")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], robot_colour));
            chart.draw_series(
                t.collisions
                    .iter()
                    .map(|p| Cross::new((p.x, p.y), 6, obstacle_colour.stroke_width(2))),
            )?;
            chart
                .configure_series_labels()
                .label_font((FONT, 13))
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()?;
        }
        None => {
            for o in &world.obstacles {
                let pts: Vec<(f64, f64)> = match &o.motion {
                    crate::world::ObstacleMotion::Patrol(points) => points
                        .iter()
                        .chain(points.first())
                        .map(|p| (p.x, p.y))
                        .collect(),
                    crate::world::ObstacleMotion::Bounce { start, heading } => vec![
                        (start.x, start.y),
                        (start.x + heading.cos(), start.y + heading.sin()),
                    ],
                };
                let first = pts[0];
                chart.draw_series(std::iter::once(PathElement::new(
                    pts,
                    obstacle_colour.mix(0.6).stroke_width(1),
                )))?;
                chart.draw_series(std::iter::once(Circle::new(
                    first,
                    (o.radius * PIXELS_PER_METRE) as i32,
                    obstacle_colour.mix(0.7).filled(),
                )))?;
            }
            if let Some(t) = &world.target {
                chart.draw_series(std::iter::once(Circle::new(
                    (t.start.x, t.start.y),
                    (t.radius * PIXELS_PER_METRE) as i32,
                    target_colour.filled(),
                )))?;
            }
        }
    }
    Ok(())
}
