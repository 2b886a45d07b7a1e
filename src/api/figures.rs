//! `GET /figures/{feasible-region,controllers,basin,capture}` (JSON, or CSV with
//! `Accept: text/csv`) and `GET /figures/{name}.svg`: the paper's Figs 4, 3, 5 and 6.
//!
//! Query parameters are validated like bodies: unknown ones are rejected, and each bad value is
//! reported with the pointer `/name`.

// utoipa's schema bounds take literals only.
#![allow(clippy::approx_constant)]

use std::fmt::Write as _;

use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::blocking;
use super::error::{ApiError, ReasonCode};
use super::model::{self, Errors, GaitIn, GaitOut, StrategyUsed};
use super::negotiate::{Format, csv_cell, csv_response};
use super::query::ApiQuery;
use crate::gait::figures::{
    self, Basin, CaptureCurve, Controllers, Coverage, DEFAULT_RESOLUTION, FeasibleRegion,
    MAX_CURVE_RESOLUTION, MAX_GRID_RESOLUTION, PAPER_GRAVITY_MPS2, PAPER_LEG_LENGTH_M, SpeedRange,
};
use crate::gait::{GaitSpec, Units};
use crate::plot;

/// The media type of the drawn figures.
pub const IMAGE_SVG: &str = "image/svg+xml";

