//! `GET /figures/{feasible-region,controllers,basin,capture}` (JSON, or CSV with
//! `Accept: text/csv`) and `GET /figures/{name}.svg`: the paper's Figs 4, 3, 5 and 6.
//!
//! One pair of handlers serves every figure: [`data`] and [`drawing`], generic over a
//! [`Drawn`] figure, which says how its query becomes the solver's data and how that data is
//! written (JSON, CSV) and drawn (SVG). The spec's operations are made from the same impls.

use axum::Json;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;
use utoipa::ToSchema;

use super::accept::Format;
use super::error::ApiError;
use super::extract::ApiQuery;
use super::input::{BasinInput, CurveInput};
use super::state::blocking_with;
use crate::gait::Cancel;
use crate::gait::Ground;
use crate::gait::figures::{self, Basin, CaptureCurve, Controllers, FeasibleRegion};
use crate::plot::{self, PlotError};
use crate::wire::{
    BasinOut, BasinQuery, CaptureFigureOut, ControllersOut, CurveQuery, FeasibleRegionOut,
    FieldError,
};

/// A figure: its name, query, data, and how they are written and drawn.
pub trait Drawn: Sized + Send + 'static {
    /// The path's name (`/figures/{NAME}`).
    const NAME: &'static str;
    /// What the data is (the spec's summary of the data operation).
    const DATA: &'static str;
    /// What the drawing shows (the spec's summary of the `.svg` operation).
    const DRAWING: &'static str;
    /// The CSV's columns, in words.
    const CSV: &'static str;
    /// The query.
    type Query: DeserializeOwned + ToSchema + Send + 'static;
    /// The JSON answer.
    type Out: Serialize + ToSchema + for<'a> From<&'a Self>;
    /// The figure's data for a query (for the drawing, without what it does not draw).
    ///
    /// # Errors
    /// An invalid query, or a nominal gait with no answer.
    /// `cancel` stops the long ones (the basin grid) once nobody waits for the answer.
    fn compute(query: Self::Query, drawing: bool, cancel: &Cancel) -> Result<Self, ApiError>;
    /// The answer as CSV.
    fn csv(out: &Self::Out) -> String;
    /// The figure drawn.
    ///
    /// # Errors
    /// When plotters fails.
    fn draw(&self) -> Result<String, PlotError>;
}

/// `GET /figures/{name}`: the data, JSON or CSV, computed off the async runtime.
pub async fn data<F: Drawn>(
    format: Format,
    ApiQuery(query): ApiQuery<F::Query>,
) -> Result<Response, ApiError> {
    blocking_with(move |cancel| {
        let out = F::Out::from(&F::compute(query, false, cancel)?);
        Ok(match format {
            Format::Csv => (
                [(header::CONTENT_TYPE, Format::Csv.content_type())],
                F::csv(&out),
            )
                .into_response(),
            _ => Json(out).into_response(),
        })
    })
    .await
}

/// `GET /figures/{name}.svg`: the figure drawn, off the async runtime.
pub async fn drawing<F: Drawn>(ApiQuery(query): ApiQuery<F::Query>) -> Result<Response, ApiError> {
    blocking_with(move |cancel| {
        let svg = F::compute(query, true, cancel)?.draw().map_err(|e| {
            tracing::error!(error = %e, "drawing a figure failed");
            ApiError::Internal
        })?;
        Ok(([(header::CONTENT_TYPE, Format::Svg.content_type())], svg).into_response())
    })
    .await
}

impl Drawn for FeasibleRegion {
    const NAME: &'static str = "feasible-region";
    const DATA: &'static str = "Fig 4 data: the feasible steady gaits in the (w₀, θ₀) plane, below θ₀ = arccos((w₀² + 2)/3) (the corrected Eqn 14), with the nominal gait.";
    const DRAWING: &'static str =
        "Fig 4 drawn: the feasible region grey, its boundary, the nominal gait marked.";
    const CSV: &'static str = "`midstance_speed,half_angle`, one row a sample";
    type Query = CurveQuery;
    type Out = FeasibleRegionOut;

