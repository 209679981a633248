//! The picture of a closed-loop run (PNG): the task error (position in m,
//! orientation in rad), |z| against the guarantee's sigma and c, the path of the
//! first two task coordinates against the desired one, the joint positions and
//! the drive torques. Each panel has one unit.

use super::recorder::Recorder;
use crate::contract::Guarantee;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// Columns of the record that carry a closed loop's roles.
pub struct PlotColumns {
    /// (column, is an angle) of each task error coordinate.
    pub task_error: Vec<(usize, bool)>,
    pub task_position: Option<Vec<usize>>,
    pub desired_position: Option<Vec<usize>>,
    pub joint_position: Option<Vec<usize>>,
    /// The units of the joint positions and torques, each once ("rad", or "rad, m").
    pub joint_position_unit: String,
    pub joint_torque: Option<Vec<usize>>,
    pub joint_torque_unit: String,
    /// +-tau_max per joint, drawn beside the torques (infinite ones are not).
    pub torque_limits: Option<Vec<f64>>,
    /// The columns of xi and v~, for |z|.
    pub state: Option<Vec<usize>>,
}

const FONT: &str = "sans-serif";
const COLORS: [RGBColor; 7] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
];

fn register_font() {
    // Embedded, so that the picture needs no fonts installed.
    let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

fn error(e: impl std::fmt::Display) -> String {
    format!("cannot draw the plot: {e}")
}

/// Draws the lines, the horizontal bounds and the legend on a chart.
/// The legend of a panel's labelled series.
fn draw_legend<'a, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<RangedCoordf64, Y>>,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()
        .map_err(error)
}

fn draw_lines<'a, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<RangedCoordf64, Y>>,
    lines: &[(String, Vec<(f64, f64)>)],
    bounds: &[Bound],
    (t0, t1): (f64, f64),
) -> Result<(), String> {
    for (k, (label, points)) in lines.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        chart
            .draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(2)))
            .map_err(error)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    for bound in bounds {
        let style = bound.color.stroke_width(2);
        let drawn = chart
            .draw_series(DashedLineSeries::new(
                [(t0, bound.value), (t1, bound.value)],
                12,
                6,
                style,
            ))
            .map_err(error)?;
        if !bound.label.is_empty() {
            drawn
                .label(&bound.label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        }
    }
    draw_legend(chart)
}

/// A horizontal line across a panel (a bound of the guarantee, a torque limit); without a
/// label it has no legend entry.
struct Bound {
    label: String,
    value: f64,
    color: RGBColor,
}

/// A panel of lines over time with horizontal bounds; `log` for a logarithmic y axis.
fn time_panel(
    area: &Area,
    title: &str,
    unit: &str,
    lines: &[(String, Vec<(f64, f64)>)],
    bounds: &[Bound],
    log: bool,
) -> Result<(), String> {
    let (t0, t1) = lines
        .iter()
        .flat_map(|(_, p)| p.iter().map(|(t, _)| *t))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
            (a.min(t), b.max(t))
        });
    let values = lines
        .iter()
        .flat_map(|(_, p)| p.iter().map(|(_, y)| *y))
        .chain(bounds.iter().map(|b| b.value));
    let (mut lo, mut hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if t1 <= t0 || !lo.is_finite() || !hi.is_finite() {
        return Ok(());
    }
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(title, (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(64);
    if log {
        // Six decades below the largest value: the start at zero error is off the scale.
        lo = lo.max(hi * 1e-6).max(1e-300);
        hi = hi.max(lo * 10.0);
        let clipped: Vec<(String, Vec<(f64, f64)>)> = lines
            .iter()
            .map(|(label, points)| {
                (
                    label.clone(),
                    points.iter().map(|&(t, y)| (t, y.max(lo))).collect(),
                )
            })
            .collect();
        let mut chart = builder
            .build_cartesian_2d(t0..t1, (lo / 2.0..hi * 2.0).log_scale())
            .map_err(error)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(unit)
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()
            .map_err(error)?;
        let lines = &clipped;
        draw_lines(&mut chart, lines, bounds, (t0, t1))
    } else {
        let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0));
        let mut chart = builder
            .build_cartesian_2d(t0..t1, lo - pad..hi + pad)
            .map_err(error)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(unit)
            .draw()
            .map_err(error)?;
        draw_lines(&mut chart, lines, bounds, (t0, t1))
    }
}

fn norm_series(recorder: &Recorder, columns: &[usize]) -> Vec<(f64, f64)> {
    recorder
        .rows()
        .map(|row| {
            (
                row[0],
                columns.iter().map(|&c| row[c] * row[c]).sum::<f64>().sqrt(),
            )
        })
        .collect()
}

fn series(recorder: &Recorder, columns: &[usize], name: &str) -> Vec<(String, Vec<(f64, f64)>)> {
    columns
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            (
                format!("{name}[{}]", i + 1),
                recorder.rows().map(|row| (row[0], row[c])).collect(),
            )
        })
        .collect()
}

