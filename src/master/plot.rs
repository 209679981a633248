//! The picture of a closed-loop run (PNG), in rows of panels, each of one unit and each
//! only when the run has its data: the task error (position in m, orientation in rad); the
//! task path against the desired one and the joint positions; the drive torques with
//! their limits and, when a guarantee is bound, |z| against its sigma and c (else the
//! drive's velocity error).

use super::plot_panel::{Area, Drawn, Entry, FONT, Level, Panel, Sample, Series, draw, error};
use super::recorder::Recorder;
use super::torque_scale::{TorqueScale, torque_scale};
use crate::contract::Guarantee;
use plotters::prelude::*;
use serde_json::{Value, json};
use std::path::Path;

/// Columns of the record that carry a closed loop's roles.
pub struct PlotColumns {
    /// (column, is an angle) of each task error coordinate.
    pub task_error: Vec<(usize, bool)>,
    pub task_position: Option<Vec<usize>>,
    pub desired_position: Option<Vec<usize>>,
    /// The names of the first two task coordinates ("x", "z"), the path's axes.
    pub path_axes: [&'static str; 2],
    pub joint_position: Option<Vec<usize>>,
    /// The units of the joint positions and torques, each once ("rad", or "rad, m").
    pub joint_position_unit: String,
    pub joint_torque: Option<Vec<usize>>,
    pub joint_torque_unit: String,
    /// tau_max per joint (infinite ones have no line).
    pub torque_limits: Option<Vec<f64>>,
    pub drive_integral: Option<Vec<usize>>,
    pub velocity_error: Option<Vec<usize>>,
    pub velocity_error_unit: String,
    /// The units z = (x~, xi, v~) adds up, each once.
    pub state_unit: String,
}

/// What was drawn where, for a reader of the picture that is not a person.
pub struct Figure {
    pub size: (u32, u32),
    pub panels: Vec<PanelFacts>,
    /// The torque limits' groups (none without limits).
    pub torque_limits: Option<TorqueScale>,
}

pub struct PanelFacts {
    pub title: String,
    pub drawn: Drawn,
    /// The y axis' range and the data's, in the axis' unit.
    pub y_range: (f64, f64),
    pub data_range: (f64, f64),
    pub log: bool,
    pub series: Vec<(String, RGBColor)>,
    pub levels: Vec<(f64, Vec<RGBColor>)>,
}

// matplotlib's tab10, so that the Python studies' colours match.
const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
const SIZE: (u32, u32) = (1400, 1300);
/// A log panel shows at most this many decades below its largest value.
const LOG_DECADES: f64 = 6.0;

fn register_font() {
    // Embedded, so that the picture needs no fonts installed.
    let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
}

fn color(j: usize) -> RGBColor {
    COLORS[j % COLORS.len()]
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        })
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

/// One line per column, `name[i]` in joint i's colour.
fn joint_series(recorder: &Recorder, columns: &[usize], name: &str) -> Vec<Series> {
    columns
        .iter()
        .enumerate()
        .map(|(j, &c)| Series {
            label: format!("{name}[{}]", j + 1),
            points: recorder.rows().map(|row| (row[0], row[c])).collect(),
            color: color(j),
            width: 2,
        })
        .collect()
}

fn entries(series: &[Series]) -> Vec<Entry> {
    series
        .iter()
        .map(|s| Entry {
            sample: Sample::Line(s.color),
            label: s.label.clone(),
        })
        .collect()
}

/// A panel over the run's time.
struct TimePanel {
    title: String,
    unit: String,
    series: Vec<Series>,
    levels: Vec<Level>,
    legend: Vec<Entry>,
}

impl TimePanel {
    fn new(title: &str, unit: &str, series: Vec<Series>) -> Self {
        // One line needs no legend: the title names it.
        let legend = if series.len() > 1 {
            entries(&series)
        } else {
            Vec::new()
        };
        Self {
            title: title.into(),
            unit: unit.into(),
            series,
            levels: Vec::new(),
            legend,
        }
    }