    fn compute(query: CurveQuery, _: bool, _: &Cancel) -> Result<Self, ApiError> {
        let i = CurveInput::try_from(query)?;
        if i.step.is_some() {
            return Err(ApiError::Invalid(vec![FieldError::new(
                "/step_height",
                "the feasible region is of steady gaits: on level ground or a slope (slope)",
            )]));
        }
        let slope = i.nominal.slope;
        Ok(figures::feasible_region_on_slope(
            &i.nominal,
            i.speeds,
            i.resolution,
            slope,
        )?)
    }
    fn csv(out: &FeasibleRegionOut) -> String {
        out.csv()
    }
    fn draw(&self) -> Result<String, PlotError> {
        plot::feasible_region(self)
    }
}

impl Drawn for Controllers {
    const NAME: &'static str = "controllers";
    const DATA: &'static str = "Fig 3 data: push-off control's P and step-length control's θ against the measured speed around the nominal gait, and where each controller and the switching controller answer, with the edges computed from the model.";
    const DRAWING: &'static str = "Fig 3 drawn: push-off control blue dashed, step-length control red solid, grey where the switching controller answers, white where it has no one-step answer.";
    const CSV: &'static str = "`measured_speed,push_off,half_angle,switching`, one row a sample, empty cells where a controller has no answer";
    type Query = CurveQuery;
    type Out = ControllersOut;

    fn compute(query: CurveQuery, _: bool, _: &Cancel) -> Result<Self, ApiError> {
        let i = CurveInput::try_from(query)?;
        let slope = Ground::slope(i.nominal.slope)?;
        let ground = i.step.unwrap_or(slope);
        Ok(figures::controllers_on(
            &i.nominal,
            i.speeds,
            i.resolution,
            &ground,
        )?)
    }
    fn csv(out: &ControllersOut) -> String {
        out.csv()
    }
    /// With a step ahead, beside the same controllers on level ground.
    fn draw(&self) -> Result<String, PlotError> {
        if self.ground.step_height().is_some_and(|h| h != 0.0) {
            let level = figures::controllers(&self.nominal, self.speeds, self.samples.len())?;
            return plot::controllers_on_step(&level, self);
        }
        plot::controllers(self)
    }
}

impl Drawn for Basin {
    const NAME: &'static str = "basin";
    const DATA: &'static str = "Fig 5 data: the one-step basin of attraction, its four edges, and with `grid=true` the reachable/unreachable grid (computed in parallel).";
    const DRAWING: &'static str = "Fig 5 drawn: the basin grey, its right edge, steady walking on the red dashed diagonal (the grid is not drawn).";
    const CSV: &'static str = "`edge,from_speed,to_speed` for the edges, or with `grid=true` `from_speed,to_speed,reachable`, one row a cell";
    type Query = BasinQuery;
    type Out = BasinOut;

    fn compute(query: BasinQuery, drawing: bool, cancel: &Cancel) -> Result<Self, ApiError> {
        let i = BasinInput::try_from(query)?;
        let grid = i.grid && !drawing;
        Ok(figures::basin_until(
            &i.nominal,
            i.from,
            i.to,
            i.resolution,
            grid,
            cancel,
        )?)
    }
    fn csv(out: &BasinOut) -> String {
        out.csv()
    }
    fn draw(&self) -> Result<String, PlotError> {
        plot::basin(self)
    }
}

impl Drawn for CaptureCurve {
    const NAME: &'static str = "capture";
    const DATA: &'static str = "Fig 6 data: the capture step against the mid-stance speed, and the speed where it stops existing.";
    const DRAWING: &'static str =
        "Fig 6 drawn: the capture step length against the speed, ending at its edge.";
    const CSV: &'static str =
        "`measured_speed,half_angle,step_length`, one row a sample, empty cells past the edge";
    type Query = CurveQuery;
    type Out = CaptureFigureOut;

    fn compute(query: CurveQuery, _: bool, _: &Cancel) -> Result<Self, ApiError> {
        let i = CurveInput::try_from(query)?.level("capture")?;
        Ok(figures::capture_curve(&i.nominal, i.speeds, i.resolution)?)
    }
    fn csv(out: &CaptureFigureOut) -> String {
        out.csv()
    }
    fn draw(&self) -> Result<String, PlotError> {
        plot::capture(self)
    }
}