macro_rules! figure_query {
    ($(#[$meta:meta])* $name:ident { $($(#[$fmeta:meta])* $field:ident : $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Default, PartialEq, Deserialize, IntoParams)]
        #[serde(deny_unknown_fields)]
        #[into_params(parameter_in = Query)]
        pub struct $name {
            /// Nominal gait: θ₀, rad. Name the nominal gait like a `gait` object, by exactly two
            /// quantities (or `human_speed_mps` alone); default the paper's §5.1 human gait
            /// (1.3 m/s, g = 10 m/s², ℓ = 1 m).
            #[param(exclusive_minimum = 0.0, exclusive_maximum = 1.5707963267948966)]
            pub half_angle: Option<f64>,
            /// Nominal gait: 2θ₀, rad.
            #[param(exclusive_minimum = 0.0, exclusive_maximum = 3.141592653589793)]
            pub interleg_angle: Option<f64>,
            /// Nominal gait: D₀ = 2 sin θ₀ (leg lengths).
            #[param(exclusive_minimum = 0.0, exclusive_maximum = 2.0)]
            pub step_length: Option<f64>,
            /// Nominal gait: w₀.
            #[param(exclusive_minimum = 0.0, maximum = 1e6)]
            pub midstance_speed: Option<f64>,
            /// Nominal gait: P₀.
            #[param(exclusive_minimum = 0.0, maximum = 1e6)]
            pub push_off: Option<f64>,
            /// Nominal gait: V₀.
            #[param(exclusive_minimum = 0.0, maximum = 1e6)]
            pub speed: Option<f64>,
            /// Nominal gait: T₀.
            #[param(exclusive_minimum = 0.0, maximum = 1e6)]
            pub step_time: Option<f64>,
            /// Nominal gait: the §5.1 human gait at this walking speed, m/s (alone).
            #[param(exclusive_minimum = 0.0, maximum = 1e6, example = 1.3)]
            pub human_speed_mps: Option<f64>,
            /// Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
            #[param(minimum = 1e-12, maximum = 1e12)]
            pub leg_length_m: Option<f64>,
            /// Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
            #[param(minimum = 1e-12, maximum = 1e12)]
            pub gravity_mps2: Option<f64>,
            $($(#[$fmeta])* pub $field: $ty,)*
        }

        impl $name {
            /// The nominal gait named, or the paper's.
            fn nominal(&self, errors: &mut Errors) -> Option<GaitSpec> {
                let gait = GaitIn {
                    half_angle: self.half_angle,
                    interleg_angle: self.interleg_angle,
                    step_length: self.step_length,
                    midstance_speed: self.midstance_speed,
                    push_off: self.push_off,
                    speed: self.speed,
                    step_time: self.step_time,
                    human_speed_mps: self.human_speed_mps,
                };
                let units = Units::new(
                    self.leg_length_m.unwrap_or(PAPER_LEG_LENGTH_M),
                    self.gravity_mps2.unwrap_or(PAPER_GRAVITY_MPS2),
                    1.0,
                );
                let units = errors.solver("", units)?;
                let gait = if gait == GaitIn::default() {
                    GaitIn {
                        human_speed_mps: Some(figures::PAPER_HUMAN_SPEED_MPS),
                        ..GaitIn::default()
                    }
                } else {
                    gait
                };
                model::gait_spec(&gait, &units, "", errors)
            }
        }
    };
}

figure_query!(
    /// The query of Figs 4, 3 and 6: the nominal gait, the speed axis, the resolution.
    CurveQuery {
        /// The smallest speed on the horizontal axis (default 0).
        #[param(minimum = 0.0, maximum = 1.0)]
        min_speed: Option<f64>,
        /// The largest speed on the horizontal axis (default 1).
        #[param(minimum = 0.0, maximum = 1.0)]
        max_speed: Option<f64>,
        /// Samples along the axis, both ends included (default 201).
        #[param(minimum = 2, maximum = 10001)]
        resolution: Option<usize>,
    }
);

figure_query!(
    /// The query of Fig 5: the nominal gait, the two speed axes, the resolution and the grid.
    BasinQuery {
        /// The smallest wᵢ on the horizontal axis (default 0).
        #[param(minimum = 0.0, maximum = 1.0)]
        min_from_speed: Option<f64>,
        /// The largest wᵢ on the horizontal axis (default 1).
        #[param(minimum = 0.0, maximum = 1.0)]
        max_from_speed: Option<f64>,
        /// The smallest wᵢ₊₁ on the vertical axis (default 0).
        #[param(minimum = 0.0, maximum = 1.0)]
        min_to_speed: Option<f64>,
        /// The largest wᵢ₊₁ on the vertical axis (default 1).
        #[param(minimum = 0.0, maximum = 1.0)]
        max_to_speed: Option<f64>,
        /// Samples along the right edge, and with `grid` per grid axis (default 201; at most
        /// 10001, or 1000 with a grid).
        #[param(minimum = 2, maximum = 10001)]
        resolution: Option<usize>,
        /// Also compute the reachable/unreachable grid, `resolution` × `resolution` cells over
        /// the axes (JSON and CSV only; default false).
        grid: Option<bool>,
    }
);

/// A validated curve query.
struct CurveInput {
    nominal: GaitSpec,
    speeds: SpeedRange,
    resolution: usize,
}

impl TryFrom<CurveQuery> for CurveInput {
    type Error = ApiError;
    fn try_from(q: CurveQuery) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let nominal = q.nominal(&mut errors);
        let speeds = errors.solver(
            "",
            SpeedRange::new(
                q.min_speed.unwrap_or(0.0),
                q.max_speed.unwrap_or(1.0),
                ("min_speed", "max_speed"),
            ),
        );
        let resolution = errors.solver(
            "",
            figures::resolution(
                q.resolution.unwrap_or(DEFAULT_RESOLUTION),
                MAX_CURVE_RESOLUTION,
            ),
        );
        errors.finish(|| ())?;
        match (nominal, speeds, resolution) {
            (Some(nominal), Some(speeds), Some(resolution)) => Ok(CurveInput {
                nominal,
                speeds,
                resolution,
            }),
            _ => Err(ApiError::Internal),
        }
    }
}

/// A validated basin query.
struct BasinInput {
    nominal: GaitSpec,
    from: SpeedRange,
    to: SpeedRange,
    resolution: usize,
    grid: bool,
}

impl TryFrom<BasinQuery> for BasinInput {
    type Error = ApiError;
    fn try_from(q: BasinQuery) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let nominal = q.nominal(&mut errors);
        let from = errors.solver(
            "",
            SpeedRange::new(
                q.min_from_speed.unwrap_or(0.0),
                q.max_from_speed.unwrap_or(1.0),
                ("min_from_speed", "max_from_speed"),
            ),
        );
        let to = errors.solver(
            "",
            SpeedRange::new(
                q.min_to_speed.unwrap_or(0.0),
                q.max_to_speed.unwrap_or(1.0),
                ("min_to_speed", "max_to_speed"),
            ),
        );
        let grid = q.grid.unwrap_or(false);
        let max = if grid {
            MAX_GRID_RESOLUTION
        } else {
            MAX_CURVE_RESOLUTION
        };
        let resolution = errors.solver(
            "",
            figures::resolution(q.resolution.unwrap_or(DEFAULT_RESOLUTION), max),
        );
        errors.finish(|| ())?;
        match (nominal, from, to, resolution) {
            (Some(nominal), Some(from), Some(to), Some(resolution)) => Ok(BasinInput {
                nominal,
                from,
                to,
                resolution,
                grid,
            }),
            _ => Err(ApiError::Internal),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Answers

/// A point of Fig 4's boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct GaitPointOut {
    /// w₀.
    pub midstance_speed: f64,
    /// θ₀ = arccos((w₀² + 2)/3), rad.
    pub half_angle: f64,
}

/// Fig 4: the feasible steady gaits `0 < θ₀ < arccos((w₀² + 2)/3)`, `0 < w₀ < 1` (the
/// corrected Eqn 14), and the nominal gait in it.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct FeasibleRegionOut {
    /// The gait marked (the paper's: human walking, §5.1).
    pub nominal: GaitOut,
    /// The w₀ axis, from.
    pub min_speed: f64,
    /// The w₀ axis, to.
    pub max_speed: f64,
    /// The boundary θ₀(w₀) at each sampled w₀; the feasible gaits lie below it.
    pub boundary: Vec<GaitPointOut>,
}

impl From<&FeasibleRegion> for FeasibleRegionOut {
    fn from(f: &FeasibleRegion) -> Self {
        FeasibleRegionOut {
            nominal: GaitOut::new(&f.nominal, None),
            min_speed: f.speeds.min(),
            max_speed: f.speeds.max(),
            boundary: f
                .boundary
                .iter()
                .map(|p| GaitPointOut {
                    midstance_speed: p.midstance_speed,
                    half_angle: p.half_angle,
                })
                .collect(),
        }
    }
}

/// A range of measured speeds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct SpeedIntervalOut {
    /// From.
    pub min_speed: f64,
    /// To.
    pub max_speed: f64,
}

/// A speed where a controller starts or stops answering.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct EdgeOut {
    /// wᵢ at the edge.
    pub speed: f64,
    /// What `POST /control` answers just beyond it, on the side without an answer.
    pub reason: ReasonCode,
    /// The controller's output at the edge, a hair (1e-10 relative) inside the side with an
    /// answer: P for push-off control, θ for step-length control (for the switching controller,
    /// that of the controller it uses there).
    pub value: Option<f64>,
}