    fn time(&self) -> (f64, f64) {
        let (t0, t1) = range(self.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
        // A single point still gets an axis.
        (t0, if t1 > t0 { t1 } else { t0 + 1.0 })
    }

    fn data(&self) -> (f64, f64) {
        range(self.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)))
    }

    /// The y axis spans the data and the levels, 5 % beyond.
    fn linear(self, y: Option<(f64, f64)>) -> Option<Panel> {
        let data = self.data();
        let (lo, hi) = y.unwrap_or_else(|| {
            let (lo, hi) = range(
                [data.0, data.1]
                    .into_iter()
                    .chain(self.levels.iter().map(|l| l.value)),
            );
            let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(lo.abs()).max(1e-300));
            (lo - pad, hi + pad)
        });
        self.panel((lo, hi), false, data)
    }

    /// The y axis in decades: from the smallest positive value, at most LOG_DECADES below
    /// the largest (the start at zero error is off it), at least one decade.
    fn log(self) -> Option<Panel> {
        let (lo, hi) = range(
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .chain(self.levels.iter().map(|l| l.value))
                .filter(|&v| v > 0.0)
                .map(f64::log10),
        );
        if !hi.is_finite() {
            return self.linear(None);
        }
        let lo = lo.max(hi - LOG_DECADES).min(hi - 0.6);
        let data = self.data();
        self.panel((lo - 0.2, hi + 0.2), true, data)
    }

    fn panel(self, y: (f64, f64), log: bool, data: (f64, f64)) -> Option<Panel> {
        if !data.0.is_finite() {
            return None;
        }
        let x = self.time();
        let panel = Panel {
            title: self.title,
            x_desc: "time (s)".into(),
            y_desc: self.unit,
            x,
            y,
            log,
            data,
            series: self.series,
            levels: self.levels,
            legend: self.legend,
        };
        Some(panel)
    }
}

/// The task path: the first two coordinates, actual under desired, on equal axes.
fn path_panel(recorder: &Recorder, actual: &[usize], desired: &[usize], axes: [&str; 2]) -> Option<Panel> {
    if actual.len() < 2 || desired.len() < 2 {
        return None;
    }
    let pick =
        |cols: &[usize]| -> Vec<(f64, f64)> { recorder.rows().map(|r| (r[cols[0]], r[cols[1]])).collect() };
    let (a, d) = (pick(actual), pick(desired));
    let (x0, x1) = range(a.iter().chain(&d).map(|p| p.0));
    let (y0, y1) = range(a.iter().chain(&d).map(|p| p.1));
    if !x0.is_finite() || !y0.is_finite() {
        return None;
    }
    let span = (x1 - x0).max(y1 - y0).max(1e-6) * 0.55;
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let series = vec![
        Series {
            label: "actual".into(),
            points: a,
            color: COLORS[0],
            width: 4,
        },
        Series {
            label: "desired".into(),
            points: d,
            color: BLACK,
            width: 1,
        },
    ];
    let panel = Panel {
        title: format!("task path ({}, {})", axes[0], axes[1]),
        x_desc: format!("{} (m)", axes[0]),
        y_desc: format!("{} (m)", axes[1]),
        x: (cx - span, cx + span),
        y: (cy - span, cy + span),
        log: false,
        data: (y0, y1),
        legend: entries(&series),
        series,
        levels: Vec::new(),
    };
    Some(panel)
}

