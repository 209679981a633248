//! One panel of a run's picture: a chart, and to its right a legend column drawn entry
//! by entry, so that no legend covers a line (plotters' own legend box sits on the chart).

use super::axis::Axis;
use super::linear_ticks::linear_ticks;
use super::log_ticks::log_ticks;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

pub const FONT: &str = "sans-serif";
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Pixels of the picture (x0, y0, x1, y1), the ends excluded.
pub type Rect = [i32; 4];

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub width: u32,
}

/// A dashed horizontal line; its dashes cycle through `colors` (the joints that share
/// a limit share its line, each dash in one joint's colour).
pub struct Level {
    pub value: f64,
    pub colors: Vec<RGBColor>,
    /// Shifts the dashes by this share of their period: two levels at one height both show.
    pub phase: f64,
}

pub enum Sample {
    Line(RGBColor),
    Dashes(Vec<RGBColor>),
    /// A heading of the entries below it.
    Text,
}

pub struct Entry {
    pub sample: Sample,
    pub label: String,
}

pub struct Panel {
    pub title: String,
    pub x_desc: String,
    pub y_desc: String,
    pub x: (f64, f64),
    /// The y axis; with `log`, in log10(y) (the points and levels stay in y).
    pub y: (f64, f64),
    pub log: bool,
    /// The range of the data's y values.
    pub data: (f64, f64),
    pub series: Vec<Series>,
    pub levels: Vec<Level>,
    pub legend: Vec<Entry>,
}

/// Where a panel was drawn.
pub struct Drawn {
    pub plot_area: Rect,
    pub legend_box: Option<Rect>,
}

const LEGEND_FONT: u32 = 13;
const ROW: i32 = 18;
/// A legend entry's sample line; its label follows a gap after it.
const SAMPLE: i32 = 28;
const GAP: i32 = 6;
/// Dashes across a chart, and the share of a dash's period it draws.
const DASHES: usize = 72;
const DASH: f64 = 0.65;
/// The legend's first row, level with the chart's top below its caption.
const LEGEND_TOP: i32 = 44;

pub fn error(e: impl std::fmt::Display) -> String {
    format!("cannot draw the plot: {e}")
}

fn rect(area: &DrawingArea<BitMapBackend, impl CoordTranslate>) -> Rect {
    let (x, y) = area.get_pixel_range();
    [x.start, y.start, x.end, y.end]
}

pub fn draw(area: &Area, panel: &Panel) -> Result<Drawn, String> {
    let style = TextStyle::from((FONT, LEGEND_FONT).into_font()).color(&BLACK);
    let mut widest = 0;
    for entry in &panel.legend {
        widest = widest.max(area.estimate_text_size(&entry.label, &style).map_err(error)?.0 as i32);
    }
    let (chart_area, legend_box) = if panel.legend.is_empty() {
        (area.clone(), None)
    } else {
        let width = area.dim_in_pixel().0 as i32;
        let (chart_area, legend_area) = area.split_horizontally(width - (widest + SAMPLE + 3 * GAP));
        (
            chart_area,
            Some(draw_legend(&legend_area, &panel.legend, &style)?),
        )
    };
    let mut builder = ChartBuilder::on(&chart_area);
    builder
        .caption(&panel.title, (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(64);
    let x = panel.x.0..panel.x.1;
    let y = panel.y.0..panel.y.1;
    let ticks = if panel.log {
        log_ticks(y.start, y.end)
    } else {
        linear_ticks(y.start, y.end)
    };
    let x_ticks = linear_ticks(x.start, x.end);
    let plot_area = chart(&mut builder, panel, Axis::new(x, x_ticks), Axis::new(y, ticks))?;
    Ok(Drawn {
        plot_area,
        legend_box,
    })
}

fn chart(
    builder: &mut ChartBuilder<'_, '_, BitMapBackend<'_>>,
    panel: &Panel,
    x: Axis,
    y: Axis,
) -> Result<Rect, String> {
    let (x0, x1) = panel.x;
    let mut chart = builder.build_cartesian_2d(x, y).map_err(error)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_desc)
        .y_desc(&panel.y_desc)
        .draw()
        .map_err(error)?;
    let to_axis = |v: f64| {
        if panel.log {
            v.max(10f64.powf(panel.y.0)).log10()
        } else {
            v
        }
    };
    for series in &panel.series {
        let points = series.points.iter().map(|&(t, v)| (t, to_axis(v)));
        chart
            .draw_series(LineSeries::new(points, series.color.stroke_width(series.width)))
            .map_err(error)?;
    }
    for level in &panel.levels {
        let y = to_axis(level.value);
        chart
            .draw_series(dashes(x0, x1, DASHES, &level.colors).map(|(a, b, color)| {
                let shift = level.phase * (x1 - x0) / DASHES as f64;
                PathElement::new(
                    vec![(a + shift, y), ((b + shift).min(x1), y)],
                    color.stroke_width(2),
                )
            }))
            .map_err(error)?;
    }
    Ok(rect(chart.plotting_area()))
}

/// The `count` dashes of a line from a to b: (start, end, colour), the colours in turn.
fn dashes(
    a: f64,
    b: f64,
    count: usize,
    colors: &[RGBColor],
) -> impl Iterator<Item = (f64, f64, RGBColor)> + '_ {
    let period = (b - a) / count as f64;
    (0..count).map(move |k| {
        let start = a + k as f64 * period;
        (start, start + DASH * period, colors[k % colors.len()])
    })
}

/// The entries one per row from the top; returns the box they fill.
fn draw_legend(area: &Area, entries: &[Entry], style: &TextStyle) -> Result<Rect, String> {
    let (width, height) = area.dim_in_pixel();
    // A long legend in a short panel packs its rows closer.
    let row = ROW.min((height as i32 - LEGEND_TOP) / entries.len().max(1) as i32);
    let centred = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (k, entry) in entries.iter().enumerate() {
        let y = LEGEND_TOP + k as i32 * row;
        let text_x = match &entry.sample {
            Sample::Text => GAP,
            Sample::Line(color) => {
                let line = PathElement::new(vec![(GAP, y), (SAMPLE, y)], color.stroke_width(2));
                area.draw(&line).map_err(error)?;
                SAMPLE + GAP
            }
            Sample::Dashes(colors) => {
                // Every colour at least once, and a gap to tell the sample from a line.
                let count = colors.len().max(2);
                for (a, b, color) in dashes(f64::from(GAP), f64::from(SAMPLE), count, colors) {
                    let dash =
                        PathElement::new(vec![(a as i32, y), (b.ceil() as i32, y)], color.stroke_width(2));
                    area.draw(&dash).map_err(error)?;
                }
                SAMPLE + GAP
            }
        };
        area.draw_text(&entry.label, &centred, (text_x, y))
            .map_err(error)?;
    }
    let [x0, y0, _, _] = rect(area);
    let rows = entries.len() as i32;
    Ok([
        x0,
        y0 + LEGEND_TOP - row / 2,
        x0 + width as i32,
        y0 + LEGEND_TOP + rows * row - row / 2,
    ])
}