/// Where a controller answers on the axis.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct CoverageOut {
    /// The speeds where it answers (`POST /control` gives a step).
    pub answers: Vec<SpeedIntervalOut>,
    /// The speeds where it has none (`POST /control` answers 422).
    pub no_answer: Vec<SpeedIntervalOut>,
    /// The edges between the two, computed from the model (bracketed roots).
    pub edges: Vec<EdgeOut>,
}

impl From<&Coverage> for CoverageOut {
    fn from(c: &Coverage) -> Self {
        let interval = |i: &figures::SpeedInterval| SpeedIntervalOut {
            min_speed: i.min_speed,
            max_speed: i.max_speed,
        };
        CoverageOut {
            answers: c.answers.iter().map(interval).collect(),
            no_answer: c.no_answer.iter().map(interval).collect(),
            edges: c
                .edges
                .iter()
                .map(|e| EdgeOut {
                    speed: e.speed,
                    reason: e.reason.into(),
                    value: e.value,
                })
                .collect(),
        }
    }
}

/// One measured speed of Fig 3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct ControllerSampleOut {
    /// wᵢ.
    pub measured_speed: f64,
    /// Push-off control's P (θ = θ₀); null where it has no answer.
    pub push_off: Option<f64>,
    /// Step-length control's θ (P = P₀), rad; null where it has no answer.
    pub half_angle: Option<f64>,
    /// The controller the switching controller uses; null where it has no answer.
    pub switching: Option<StrategyUsed>,
}