/// The torques, each joint's limit in its colour where the axis reaches it.
fn torque_panel(
    recorder: &Recorder,
    columns: &PlotColumns,
    tau: &[usize],
) -> (TimePanel, Option<TorqueScale>) {
    let mut panel = TimePanel::new(
        "drive torques",
        &columns.joint_torque_unit,
        joint_series(recorder, tau, "tau"),
    );
    panel.legend = entries(&panel.series);
    let Some(limits) = &columns.torque_limits else {
        return (panel, None);
    };
    let scale = torque_scale(panel.data(), limits);
    let mut off_scale = Vec::new();
    for group in &scale.groups {
        let colors: Vec<RGBColor> = group.joints.iter().map(|&j| color(j)).collect();
        for (drawn, value) in [
            (group.upper_drawn, group.value),
            (group.lower_drawn, -group.value),
        ] {
            if drawn {
                panel.levels.push(Level {
                    value,
                    colors: colors.clone(),
                    phase: 0.0,
                });
            }
        }
        let sample = || Sample::Dashes(colors.clone());
        if let Some(label) = group.drawn_label("tau") {
            panel.legend.push(Entry {
                sample: sample(),
                label,
            });
        }
        if let Some(label) = group.off_scale_label("tau") {
            off_scale.push(Entry {
                sample: sample(),
                label,
            });
        }
    }
    if !off_scale.is_empty() {
        panel.legend.push(Entry {
            sample: Sample::Text,
            label: "off scale:".into(),
        });
        panel.legend.extend(off_scale);
    }
    (panel, Some(scale))
}

/// |z| = |(x~, xi, v~)| against the guarantee's sigma (all t) and c (after T).
fn z_panel(
    recorder: &Recorder,
    columns: &PlotColumns,
    xi: &[usize],
    v: &[usize],
    g: &Guarantee,
) -> TimePanel {
    let mut all: Vec<usize> = columns.task_error.iter().map(|(c, _)| *c).collect();
    all.extend(xi);
    all.extend(v);
    let z = Series {
        label: "|z|".into(),
        points: norm_series(recorder, &all),
        color: COLORS[0],
        width: 2,
    };
    let mut panel = TimePanel::new(
        "|z| = |(x~, xi, v~)| against the guarantee",
        &format!("|z| (mixed: {})", columns.state_unit),
        vec![z],
    );
    panel.levels = vec![
        // sigma and c are often close: c's dashes fall in sigma's gaps.
        Level {
            value: g.sigma,
            colors: vec![RED],
            phase: 0.0,
        },
        Level {
            value: g.c,
            colors: vec![BLACK],
            phase: 0.5,
        },
    ];
    panel.legend = vec![
        Entry {
            sample: Sample::Line(COLORS[0]),
            label: "|z|".into(),
        },
        Entry {
            sample: Sample::Dashes(vec![RED]),
            label: format!("sigma = {:.3e} (all t)", g.sigma),
        },
        Entry {
            sample: Sample::Dashes(vec![BLACK]),
            label: format!("c = {:.3e} (t ≥ T = {:.3} s)", g.c, g.settling_time_sublevel),
        },
    ];
    panel
}

/// The panels of the run, row by row; a row without data is left out.
fn panels(
    recorder: &Recorder,
    columns: &PlotColumns,
    guarantee: Option<&Guarantee>,
) -> (Vec<Vec<Panel>>, Option<TorqueScale>) {
    let error_columns = |angle: bool| -> Vec<usize> {
        columns
            .task_error
            .iter()
            .filter(|(_, a)| *a == angle)
            .map(|(c, _)| *c)
            .collect()
    };
    let error_panel = |title: &str, unit: &str, label: &str, cols: Vec<usize>| {
        let series = Series {
            label: label.into(),
            points: norm_series(recorder, &cols),
            color: COLORS[0],
            width: 2,
        };
        (!cols.is_empty())
            .then(|| TimePanel::new(title, unit, vec![series]).log())
            .flatten()
    };
    let errors = vec![
        error_panel("task position error |x~|", "m", "|x~|", error_columns(false)),
        error_panel(
            "task orientation error |x~| (roll, pitch, yaw)",
            "rad",
            "|x~|",
            error_columns(true),
        ),
    ];
    let path = match (&columns.task_position, &columns.desired_position) {
        (Some(a), Some(d)) => path_panel(recorder, a, d, columns.path_axes),
        _ => None,
    };
    let joints = columns.joint_position.as_ref().and_then(|q| {
        TimePanel::new(
            "joint positions",
            &columns.joint_position_unit,
            joint_series(recorder, q, "q"),
        )
        .linear(None)
    });
    let (torques, scale) = match &columns.joint_torque {
        Some(tau) => {
            let (panel, scale) = torque_panel(recorder, columns, tau);
            let y = scale.as_ref().map(|s| s.range);
            let panel = panel.linear(y);
            // A run without torque data draws no limits either.
            let scale = scale.filter(|_| panel.is_some());
            (panel, scale)
        }
        None => (None, None),
    };
    let state = match (guarantee, &columns.drive_integral, &columns.velocity_error) {
        (Some(g), Some(xi), Some(v)) => z_panel(recorder, columns, xi, v, g).log(),
        (None, _, Some(v)) => TimePanel::new(
            "drive velocity error v~",
            &columns.velocity_error_unit,
            joint_series(recorder, v, "v~"),
        )
        .linear(None),
        _ => None,
    };
    let rows = [errors, vec![path, joints], vec![torques, state]]
        .into_iter()
        .map(|row| row.into_iter().flatten().collect::<Vec<_>>())
        .filter(|row| !row.is_empty())
        .collect();
    (rows, scale)
}