/// The task path: the first two coordinates, desired and actual.
fn path_panel(area: &Area, recorder: &Recorder, actual: &[usize], desired: &[usize]) -> Result<(), String> {
    if actual.len() < 2 || desired.len() < 2 {
        return Ok(());
    }
    let pick =
        |cols: &[usize]| -> Vec<(f64, f64)> { recorder.rows().map(|r| (r[cols[0]], r[cols[1]])).collect() };
    let (a, d) = (pick(actual), pick(desired));
    let bounds = a.iter().chain(&d).fold(
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY),
        |(x0, x1, y0, y1), (x, y)| (x0.min(*x), x1.max(*x), y0.min(*y), y1.max(*y)),
    );
    let span = (bounds.1 - bounds.0).max(bounds.3 - bounds.2).max(1e-6) * 0.55;
    let (cx, cy) = ((bounds.0 + bounds.1) / 2.0, (bounds.2 + bounds.3) / 2.0);
    let mut chart = ChartBuilder::on(area)
        .caption("task path (coordinates 1, 2)", (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(64)
        .build_cartesian_2d(cx - span..cx + span, cy - span..cy + span)
        .map_err(error)?;
    chart
        .configure_mesh()
        .x_desc("x1 (m)")
        .y_desc("x2 (m)")
        .draw()
        .map_err(error)?;
    for (label, points, color) in [("desired", d, BLACK), ("actual", a, COLORS[0])] {
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(error)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    draw_legend(&mut chart)
}

pub fn plot(
    path: &Path,
    title: &str,
    recorder: &Recorder,
    columns: &PlotColumns,
    guarantee: Option<&Guarantee>,
) -> Result<(), String> {
    register_font();
    let root = BitMapBackend::new(path, (1400, 1300)).into_drawing_area();
    root.fill(&WHITE).map_err(error)?;
    let root = root.titled(title, (FONT, 22)).map_err(error)?;
    let areas = root.split_evenly((3, 2));
    let position: Vec<usize> = columns
        .task_error
        .iter()
        .filter(|(_, a)| !a)
        .map(|(c, _)| *c)
        .collect();
    let orientation: Vec<usize> = columns
        .task_error
        .iter()
        .filter(|(_, a)| *a)
        .map(|(c, _)| *c)
        .collect();
    let positive = |p: Vec<(f64, f64)>| p.into_iter().map(|(t, y)| (t, y.max(1e-300))).collect::<Vec<_>>();
    time_panel(
        &areas[0],
        "task position error |x~|",
        "m",
        &[(
            "|x~| (position)".into(),
            positive(norm_series(recorder, &position)),
        )],
        &[],
        true,
    )?;
    if !orientation.is_empty() {
        time_panel(
            &areas[1],
            "task orientation error",
            "rad",
            &[(
                "|x~| (roll, pitch, yaw)".into(),
                positive(norm_series(recorder, &orientation)),
            )],
            &[],
            true,
        )?;
    }
    if let (Some(actual), Some(desired)) = (&columns.task_position, &columns.desired_position) {
        path_panel(&areas[2], recorder, actual, desired)?;
    }
    if let Some(q) = &columns.joint_position {
        time_panel(
            &areas[3],
            "joint positions",
            &columns.joint_position_unit,
            &series(recorder, q, "q"),
            &[],
            false,
        )?;
    }
    if let Some(tau) = &columns.joint_torque {
        let limits: Vec<Bound> = columns
            .torque_limits
            .iter()
            .flatten()
            .enumerate()
            .filter(|(_, limit)| limit.is_finite())
            .flat_map(|(i, &limit)| {
                let color = COLORS[i % COLORS.len()];
                [
                    Bound {
                        label: format!("+-tau_max[{}] = {limit}", i + 1),
                        value: limit,
                        color,
                    },
                    Bound {
                        label: String::new(),
                        value: -limit,
                        color,
                    },
                ]
            })
            .collect();
        time_panel(
            &areas[4],
            "drive torques",
            &columns.joint_torque_unit,
            &series(recorder, tau, "tau"),
            &limits,
            false,
        )?;
    }
    if let Some(state) = &columns.state {
        let mut all: Vec<usize> = columns.task_error.iter().map(|(c, _)| *c).collect();
        all.extend(state);
        let bounds: Vec<Bound> = guarantee
            .map(|g| {
                vec![
                    Bound {
                        label: format!("sigma = {:.3e} (all t)", g.sigma),
                        value: g.sigma,
                        color: RED,
                    },
                    Bound {
                        label: format!("c = {:.3e} (t >= T = {:.3} s)", g.c, g.settling_time_sublevel),
                        value: g.c,
                        color: BLACK,
                    },
                ]
            })
            .unwrap_or_default();
        time_panel(
            &areas[5],
            "|z| = |(x~, xi, v~)| of the guarantee",
            "mixed (m, rad, rad s, rad/s)",
            &[("|z|".into(), positive(norm_series(recorder, &all)))],
            &bounds,
            true,
        )?;
    }
    root.present().map_err(error)
}
