//! The figures drawn: each [`crate::gait::figures`] result as a self-contained SVG, with
//! `plotters` (SVG backend, no default features).
//!
//! Without its `ttf` feature plotters needs no font files: text becomes SVG `<text>` in the
//! generic `sans-serif` family, which every SVG viewer resolves, and label sizes are estimated.
//! Plotters does not clip to the plotting area, so every region and curve is clipped to the
//! axes here first (axis ranges are the caller's).

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::gait::figures::{
    self as data, Basin, BasinEdge, CaptureCurve, Controllers, Coverage, DEFAULT_RESOLUTION,
    FeasibleRegion, Figure, SpeedInterval, SpeedRange,
};
use crate::gait::horizon::HorizonPlan;

/// Drawing failed (plotters reported an error: never expected for an in-memory SVG).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("drawing the figure failed: {0}")]
pub struct PlotError(String);

impl From<crate::gait::GaitError> for PlotError {
    /// A figure's data that could not be computed (for a drawing made of several).
    fn from(e: crate::gait::GaitError) -> Self {
        PlotError(e.to_string())
    }
}

/// The size of a one-panel figure, px.
const SIZE: (u32, u32) = (760, 520);
/// The size of Fig 3, two panels, px.
const SIZE_TWO_PANELS: (u32, u32) = (760, 760);
const FONT: &str = "sans-serif";
/// The paper's grey regions.
const GREY: RGBColor = RGBColor(200, 200, 200);
/// Fig 3's blue dashed push-off curve and red solid step-length curve.
const BLUE: RGBColor = RGBColor(20, 70, 200);
const RED: RGBColor = RGBColor(200, 20, 20);

type Point = (f64, f64);
type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError(format!("{e:?}"))
}

/// The rectangle of the axes, `[x0, x1] × [y0, y1]`.
#[derive(Debug, Clone, Copy)]
struct Frame {
    x: (f64, f64),
    y: (f64, f64),
}

impl Frame {
    /// A polygon clipped to the frame (Sutherland–Hodgman: one pass per side).
    fn clip_polygon(&self, polygon: &[Point]) -> Vec<Point> {
        let (x0, x1, y0, y1) = (self.x.0, self.x.1, self.y.0, self.y.1);
        let sides: [(&dyn Fn(Point) -> f64, bool); 4] = [
            (&|p: Point| p.0 - x0, true),
            (&|p: Point| x1 - p.0, true),
            (&|p: Point| p.1 - y0, false),
            (&|p: Point| y1 - p.1, false),
        ];
        let mut out: Vec<Point> = polygon.to_vec();
        for (inside, _) in sides {
            let input = std::mem::take(&mut out);
            let Some(&last) = input.last() else {
                return Vec::new();
            };
            let mut prev = last;
            for &cur in &input {
                let (dp, dc) = (inside(prev), inside(cur));
                if dc >= 0.0 {
                    if dp < 0.0 {
                        out.push(lerp(prev, cur, dp / (dp - dc)));
                    }
                    out.push(cur);
                } else if dp >= 0.0 {
                    out.push(lerp(prev, cur, dp / (dp - dc)));
                }
                prev = cur;
            }
        }
        out
    }

    /// A polyline clipped to the frame: the runs of it inside (segments cut where they cross
    /// a side, Liang–Barsky).
    fn clip_polyline(&self, line: &[Point]) -> Vec<Vec<Point>> {
        let mut runs: Vec<Vec<Point>> = Vec::new();
        let mut current: Vec<Point> = Vec::new();
        for pair in line.windows(2) {
            match self.clip_segment(pair[0], pair[1]) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        if current.len() > 1 {
                            runs.push(std::mem::take(&mut current));
                        }
                        current.clear();
                        current.push(a);
                    }
                    current.push(b);
                }
                None => {
                    if current.len() > 1 {
                        runs.push(std::mem::take(&mut current));
                    }
                    current.clear();
                }
            }
        }
        if current.len() > 1 {
            runs.push(current);
        }
        runs
    }

    fn clip_segment(&self, a: Point, b: Point) -> Option<(Point, Point)> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for (p, q) in [
            (-dx, a.0 - self.x.0),
            (dx, self.x.1 - a.0),
            (-dy, a.1 - self.y.0),
            (dy, self.y.1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        (t0 <= t1).then(|| (lerp(a, b, t0), lerp(a, b, t1)))
    }

    fn contains(&self, p: Point) -> bool {
        (self.x.0..=self.x.1).contains(&p.0) && (self.y.0..=self.y.1).contains(&p.1)
    }
}