/// Draws the run into the PNG `path`; returns what was drawn where.
pub fn plot(
    path: &Path,
    title: &str,
    recorder: &Recorder,
    columns: &PlotColumns,
    guarantee: Option<&Guarantee>,
) -> Result<Figure, String> {
    register_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(error)?;
    let root = root.titled(title, (FONT, 22)).map_err(error)?;
    let (rows, torque_limits) = panels(recorder, columns, guarantee);
    let mut facts = Vec::new();
    for (row, area) in rows.iter().zip(root.split_evenly((rows.len().max(1), 1))) {
        let areas: Vec<Area> = area.split_evenly((1, row.len()));
        for (panel, area) in row.iter().zip(&areas) {
            let drawn = draw(area, panel)?;
            let decades = |(lo, hi): (f64, f64)| {
                if panel.log {
                    (10f64.powf(lo), 10f64.powf(hi))
                } else {
                    (lo, hi)
                }
            };
            facts.push(PanelFacts {
                title: panel.title.clone(),
                drawn,
                y_range: decades(panel.y),
                data_range: panel.data,
                log: panel.log,
                series: panel.series.iter().map(|s| (s.label.clone(), s.color)).collect(),
                levels: panel.levels.iter().map(|l| (l.value, l.colors.clone())).collect(),
            });
        }
    }
    root.present().map_err(error)?;
    Ok(Figure {
        size: SIZE,
        panels: facts,
        torque_limits,
    })
}

fn rgb(c: &RGBColor) -> Value {
    json!([c.0, c.1, c.2])
}

impl Figure {
    pub fn to_json(&self) -> Value {
        let panels: Vec<Value> = self
            .panels
            .iter()
            .map(|p| {
                json!({
                    "title": p.title,
                    "plot_area": p.drawn.plot_area,
                    "legend_box": p.drawn.legend_box,
                    "y_range": [p.y_range.0, p.y_range.1],
                    "data_range": [p.data_range.0, p.data_range.1],
                    "log": p.log,
                    "series": p.series.iter().map(|(l, c)| json!({"label": l, "color": rgb(c)})).collect::<Vec<_>>(),
                    "levels": p.levels.iter().map(|(v, cs)| json!({"value": v, "colors": cs.iter().map(rgb).collect::<Vec<_>>()})).collect::<Vec<_>>(),
                })
            })
            .collect();
        let limits = self.torque_limits.as_ref().map(|s| {
            s.groups
                .iter()
                .map(|g| {
                    json!({
                        "joints": g.joints.iter().map(|j| j + 1).collect::<Vec<_>>(),
                        "value": g.value,
                        "upper_drawn": g.upper_drawn,
                        "lower_drawn": g.lower_drawn,
                    })
                })
                .collect::<Vec<_>>()
        });
        json!({
            "size": [self.size.0, self.size.1],
            "panels": panels,
            "torque_limits": limits,
        })
    }
}