/// Fig 3: push-off control's P and step-length control's θ against the measured speed wᵢ,
/// and where each controller, and the switching controller, answers.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct ControllersOut {
    /// The gait controlled around.
    pub nominal: GaitOut,
    /// w* = w₀, the speed every step aims at.
    pub target_speed: f64,
    /// The wᵢ axis, from.
    pub min_speed: f64,
    /// The wᵢ axis, to.
    pub max_speed: f64,
    /// Each sampled wᵢ.
    pub samples: Vec<ControllerSampleOut>,
    /// Push-off control (§5.3.1).
    pub push_off_control: CoverageOut,
    /// Step-length control (§5.3.2).
    pub step_length_control: CoverageOut,
    /// The switching controller (§5.3.3): push-off control below w₀, step-length at or above.
    pub switching: CoverageOut,
}

impl From<&Controllers> for ControllersOut {
    fn from(c: &Controllers) -> Self {
        ControllersOut {
            nominal: GaitOut::new(&c.nominal, None),
            target_speed: c.target_speed,
            min_speed: c.speeds.min(),
            max_speed: c.speeds.max(),
            samples: c
                .samples
                .iter()
                .map(|s| ControllerSampleOut {
                    measured_speed: s.measured_speed,
                    push_off: s.push_off,
                    half_angle: s.half_angle,
                    switching: s.switching.map(Into::into),
                })
                .collect(),
            push_off_control: (&c.push_off).into(),
            step_length_control: (&c.step_length).into(),
            switching: (&c.switching).into(),
        }
    }
}

/// A point (wᵢ, wᵢ₊₁) of Fig 5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct SpeedPairOut {
    /// wᵢ.
    pub from_speed: f64,
    /// wᵢ₊₁.
    pub to_speed: f64,
}

/// The edges of the basin (§5.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum BasinEdgeName {
    /// wᵢ₊₁ = 0 (excluded: the walker would stop), from wᵢ = 0 to `capture_speed`.
    Bottom,
    /// The passive step on the take-off bound of Eqn 3, from (`capture_speed`, 0) to (1, 1).
    Right,
    /// wᵢ₊₁ = 1: the ground force would vanish at the next mid-stance (Eqn 7).
    Top,
    /// wᵢ = 0 (excluded: the walker would take unbounded time).
    Left,
}

/// One edge of the basin, as a polyline.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct BasinEdgeOut {
    /// Which edge.
    pub edge: BasinEdgeName,
    /// Its points, in counter-clockwise order around the basin.
    pub points: Vec<SpeedPairOut>,
}

/// The reachable and unreachable cells of the basin.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct BasinGridOut {
    /// wᵢ of each column.
    pub from_speeds: Vec<f64>,
    /// wᵢ₊₁ of each row.
    pub to_speeds: Vec<f64>,
    /// `reachable[j][i]`: whether one step takes `from_speeds[i]` to `to_speeds[j]`, as
    /// `POST /reachability` would say.
    pub reachable: Vec<Vec<bool>>,
}

/// Fig 5: the one-step basin of attraction in the (wᵢ, wᵢ₊₁) plane, bounded by its four
/// edges (the right one in closed form); with `grid=true` also a grid.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct BasinOut {
    /// The gait marked on the diagonal of steady gaits.
    pub nominal: GaitOut,
    /// The wᵢ axis, from.
    pub min_from_speed: f64,
    /// The wᵢ axis, to.
    pub max_from_speed: f64,
    /// The wᵢ₊₁ axis, from.
    pub min_to_speed: f64,
    /// The wᵢ₊₁ axis, to.
    pub max_to_speed: f64,
    /// Where the right edge meets wᵢ₊₁ = 0: the capture edge of Fig 6.
    pub capture_speed: f64,
    /// The four edges, counter-clockwise: together a closed boundary of the basin.
    pub edges: Vec<BasinEdgeOut>,
    /// The grid, when asked for with `grid=true`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<BasinGridOut>,
}