fn lerp(a: Point, b: Point, t: f64) -> Point {
    (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
}

/// A chart with labelled axes on `area`.
fn chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    caption: &str,
    frame: Frame,
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, PlotError> {
    chart_with(area, caption, frame, (x_desc, 2), y_desc)
}

/// A chart with labelled axes on `area`, the x labels with `x_decimals` decimals.
fn chart_with<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    caption: &str,
    frame: Frame,
    (x_desc, x_decimals): (&str, usize),
    y_desc: &str,
) -> Result<Chart<'a, 'b>, PlotError> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FONT, 18))
        .margin(14)
        .x_label_area_size(52)
        .y_label_area_size(70)
        .build_cartesian_2d(frame.x.0..frame.x.1, frame.y.0..frame.y.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style((FONT, 15))
        .label_style((FONT, 13))
        .x_label_formatter(&|v| format!("{v:.x_decimals$}"))
        .y_label_formatter(&|v| format!("{v:.2}"))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// Draws a filled region (clipped to the frame), with a legend entry when `label` is given.
fn region(
    chart: &mut Chart<'_, '_>,
    frame: Frame,
    polygon: &[Point],
    color: RGBColor,
    label: Option<&str>,
) -> Result<(), PlotError> {
    let clipped = frame.clip_polygon(polygon);
    if clipped.len() < 3 {
        return Ok(());
    }
    let series = chart
        .draw_series(std::iter::once(Polygon::new(clipped, color.filled())))
        .map_err(err)?;
    if let Some(label) = label {
        series
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 22, y + 6)], color.filled()));
    }
    Ok(())
}

/// How a curve is stroked.
#[derive(Debug, Clone, Copy)]
enum Stroke {
    Solid,
    Dashed,
}

/// Draws a curve (clipped to the frame), with a legend entry when `label` is given.
fn curve(
    chart: &mut Chart<'_, '_>,
    frame: Frame,
    points: &[Point],
    color: RGBColor,
    stroke: Stroke,
    label: Option<&str>,
) -> Result<(), PlotError> {
    let style = color.stroke_width(3);
    let mut labelled = false;
    for run in frame.clip_polyline(points) {
        let series = match stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(run, style)),
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(run, 10, 6, style)),
        }
        .map_err(err)?;
        if let (Some(label), false) = (label, labelled) {
            labelled = true;
            series.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], color.stroke_width(3))
            });
        }
    }
    Ok(())
}

/// Draws a marked point with a text beside it, with a legend entry.
fn marker(
    chart: &mut Chart<'_, '_>,
    frame: Frame,
    at: Point,
    label: &str,
) -> Result<(), PlotError> {
    if !frame.contains(at) {
        return Ok(());
    }
    chart
        .draw_series(std::iter::once(Circle::new(at, 6, BLACK.filled())))
        .map_err(err)?
        .label(label)
        .legend(|(x, y)| Circle::new((x + 11, y), 5, BLACK.filled()));
    Ok(())
}

/// A text at a data point.
fn note(chart: &mut Chart<'_, '_>, frame: Frame, at: Point, text: &str) -> Result<(), PlotError> {
    if !frame.contains(at) {
        return Ok(());
    }
    chart
        .draw_series(std::iter::once(Text::new(
            text.to_owned(),
            at,
            (FONT, 14).into_font().color(&BLACK),
        )))
        .map_err(err)?;
    Ok(())
}

fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .margin(12)
        .draw()
        .map_err(err)
}