impl From<&Basin> for BasinOut {
    fn from(b: &Basin) -> Self {
        BasinOut {
            nominal: GaitOut::new(&b.nominal, None),
            min_from_speed: b.from_speeds.min(),
            max_from_speed: b.from_speeds.max(),
            min_to_speed: b.to_speeds.min(),
            max_to_speed: b.to_speeds.max(),
            capture_speed: b.capture_speed,
            edges: b
                .edges
                .iter()
                .map(|(edge, points)| BasinEdgeOut {
                    edge: match edge {
                        figures::BasinEdge::Bottom => BasinEdgeName::Bottom,
                        figures::BasinEdge::Right => BasinEdgeName::Right,
                        figures::BasinEdge::Top => BasinEdgeName::Top,
                        figures::BasinEdge::Left => BasinEdgeName::Left,
                    },
                    points: points
                        .iter()
                        .map(|p| SpeedPairOut {
                            from_speed: p.from_speed,
                            to_speed: p.to_speed,
                        })
                        .collect(),
                })
                .collect(),
            grid: b.grid.as_ref().map(|g| BasinGridOut {
                from_speeds: g.from_speeds.clone(),
                to_speeds: g.to_speeds.clone(),
                reachable: g.reachable.clone(),
            }),
        }
    }
}

/// One sampled speed of Fig 6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct CaptureSampleOut {
    /// wᵢ.
    pub measured_speed: f64,
    /// θ of the capture step, rad; null where none exists.
    pub half_angle: Option<f64>,
    /// D = 2 sin θ; null where none exists.
    pub step_length: Option<f64>,
}

/// Where the capture step stops existing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct CaptureEdgeOut {
    /// wᵢ at the edge: above it `POST /capture` answers 422 (`takeoff_before_heel_strike`).
    pub measured_speed: f64,
    /// θ of the capture step there, on the take-off bound of Eqn 3, rad.
    pub half_angle: f64,
    /// D = 2 sin θ there.
    pub step_length: f64,
}

/// Fig 6: the one-step capture step length against the mid-stance speed, and its edge.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct CaptureFigureOut {
    /// The paper's nominal gait, for reference.
    pub nominal: GaitOut,
    /// The wᵢ axis, from.
    pub min_speed: f64,
    /// The wᵢ axis, to.
    pub max_speed: f64,
    /// Each sampled wᵢ, as `POST /capture` answers it.
    pub samples: Vec<CaptureSampleOut>,
    /// The speed where the capture step stops existing (closed form).
    pub edge: CaptureEdgeOut,
}

impl From<&CaptureCurve> for CaptureFigureOut {
    fn from(c: &CaptureCurve) -> Self {
        CaptureFigureOut {
            nominal: GaitOut::new(&c.nominal, None),
            min_speed: c.speeds.min(),
            max_speed: c.speeds.max(),
            samples: c
                .samples
                .iter()
                .map(|s| CaptureSampleOut {
                    measured_speed: s.measured_speed,
                    half_angle: s.capture.map(|k| k.half_angle),
                    step_length: s.capture.map(|k| k.step_length),
                })
                .collect(),
            edge: CaptureEdgeOut {
                measured_speed: c.edge_speed,
                half_angle: c.edge_half_angle,
                step_length: c.edge_step_length,
            },
        }
    }
}

// ---------------------------------------------------------------------------------------------
// CSV

fn feasible_region_csv(f: &FeasibleRegion) -> String {
    let mut out = String::from("midstance_speed,half_angle\n");
    for p in &f.boundary {
        let _ = writeln!(out, "{},{}", p.midstance_speed, p.half_angle);
    }
    out
}

fn controllers_csv(c: &Controllers) -> String {
    let mut out = String::from("measured_speed,push_off,half_angle,switching\n");
    for s in &c.samples {
        let _ = writeln!(
            out,
            "{},{},{},{}",
            s.measured_speed,
            csv_cell(s.push_off),
            csv_cell(s.half_angle),
            s.switching.map(|x| x.code()).unwrap_or_default()
        );
    }
    out
}

fn basin_csv(b: &Basin) -> String {
    if let Some(g) = &b.grid {
        let mut out = String::with_capacity(48 * g.to_speeds.len() * g.from_speeds.len() + 32);
        out.push_str("from_speed,to_speed,reachable\n");
        for (j, wt) in g.to_speeds.iter().enumerate() {
            for (i, wi) in g.from_speeds.iter().enumerate() {
                let _ = writeln!(out, "{wi},{wt},{}", g.reachable[j][i]);
            }
        }
        return out;
    }
    let mut out = String::from("edge,from_speed,to_speed\n");
    for (edge, points) in &b.edges {
        for p in points {
            let _ = writeln!(out, "{},{},{}", edge.code(), p.from_speed, p.to_speed);
        }
    }
    out
}

fn capture_csv(c: &CaptureCurve) -> String {
    let mut out = String::from("measured_speed,half_angle,step_length\n");
    for s in &c.samples {
        let _ = writeln!(
            out,
            "{},{},{}",
            s.measured_speed,
            csv_cell(s.capture.map(|k| k.half_angle)),
            csv_cell(s.capture.map(|k| k.step_length))
        );
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Handlers

/// JSON (serialized off the runtime: a grid can be megabytes) or CSV.
fn answer<T: Serialize>(format: Format, json: &T, csv: impl FnOnce() -> String) -> Response {
    match format {
        Format::Json => match serde_json::to_vec(json) {
            Ok(body) => (
                [(
                    header::CONTENT_TYPE,
                    HeaderValue::from_static("application/json"),
                )],
                body,
            )
                .into_response(),
            Err(e) => {
                tracing::error!(error = %e, "serializing a figure failed");
                ApiError::Internal.into_response()
            }
        },
        Format::Csv => csv_response(csv()),
    }
}

fn svg_response(svg: String) -> Response {
    (
        [(header::CONTENT_TYPE, HeaderValue::from_static(IMAGE_SVG))],
        svg,
    )
        .into_response()
}

fn plot_error(e: plot::PlotError) -> ApiError {
    tracing::error!(error = %e, "drawing a figure failed");
    ApiError::Internal
}

/// Fig 4 data: the feasible steady gaits in the (w₀, θ₀) plane, below θ₀ = arccos((w₀² + 2)/3)
/// (the corrected Eqn 14), with the nominal gait.
#[utoipa::path(
    get,
    path = "/figures/feasible-region",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 4's boundary (CSV: `midstance_speed,half_angle`, one row a sample)", content(
            (FeasibleRegionOut = "application/json"),
            (String = "text/csv"),
        )),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_feasible_region(
    format: Format,
    ApiQuery(q): ApiQuery<CurveQuery>,
) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let f = figures::feasible_region(&nominal, input.speeds, input.resolution)?;
        Ok(answer(format, &FeasibleRegionOut::from(&f), || {
            feasible_region_csv(&f)
        }))
    })
    .await
}

/// Fig 4 drawn: the feasible region grey, its boundary, the nominal gait marked.
#[utoipa::path(
    get,
    path = "/figures/feasible-region.svg",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 4 as SVG", body = String, content_type = "image/svg+xml"),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_feasible_region_svg(
    ApiQuery(q): ApiQuery<CurveQuery>,
) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let f = figures::feasible_region(&nominal, input.speeds, input.resolution)?;
        plot::feasible_region(&f)
            .map(svg_response)
            .map_err(plot_error)
    })
    .await
}