/// Renders into a string: `draw` gets the root area.
fn render(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw(&root)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn speed_frame(range: SpeedRange, y: (f64, f64)) -> Frame {
    Frame {
        x: (range.min(), range.max()),
        y,
    }
}

const SPEED_DESC: &str = "mid-stance speed w₀ (stance-leg angular speed, units of √(g/ℓ))";
const MEASURED_DESC: &str =
    "measured mid-stance speed wᵢ (stance-leg angular speed, units of √(g/ℓ))";

/// Fig 4: the feasible steady gaits (grey) below θ₀ = arccos((w₀² + 2)/3), the nominal marked.
/// On a slope ([`data::feasible_region_on_slope`]) the region between its lower and upper
/// boundaries.
///
/// # Errors
/// [`PlotError`] if plotters fails.
pub fn feasible_region(f: &FeasibleRegion) -> Result<String, PlotError> {
    // Room above the boundary for the legend.
    let frame = speed_frame(f.speeds, (0.0, 1.1));
    let boundary: Vec<Point> = f
        .boundary
        .iter()
        .map(|p| (p.midstance_speed, p.half_angle))
        .collect();
    let lower: Vec<Point> = f
        .lower
        .iter()
        .map(|p| (p.midstance_speed, p.half_angle))
        .collect();
    let mut polygon = boundary.clone();
    if lower.is_empty() {
        polygon.push((f.speeds.max(), 0.0));
        polygon.push((f.speeds.min(), 0.0));
    } else {
        polygon.extend(lower.iter().rev());
    }
    let on_slope = !lower.is_empty();
    let (title, region_label, boundary_label) = if on_slope {
        (
            format!(
                "Fig 4 on a slope of γ = {} rad: feasible steady gaits",
                f.slope
            ),
            "feasible: cos(θ₀ ∓ γ) > w₀² + 4 sin²((θ₀ ∓ γ)/2), P₀ ≥ 0, θ₀ > |γ|".to_owned(),
            "upper boundary θ₀ = arccos((w₀² + 2)/3) − |γ|".to_owned(),
        )
    } else {
        (
            "Fig 4: feasible steady gaits".to_owned(),
            "feasible: cos θ₀ > (w₀² + 2)/3 (Eqn 14, corrected)".to_owned(),
            "boundary θ₀ = arccos((w₀² + 2)/3)".to_owned(),
        )
    };
    render(SIZE, |root| {
        let mut c = chart(
            root,
            &title,
            frame,
            SPEED_DESC,
            "half inter-leg angle θ₀ (rad)",
        )?;
        region(&mut c, frame, &polygon, GREY, Some(&region_label))?;
        curve(
            &mut c,
            frame,
            &boundary,
            BLACK,
            Stroke::Solid,
            Some(&boundary_label),
        )?;
        if on_slope {
            let label = if f.slope < 0.0 {
                "lower boundary: passive gaits (P₀ = 0) or θ₀ = |γ|"
            } else {
                "lower boundary θ₀ = γ (shorter steps are too steep)"
            };
            curve(&mut c, frame, &lower, RED, Stroke::Dashed, Some(label))?;
        }
        let g = &f.nominal;
        marker(
            &mut c,
            frame,
            (g.midstance_speed, g.half_angle),
            &format!(
                "nominal gait (w₀ = {:.4}, θ₀ = {:.4})",
                g.midstance_speed, g.half_angle
            ),
        )?;
        legend(&mut c, SeriesLabelPosition::UpperRight)
    })
}

/// The grey bands of Fig 3: where the switching controller answers, full height.
fn bands(
    chart: &mut Chart<'_, '_>,
    frame: Frame,
    answers: &[SpeedInterval],
    label: Option<&str>,
) -> Result<(), PlotError> {
    for (k, i) in answers.iter().enumerate() {
        let (y0, y1) = frame.y;
        let rect = [
            (i.min_speed, y0),
            (i.max_speed, y0),
            (i.max_speed, y1),
            (i.min_speed, y1),
        ];
        region(chart, frame, &rect, GREY, label.filter(|_| k == 0))?;
    }
    Ok(())
}

/// The vertical line at the nominal speed.
fn nominal_line(chart: &mut Chart<'_, '_>, frame: Frame, w0: f64) -> Result<(), PlotError> {
    let line = [(w0, frame.y.0), (w0, frame.y.1)];
    for run in frame.clip_polyline(&line) {
        chart
            .draw_series(DashedLineSeries::new(run, 3, 4, BLACK.stroke_width(1)))
            .map_err(err)?;
    }
    Ok(())
}

/// Splits a sampled curve into the runs where it has values.
fn runs(points: impl Iterator<Item = (f64, Option<f64>)>) -> Vec<Vec<Point>> {
    let mut out: Vec<Vec<Point>> = vec![Vec::new()];
    for (x, y) in points {
        match y {
            Some(y) => out.last_mut().map(|r| r.push((x, y))).unwrap_or(()),
            None => {
                if out.last().is_some_and(|r| !r.is_empty()) {
                    out.push(Vec::new());
                }
            }
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

/// Fig 3: push-off control's P (blue dashed, top) and step-length control's θ (red solid,
/// bottom) against the measured speed; grey where the switching controller answers, white
/// where it has no one-step answer. On terrain ([`data::controllers_on`]) the titles say the
/// ground.
///
/// # Errors
/// [`PlotError`] if plotters fails.
pub fn controllers(c: &Controllers) -> Result<String, PlotError> {
    let (top, bottom) = controller_frames(&[c]);
    let suffix = ground_suffix(&c.ground);
    render(SIZE_TWO_PANELS, |root| {
        let (upper, lower) = root.split_vertically(SIZE_TWO_PANELS.1 / 2);
        draw_controllers((&upper, &lower), c, (top, bottom), &suffix)
    })
}

/// The controllers on a step up beside level ground: Fig 3 for `level` (left) and for
/// `step_up` (right, [`data::controllers_on`] with a step height), on the same axes.
///
/// # Errors
/// [`PlotError`] if plotters fails.
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::{controllers, controllers_on, paper_nominal, SpeedRange};
/// use compass_gait::gait::Ground;
/// let g = paper_nominal().unwrap();
/// let level = controllers(&g, SpeedRange::FULL, 41).unwrap();
/// let up = controllers_on(&g, SpeedRange::FULL, 41, &Ground::step(0.05).unwrap()).unwrap();
/// let svg = compass_gait::plot::controllers_on_step(&level, &up).unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains("step up"));
/// ```
pub fn controllers_on_step(
    level: &Controllers,
    step_up: &Controllers,
) -> Result<String, PlotError> {
    let (top, bottom) = controller_frames(&[level, step_up]);
    let size = (2 * SIZE_TWO_PANELS.0, SIZE_TWO_PANELS.1);
    render(size, |root| {
        let (left, right) = root.split_horizontally(SIZE_TWO_PANELS.0);
        for (area, c, suffix) in [
            (&left, level, " on level ground".to_owned()),
            (&right, step_up, ground_suffix(&step_up.ground)),
        ] {
            let (upper, lower) = area.split_vertically(SIZE_TWO_PANELS.1 / 2);
            draw_controllers((&upper, &lower), c, (top, bottom), &suffix)?;
        }
        Ok(())
    })
}

/// What the titles say of the ground: nothing on level ground.
fn ground_suffix(ground: &crate::gait::Ground) -> String {
    match (ground.step_height(), ground.slope_angle()) {
        (Some(h), _) if h > 0.0 => format!(", a step up of h = {h} ahead"),
        (Some(h), _) if h < 0.0 => format!(", a step down of h = {} ahead", -h),
        (_, Some(g)) if g != 0.0 => format!(", on a slope of γ = {g} rad"),
        _ => String::new(),
    }
}

/// The axes of Fig 3's two panels, with room above the curves of every figure for the legend.
fn controller_frames(figures: &[&Controllers]) -> (Frame, Frame) {
    let first = figures[0];
    let p_max = figures
        .iter()
        .flat_map(|c| c.samples.iter().filter_map(|s| s.push_off))
        .fold(first.nominal.push_off, f64::max);
    let theta_max = figures
        .iter()
        .flat_map(|c| c.samples.iter().filter_map(|s| s.half_angle))
        .fold(first.nominal.half_angle, f64::max);
    (
        speed_frame(first.speeds, (0.0, nice_ceiling(1.6 * p_max))),
        speed_frame(first.speeds, (0.0, nice_ceiling(1.6 * theta_max))),
    )
}

/// Fig 3's two panels of `c` on two areas.
fn draw_controllers(
    (upper, lower): (
        &DrawingArea<SVGBackend<'_>, Shift>,
        &DrawingArea<SVGBackend<'_>, Shift>,
    ),
    c: &Controllers,
    (top, bottom): (Frame, Frame),
    suffix: &str,
) -> Result<(), PlotError> {
    // The samples, and each curve's end points exactly at its edges.
    let with_edges = |values: Vec<(f64, Option<f64>)>, coverage: &Coverage| {
        let mut values = values;
        values.extend(
            coverage
                .edges
                .iter()
                .filter_map(|e| e.value.map(|v| (e.speed, Some(v)))),
        );
        values.sort_by(|a, b| a.0.total_cmp(&b.0));
        runs(values.into_iter())
    };
    let push_runs = with_edges(
        c.samples
            .iter()
            .map(|s| (s.measured_speed, s.push_off))
            .collect(),
        &c.push_off,
    );
    let step_runs = with_edges(
        c.samples
            .iter()
            .map(|s| (s.measured_speed, s.half_angle))
            .collect(),
        &c.step_length,
    );
    let w0 = c.target_speed;
    let none_label = c
        .switching
        .no_answer
        .iter()
        .rfind(|i| i.min_speed > w0)
        .map(|i| 0.5 * (i.min_speed + i.max_speed));
    let mut a = chart(
        upper,
        &format!("Fig 3a: push-off control (step length fixed at nominal){suffix}"),
        top,
        MEASURED_DESC,
        "push-off impulse P (units of M√(gℓ))",
    )?;
    bands(
        &mut a,
        top,
        &c.switching.answers,
        Some("switching controller answers"),
    )?;
    nominal_line(&mut a, top, w0)?;
    for (k, run) in push_runs.iter().enumerate() {
        curve(
            &mut a,
            top,
            run,
            BLUE,
            Stroke::Dashed,
            (k == 0).then_some("push-off control: P at θ = θ₀"),
        )?;
    }
    if let Some(x) = none_label {
        note(&mut a, top, (x - 0.08, 0.5 * top.y.1), "no one-step answer")?;
    }
    note(&mut a, top, (w0 + 0.01, 0.05 * top.y.1), "nominal w₀")?;
    legend(&mut a, SeriesLabelPosition::UpperLeft)?;

    let mut b = chart(
        lower,
        &format!("Fig 3b: step-length control (push-off fixed at nominal){suffix}"),
        bottom,
        MEASURED_DESC,
        "half inter-leg angle θ (rad)",
    )?;
    bands(
        &mut b,
        bottom,
        &c.switching.answers,
        Some("switching controller answers"),
    )?;
    nominal_line(&mut b, bottom, w0)?;
    for (k, run) in step_runs.iter().enumerate() {
        curve(
            &mut b,
            bottom,
            run,
            RED,
            Stroke::Solid,
            (k == 0).then_some("step-length control: θ at P = P₀"),
        )?;
    }
    if let Some(x) = none_label {
        note(
            &mut b,
            bottom,
            (x - 0.08, 0.5 * bottom.y.1),
            "no one-step answer",
        )?;
    }
    legend(&mut b, SeriesLabelPosition::UpperLeft)
}

/// A round number at or above `x` for an axis top.
fn nice_ceiling(x: f64) -> f64 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let step = 10f64.powf(x.log10().floor()) / 2.0;
    (x / step).ceil() * step
}

/// Fig 5: the one-step basin (grey) in the (wᵢ, wᵢ₊₁) plane, bounded by its four edges; the
/// steady gaits on the red dashed diagonal, the nominal marked.
///
/// # Errors
/// [`PlotError`] if plotters fails.
pub fn basin(b: &Basin) -> Result<String, PlotError> {
    let frame = Frame {
        x: (b.from_speeds.min(), b.from_speeds.max()),
        y: (b.to_speeds.min(), b.to_speeds.max()),
    };
    let boundary: Vec<Point> = b
        .edges
        .iter()
        .flat_map(|(_, points)| points.iter().map(|p| (p.from_speed, p.to_speed)))
        .collect();
    let right: Vec<Point> = b
        .edges
        .iter()
        .filter(|(e, _)| *e == BasinEdge::Right)
        .flat_map(|(_, points)| points.iter().map(|p| (p.from_speed, p.to_speed)))
        .collect();
    render(SIZE, |root| {
        let mut c = chart(
            root,
            "Fig 5: one-step basin of attraction",
            frame,
            "mid-stance speed now wᵢ (units of √(g/ℓ))",
            "mid-stance speed at the next step wᵢ₊₁ (units of √(g/ℓ))",
        )?;
        region(
            &mut c,
            frame,
            &boundary,
            GREY,
            Some("reachable in one step"),
        )?;
        curve(
            &mut c,
            frame,
            &right,
            BLACK,
            Stroke::Solid,
            Some("right edge: passive step at the Eqn 3 bound"),
        )?;
        curve(
            &mut c,
            frame,
            &[(0.0, 0.0), (1.0, 1.0)],
            RED,
            Stroke::Dashed,
            Some("steady walking wᵢ₊₁ = wᵢ"),
        )?;
        let w0 = b.nominal.midstance_speed;
        marker(
            &mut c,
            frame,
            (w0, w0),
            &format!("nominal gait (w₀ = {w0:.4})"),
        )?;
        note(
            &mut c,
            frame,
            (
                b.capture_speed - 0.02,
                frame.y.0 + 0.03 * (frame.y.1 - frame.y.0),
            ),
            &format!("{:.3}", b.capture_speed),
        )?;
        legend(&mut c, SeriesLabelPosition::UpperLeft)
    })
}

/// Fig 6: the capture step length against the mid-stance speed, ending at its edge.
///
/// # Errors
/// [`PlotError`] if plotters fails.
pub fn capture(c: &CaptureCurve) -> Result<String, PlotError> {
    let frame = speed_frame(c.speeds, (0.0, 1.6));
    let edge_length = 2.0 * c.edge_half_angle.sin();
    // As wᵢ → 0 the capture step shrinks to nothing (θ ≈ √(wᵢ/2)).
    let mut points: Vec<Point> = if c.speeds.min() == 0.0 {
        vec![(0.0, 0.0)]
    } else {
        Vec::new()
    };
    points.extend(
        c.samples
            .iter()
            .filter_map(|s| s.capture.map(|k| (s.measured_speed, k.step_length))),
    );
    if c.edge_speed <= c.speeds.max() {
        points.push((c.edge_speed, edge_length));
    }
    let beyond = [
        (c.edge_speed, frame.y.0),
        (c.speeds.max().max(c.edge_speed), frame.y.0),
        (c.speeds.max().max(c.edge_speed), frame.y.1),
        (c.edge_speed, frame.y.1),
    ];
    render(SIZE, |root| {
        let mut ch = chart(
            root,
            "Fig 6: one-step capture point",
            frame,
            MEASURED_DESC,
            "capture step length D = 2 sin θ (leg lengths ℓ)",
        )?;
        region(
            &mut ch,
            frame,
            &beyond,
            RGBColor(235, 235, 235),
            Some("no capture step (take-off before heel-strike, Eqn 3)"),
        )?;
        curve(
            &mut ch,
            frame,
            &points,
            BLACK,
            Stroke::Solid,
            Some("capture step length (P = 0, wᵢ₊₁ = 0)"),
        )?;
        marker(
            &mut ch,
            frame,
            (c.edge_speed, edge_length),
            &format!("edge: wᵢ = {:.4}, D = {edge_length:.4}", c.edge_speed),
        )?;
        legend(&mut ch, SeriesLabelPosition::UpperLeft)
    })
}

/// An N-step plan ([`crate::gait::horizon`]) by step: the mid-stance speed at each step's
/// start (and after the last), the push-off and the horizontal step length, with the ground's
/// profile beneath (the height of each stance foot); a reacting walker's plan beside it,
/// red dashed, when given.
///
/// # Errors
/// [`PlotError`] if plotters fails.
pub fn horizon_plan(
    plan: &HorizonPlan,
    reactive: Option<&HorizonPlan>,
) -> Result<String, PlotError> {
    let plans: Vec<(&HorizonPlan, RGBColor, Stroke, &str)> =
        std::iter::once((plan, BLUE, Stroke::Solid, "anticipating (the optimal plan)"))
            .chain(reactive.map(|r| {
                (
                    r,
                    RED,
                    Stroke::Dashed,
                    "reacting (nominal until the first step that is not level)",
                )
            }))
            .collect();
    let n = plan.steps.len();
    let x = (-0.5, n as f64 + 0.5);
    // Speeds at step starts k = 0..N (the last is the final speed); per-step values at k + ½.
    let speeds = |p: &HorizonPlan| -> Vec<Point> {
        let mut v: Vec<Point> = p
            .steps
            .iter()
            .enumerate()
            .map(|(k, s)| (k as f64, s.measured_speed))
            .collect();
        if let Some(last) = p.steps.last() {
            v.push((n as f64, last.next_speed));
        }
        v
    };
    let per_step = |p: &HorizonPlan, f: &dyn Fn(&crate::gait::Step) -> f64| -> Vec<Point> {
        p.steps
            .iter()
            .enumerate()
            .map(|(k, s)| (k as f64 + 0.5, f(s)))
            .collect()
    };
    let max_of = |pts: &[Vec<Point>]| pts.iter().flatten().map(|p| p.1).fold(0.0, f64::max);
    let all_speeds: Vec<Vec<Point>> = plans.iter().map(|p| speeds(p.0)).collect();
    let all_pushes: Vec<Vec<Point>> = plans
        .iter()
        .map(|p| per_step(p.0, &|s| s.push_off))
        .collect();
    let all_lengths: Vec<Vec<Point>> = plans
        .iter()
        .map(|p| per_step(p.0, &|s| s.step_length))
        .collect();
    // The ground: the stance foot's height, a stair over the steps.
    let mut ground: Vec<Point> = vec![(x.0, 0.0)];
    let mut height = 0.0;
    for (k, s) in plan.steps.iter().enumerate() {
        ground.push((k as f64 + 0.5, height));
        height += s.rise;
        ground.push((k as f64 + 0.5, height));
    }
    ground.push((x.1, height));
    let (lo, hi) = ground
        .iter()
        .fold((0.0_f64, 0.0_f64), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    let pad = 0.1 * (hi - lo).max(0.01);
    let panels = [
        (
            "mid-stance speed w",
            (0.0, nice_ceiling(1.6 * max_of(&all_speeds))),
            &all_speeds,
        ),
        (
            "push-off P",
            (0.0, nice_ceiling(1.3 * max_of(&all_pushes))),
            &all_pushes,
        ),
        (
            "step length D (ℓ)",
            (0.0, nice_ceiling(1.3 * max_of(&all_lengths))),
            &all_lengths,
        ),
    ];
    let size = (SIZE.0, 4 * SIZE.1 / 2);
    render(size, |root| {
        let areas = root.split_evenly((4, 1));
        for (i, (desc, y, series)) in panels.iter().enumerate() {
            let frame = Frame { x, y: *y };
            let caption = if i == 0 {
                format!("An optimal plan of {n} steps: speed, push-off and step length by step")
            } else {
                String::new()
            };
            let mut c = chart_with(&areas[i], &caption, frame, ("step", 0), desc)?;
            for ((_, color, stroke, label), pts) in plans.iter().zip(series.iter()) {
                curve(
                    &mut c,
                    frame,
                    pts,
                    *color,
                    *stroke,
                    (i == 0).then_some(*label),
                )?;
                c.draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(err)?;
            }
            if i == 0 {
                legend(&mut c, SeriesLabelPosition::UpperLeft)?;
            }
        }
        let frame = Frame {
            x,
            y: (lo - pad, hi + pad),
        };
        let mut c = chart_with(&areas[3], "", frame, ("step", 0), "ground height (ℓ)")?;
        let mut fill = ground.clone();
        fill.push((x.1, frame.y.0));
        fill.push((x.0, frame.y.0));
        region(&mut c, frame, &fill, GREY, None)?;
        curve(&mut c, frame, &ground, BLACK, Stroke::Solid, None)
    })
}

/// A figure for the paper's parameters ([`data::paper_nominal`], the whole axes, the default
/// resolution): what `GET /figures/{name}.svg` answers without a query, and what
/// `compass-gait figures` writes.
///
/// # Errors
/// [`PlotError`] if plotters fails or the paper's gait could not be solved (neither happens).
pub fn paper_figure(figure: Figure) -> Result<String, PlotError> {
    let nominal = data::paper_nominal().map_err(err)?;
    let (full, n) = (SpeedRange::FULL, DEFAULT_RESOLUTION);
    match figure {
        Figure::FeasibleRegion => {
            feasible_region(&data::feasible_region(&nominal, full, n).map_err(err)?)
        }
        Figure::Controllers => controllers(&data::controllers(&nominal, full, n).map_err(err)?),
        Figure::Basin => basin(&data::basin(&nominal, full, full, n, false).map_err(err)?),
        Figure::Capture => capture(&data::capture_curve(&nominal, full, n).map_err(err)?),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_polygon_is_clipped_to_the_frame() {
        let f = Frame {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
        };
        let clipped = f.clip_polygon(&[(-1.0, -1.0), (2.0, -1.0), (2.0, 2.0), (-1.0, 2.0)]);
        assert_eq!(clipped.len(), 4);
        assert!(clipped.iter().all(|&p| f.contains(p)));
    }

    #[test]
    fn a_polyline_leaving_the_frame_is_cut_into_runs() {
        let f = Frame {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
        };
        let runs = f.clip_polyline(&[(0.1, 0.5), (0.5, 2.0), (0.9, 0.5)]);
        assert_eq!(runs.len(), 2);
        assert!(runs.iter().flatten().all(|&p| f.contains(p)));
    }
}