/// Fig 3 data: push-off control's P and step-length control's θ against the measured speed
/// around the nominal gait, and where each controller and the switching controller answer,
/// with the edges computed from the model.
#[utoipa::path(
    get,
    path = "/figures/controllers",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 3's curves and ranges (CSV: `measured_speed,push_off,half_angle,switching`, one row a sample, empty cells where a controller has no answer)", content(
            (ControllersOut = "application/json"),
            (String = "text/csv"),
        )),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_controllers(
    format: Format,
    ApiQuery(q): ApiQuery<CurveQuery>,
) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let c = figures::controllers(&nominal, input.speeds, input.resolution)?;
        Ok(answer(format, &ControllersOut::from(&c), || {
            controllers_csv(&c)
        }))
    })
    .await
}

/// Fig 3 drawn: push-off control blue dashed, step-length control red solid, grey where the
/// switching controller answers, white where it has no one-step answer.
#[utoipa::path(
    get,
    path = "/figures/controllers.svg",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 3 as SVG", body = String, content_type = "image/svg+xml"),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_controllers_svg(ApiQuery(q): ApiQuery<CurveQuery>) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let c = figures::controllers(&nominal, input.speeds, input.resolution)?;
        plot::controllers(&c).map(svg_response).map_err(plot_error)
    })
    .await
}

/// Fig 5 data: the one-step basin of attraction, its four edges, and with `grid=true` the
/// reachable/unreachable grid (computed in parallel).
#[utoipa::path(
    get,
    path = "/figures/basin",
    tag = "figures",
    params(BasinQuery),
    responses(
        (status = 200, description = "Fig 5's edges and grid (CSV: `edge,from_speed,to_speed` for the edges, or with `grid=true` `from_speed,to_speed,reachable`, one row a cell)", content(
            (BasinOut = "application/json"),
            (String = "text/csv"),
        )),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_basin(
    format: Format,
    ApiQuery(q): ApiQuery<BasinQuery>,
) -> Result<Response, ApiError> {
    let input = BasinInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let b = figures::basin(&nominal, input.from, input.to, input.resolution, input.grid)?;
        Ok(answer(format, &BasinOut::from(&b), || basin_csv(&b)))
    })
    .await
}

/// Fig 5 drawn: the basin grey, its right edge, steady walking on the red dashed diagonal.
#[utoipa::path(
    get,
    path = "/figures/basin.svg",
    tag = "figures",
    params(BasinQuery),
    responses(
        (status = 200, description = "Fig 5 as SVG", body = String, content_type = "image/svg+xml"),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_basin_svg(ApiQuery(q): ApiQuery<BasinQuery>) -> Result<Response, ApiError> {
    let input = BasinInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let b = figures::basin(&nominal, input.from, input.to, input.resolution, false)?;
        plot::basin(&b).map(svg_response).map_err(plot_error)
    })
    .await
}

/// Fig 6 data: the capture step against the mid-stance speed, and the speed where it stops
/// existing.
#[utoipa::path(
    get,
    path = "/figures/capture",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 6's curve and edge (CSV: `measured_speed,half_angle,step_length`, one row a sample, empty cells past the edge)", content(
            (CaptureFigureOut = "application/json"),
            (String = "text/csv"),
        )),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_capture(
    format: Format,
    ApiQuery(q): ApiQuery<CurveQuery>,
) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let c = figures::capture_curve(&nominal, input.speeds, input.resolution)?;
        Ok(answer(format, &CaptureFigureOut::from(&c), || {
            capture_csv(&c)
        }))
    })
    .await
}

/// Fig 6 drawn: the capture step length against the speed, ending at its edge.
#[utoipa::path(
    get,
    path = "/figures/capture.svg",
    tag = "figures",
    params(CurveQuery),
    responses(
        (status = 200, description = "Fig 6 as SVG", body = String, content_type = "image/svg+xml"),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn get_capture_svg(ApiQuery(q): ApiQuery<CurveQuery>) -> Result<Response, ApiError> {
    let input = CurveInput::try_from(q)?;
    blocking(move || {
        let nominal = input.nominal.solve()?;
        let c = figures::capture_curve(&nominal, input.speeds, input.resolution)?;
        plot::capture(&c).map(svg_response).map_err(plot_error)
    })
    .await
}
