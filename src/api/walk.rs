//! `POST /control/plan`, `POST /control/table`, `POST /simulate`: beyond one step.

use axum::Json;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::control::{ObjectiveIn, StrategyIn};
use super::error::{ApiError, MarginName, ReasonCode};
use super::json::ApiJson;
use super::model::{self, Errors, GaitIn, GroundForceOut, LimitsIn, StepOut, UnitsIn};
use super::negotiate::{Format, JsonOnly, csv_cell, csv_response};
use crate::gait::control::Control;
use crate::gait::plan::{MAX_PLAN_STEPS, plan};
use crate::gait::simulate::{Recovery, Simulation, Totals, simulate, trajectory};
use crate::gait::table::{control_table, speed_grid};
use crate::gait::{GaitError, Units};

/// Sums over a sequence of steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct TotalsOut {
    /// Number of steps.
    pub step_count: usize,
    /// Total time, Σ T.
    pub time: f64,
    /// Distance walked, Σ D.
    pub distance: f64,
    /// Σ Wₚ, the push-off work.
    pub push_off_work: f64,
    /// Σ C, the collision losses.
    pub collision_loss: f64,
    /// Σ Wₚ / Σ D.
    pub cost_of_transport: f64,
    /// Energy the disturbances added, Σ ½((wᵢ + Δw)² − wᵢ²) (simulations; 0 for plans). The books
    /// balance: ½(w_end² − w_start²) = push_off_work − collision_loss + disturbance_work, with
    /// w_end the last step's next speed, or the speed it fell from (the push there included).
    pub disturbance_work: f64,
    /// SI values, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<TotalsSi>,
}

/// The sums in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct TotalsSi {
    /// Σ T, s.
    pub time_s: f64,
    /// Σ D, m.
    pub distance_m: f64,
    /// Σ Wₚ, J.
    pub push_off_work_j: f64,
    /// Σ C, J.
    pub collision_loss_j: f64,
    /// The disturbances' work, J.
    pub disturbance_work_j: f64,
}

impl TotalsOut {
    fn new(t: &Totals, units: Option<&Units>) -> Self {
        TotalsOut {
            step_count: t.step_count,
            time: t.time,
            distance: t.distance,
            push_off_work: t.push_off_work,
            collision_loss: t.collision_loss,
            cost_of_transport: t.cost_of_transport(),
            disturbance_work: t.disturbance_work,
            si: units.map(|u| TotalsSi {
                time_s: u.time_s(t.time),
                distance_m: u.length_m(t.distance),
                push_off_work_j: u.energy_j(t.push_off_work),
                collision_loss_j: u.energy_j(t.collision_loss),
                disturbance_work_j: u.energy_j(t.disturbance_work),
            }),
        }
    }
}

/// A target and the speed reached, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct PlanSi {
    /// The target hip speed at mid-stance, m/s.
    pub target_speed_mps: f64,
    /// The hip speed at mid-stance after the last step, m/s.
    pub final_speed_mps: f64,
}

// ---------------------------------------------------------------------------------------------
// Plans

/// `POST /control/plan` body.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// The nominal gait (its w₀ is the default target).
    pub nominal: GaitIn,
    /// wᵢ, the mid-stance speed now.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.9)]
    pub measured_speed: f64,
    /// The speed to reach (default: the nominal w₀); at least 1e-6.
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The most steps the plan may take (default 10).
    #[schema(minimum = 1, maximum = 1000, example = 10)]
    pub max_steps: Option<u32>,
    /// How each step is chosen among those that land where the plan needs (default `nearest_nominal`).
    #[serde(default)]
    pub objective: ObjectiveIn,
    /// Limits on every step.
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    pub units: Option<UnitsIn>,
}

/// A multi-step recovery plan.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct PlanOut {
    /// Whether the last step lands on the target.
    pub reached: bool,
    /// The target speed.
    pub target_speed: f64,
    /// The speed after the last step: the target when reached, else the closest approach.
    pub final_speed: f64,
    /// The steps, in order (the fewest that reach the target; each feasible).
    pub steps: Vec<StepOut>,
    /// Sums over the steps.
    pub totals: TotalsOut,
    /// Why the target is not reached, when it is not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<ReasonCode>,
    /// Why, in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// SI values, when `units` were given (the steps and totals carry their own).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<PlanSi>,
}

/// The fewest feasible steps (up to `max_steps`) that bring the walker to the target within the
/// limits: one when one suffices, a short recovery from beyond one-step reach.
#[utoipa::path(
    post,
    path = "/control/plan",
    tag = "control",
    request_body(content = PlanRequest, examples(
        ("recover from a hard push" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.9}))),
        ("within actuator limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.1, "limits": {"max_push_off": 0.3}, "max_steps": 20}))),
    )),
    responses(
        (status = 200, description = "The plan (reached or not)", body = PlanOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn post_plan(
    _accept: JsonOnly,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Json<PlanOut>, ApiError> {
    let mut errors = Errors::default();
    let c = model::common(
        &req.nominal,
        req.limits.as_ref(),
        req.units.as_ref(),
        &mut errors,
    );
    let start = model::speed(req.measured_speed, "/measured_speed", &mut errors);
    let target = req
        .target_speed
        .and_then(|w| model::target_speed(w, "/target_speed", &mut errors));
    let max_steps = req
        .max_steps
        .map_or(crate::gait::plan::DEFAULT_MAX_STEPS, |n| n as usize);
    if !(1..=MAX_PLAN_STEPS).contains(&max_steps) {
        errors.push(
            "/max_steps",
            format!("must be an integer in [1, {MAX_PLAN_STEPS}]"),
        );
    }
    errors.finish(|| ())?;
    let (Some(c), Some(start)) = (c, start) else {
        return Err(ApiError::Internal);
    };
    let nominal = model::solve_nominal(&c.nominal)?;
    let target = target.unwrap_or(nominal.midstance_speed);
    // Up to 1000 steps of bisection on reachability: milliseconds, off the async runtime.
    let (objective, limits, units) = (req.objective.into(), c.limits, c.units);
    let p = super::blocking(move || {
        Ok(plan(
            &nominal, start, target, max_steps, objective, &limits,
        )?)
    })
    .await?;
    let final_speed = p.final_speed(start);
    Ok(Json(PlanOut {
        reached: p.reached,
        target_speed: target,
        final_speed,
        totals: TotalsOut::new(&Totals::of(p.steps.iter()), units.as_ref()),
        steps: p
            .steps
            .iter()
            .map(|s| StepOut::from_control(s, units.as_ref()))
            .collect(),
        reason: p
            .shortfall
            .as_ref()
            .and_then(GaitError::reason)
            .map(Into::into),
        detail: p.shortfall.as_ref().map(ToString::to_string),
        si: units.map(|u| PlanSi {
            target_speed_mps: u.speed_mps(target),
            final_speed_mps: u.speed_mps(final_speed),
        }),
    }))
}

// ---------------------------------------------------------------------------------------------
// Tables

/// `POST /control/table` body.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TableRequest {
    /// The nominal gait (its w₀ is the default target).
    pub nominal: GaitIn,
    /// The first measured speed of the grid.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.1)]
    pub from_speed: f64,
    /// The last measured speed of the grid.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.9)]
    pub to_speed: f64,
    /// Rows, evenly spaced from `from_speed` to `to_speed` (at most 10000 by default).
    #[schema(minimum = 1, maximum = 10000, example = 81)]
    pub count: u32,
    /// The speed each row's step aims at (default: the nominal w₀); at least 1e-6.
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The controller (default `switching`).
    #[serde(default)]
    pub strategy: StrategyIn,
    /// For `optimal` (default `nearest_nominal`); the other strategies take no notice of it.
    #[serde(default)]
    pub objective: ObjectiveIn,
    /// Limits on every step.
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    pub units: Option<UnitsIn>,
}

/// One row of a control table: the controls at one measured speed, or why there are none.
#[derive(Debug, Clone, Default, PartialEq, Serialize, ToSchema)]
pub struct TableRow {
    /// wᵢ.
    pub measured_speed: f64,
    /// Whether the controller has a step here.
    pub ok: bool,
    /// θ, rad.
    pub half_angle: Option<f64>,
    /// 2θ, rad.
    pub interleg_angle: Option<f64>,
    /// P.
    pub push_off: Option<f64>,
    /// wᵢ₊₁ from the step map.
    pub next_speed: Option<f64>,
    /// D.
    pub step_length: Option<f64>,
    /// T.
    pub step_time: Option<f64>,
    /// T½(wᵢ, θ), mid-stance to heel-strike.
    pub first_half_time: Option<f64>,
    /// Wₚ.
    pub push_off_work: Option<f64>,
    /// C.
    pub collision_loss: Option<f64>,
    /// The least of the three ground-force margins.
    pub min_ground_force: Option<f64>,
    /// The controller that chose the step.
    pub strategy_used: Option<model::StrategyUsed>,
    /// Why there is no step, when there is none.
    pub reason: Option<ReasonCode>,
    /// SI values, when `units` were given (each null where the row has no step).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<TableRowSi>,
}

/// A table row in SI units. In CSV these are the extra columns, in this order, when `units`
/// were given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct TableRowSi {
    /// Hip speed at the measured mid-stance, m/s.
    pub measured_speed_mps: f64,
    /// P, N·s.
    pub push_off_ns: Option<f64>,
    /// Hip speed at the next mid-stance, m/s.
    pub next_speed_mps: Option<f64>,
    /// D, m.
    pub step_length_m: Option<f64>,
    /// T, s.
    pub step_time_s: Option<f64>,
    /// Mid-stance to heel-strike, s.
    pub first_half_time_s: Option<f64>,
    /// Wₚ, J.
    pub push_off_work_j: Option<f64>,
    /// C, J.
    pub collision_loss_j: Option<f64>,
    /// The least margin as a leg force, N.
    pub min_ground_force_n: Option<f64>,
}

/// A control table.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct TableOut {
    /// The speed every row aims at.
    pub target_speed: f64,
    /// The rows, by increasing measured speed.
    pub rows: Vec<TableRow>,
    /// SI values, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<TableSi>,
}

/// A table's target in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct TableSi {
    /// The target hip speed at mid-stance, m/s.
    pub target_speed_mps: f64,
}

const TABLE_SI_COLUMNS: &str = ",measured_speed_mps,push_off_ns,next_speed_mps,step_length_m,step_time_s,first_half_time_s,push_off_work_j,collision_loss_j,min_ground_force_n";

const TABLE_COLUMNS: &str = "measured_speed,ok,half_angle,interleg_angle,push_off,next_speed,step_length,step_time,first_half_time,push_off_work,collision_loss,min_ground_force,strategy_used,reason";

impl TableRow {
    fn new(w: f64, r: &Result<Control, GaitError>, units: Option<&Units>) -> Self {
        let mut row = TableRow::plain(w, r);
        row.si = units.map(|u| TableRowSi {
            measured_speed_mps: u.speed_mps(w),
            push_off_ns: row.push_off.map(|x| u.impulse_ns(x)),
            next_speed_mps: row.next_speed.map(|x| u.speed_mps(x)),
            step_length_m: row.step_length.map(|x| u.length_m(x)),
            step_time_s: row.step_time.map(|x| u.time_s(x)),
            first_half_time_s: row.first_half_time.map(|x| u.time_s(x)),
            push_off_work_j: row.push_off_work.map(|x| u.energy_j(x)),
            collision_loss_j: row.collision_loss.map(|x| u.energy_j(x)),
            min_ground_force_n: row.min_ground_force.map(|x| u.force_n(x)),
        });
        row
    }

    fn plain(w: f64, r: &Result<Control, GaitError>) -> Self {
        match r {
            Ok(c) => {
                let s = &c.step;
                TableRow {
                    measured_speed: w,
                    ok: true,
                    half_angle: Some(s.half_angle),
                    interleg_angle: Some(s.interleg_angle()),
                    push_off: Some(s.push_off),
                    next_speed: Some(s.next_speed),
                    step_length: Some(s.step_length),
                    step_time: Some(s.step_time),
                    first_half_time: Some(s.first_half_time),
                    push_off_work: Some(s.energy.push_off_work),
                    collision_loss: Some(s.energy.collision_loss),
                    min_ground_force: Some(s.ground_force.min()),
                    strategy_used: Some(c.strategy_used.into()),
                    ..TableRow::default()
                }
            }
            Err(e) => TableRow {
                measured_speed: w,
                reason: Some(e.reason().map_or(ReasonCode::NoSolution, Into::into)),
                ..TableRow::default()
            },
        }
    }

    fn csv_line(&self, out: &mut String) {
        use std::fmt::Write;
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            self.measured_speed,
            self.ok,
            csv_cell(self.half_angle),
            csv_cell(self.interleg_angle),
            csv_cell(self.push_off),
            csv_cell(self.next_speed),
            csv_cell(self.step_length),
            csv_cell(self.step_time),
            csv_cell(self.first_half_time),
            csv_cell(self.push_off_work),
            csv_cell(self.collision_loss),
            csv_cell(self.min_ground_force),
            self.strategy_used.map_or("", model::StrategyUsed::code),
            self.reason.map_or("", ReasonCode::code),
        );
        if let Some(si) = &self.si {
            let _ = write!(
                out,
                ",{},{},{},{},{},{},{},{},{}",
                si.measured_speed_mps,
                csv_cell(si.push_off_ns),
                csv_cell(si.next_speed_mps),
                csv_cell(si.step_length_m),
                csv_cell(si.step_time_s),
                csv_cell(si.first_half_time_s),
                csv_cell(si.push_off_work_j),
                csv_cell(si.collision_loss_j),
                csv_cell(si.min_ground_force_n),
            );
        }
        out.push('\n');
    }
}

/// A controller tabulated over evenly spaced measured speeds, as an embedded controller
/// interpolates it; each row has the step or the reason there is none. JSON, or CSV with
/// `Accept: text/csv`.
#[utoipa::path(
    post,
    path = "/control/table",
    tag = "control",
    request_body(content = TableRequest, examples(
        ("the switching controller" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "from_speed": 0.1, "to_speed": 0.9, "count": 9}))),
    )),
    responses(
        (status = 200, description = "The table", content(
            (TableOut = "application/json"),
            (String = "text/csv", example = "measured_speed,ok,half_angle,...")
        )),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn post_table(
    State(state): State<AppState>,
    format: Format,
    ApiJson(req): ApiJson<TableRequest>,
) -> Result<Response, ApiError> {
    let mut errors = Errors::default();
    let c = model::common(
        &req.nominal,
        req.limits.as_ref(),
        req.units.as_ref(),
        &mut errors,
    );
    let target = req
        .target_speed
        .and_then(|w| model::target_speed(w, "/target_speed", &mut errors));
    let max_rows = state.config.max_table_rows;
    if req.count as usize > max_rows {
        errors.push("/count", format!("at most {max_rows} rows"));
    }
    // The grid only within the bound: a count of 4e9 must not be allocated to be refused.
    let grid = if req.count as usize > max_rows {
        None
    } else {
        errors.solver(
            "",
            speed_grid(req.from_speed, req.to_speed, req.count as usize),
        )
    };
    errors.finish(|| ())?;
    let (Some(c), Some(grid)) = (c, grid) else {
        return Err(ApiError::Internal);
    };
    let nominal = model::solve_nominal(&c.nominal)?;
    let target = target.unwrap_or(nominal.midstance_speed);
    let (strategy, objective, limits, units) =
        (req.strategy.into(), req.objective.into(), c.limits, c.units);
    // The rows and their encoding (10000 rows of CSV take milliseconds) off the async runtime.
    super::blocking(move || {
        let results = control_table(&nominal, &grid, target, strategy, objective, &limits);
        let rows = grid
            .iter()
            .zip(&results)
            .map(|(&w, r)| TableRow::new(w, r, units.as_ref()));
        Ok(match format {
            Format::Json => Json(TableOut {
                target_speed: target,
                rows: rows.collect(),
                si: units.map(|u| TableSi {
                    target_speed_mps: u.speed_mps(target),
                }),
            })
            .into_response(),
            Format::Csv => {
                let mut out = String::with_capacity(64 + grid.len() * 300);
                out.push_str(TABLE_COLUMNS);
                if units.is_some() {
                    out.push_str(TABLE_SI_COLUMNS);
                }
                out.push('\n');
                rows.for_each(|r| r.csv_line(&mut out));
                csv_response(out)
            }
        })
    })
    .await
}

// ---------------------------------------------------------------------------------------------
// Simulations

/// A push at mid-stance.
#[derive(Debug, Clone, Copy, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceIn {
    /// The step at whose mid-stance it acts (from 0; below `step_count`).
    #[schema(maximum = 9999)]
    pub step: u32,
    /// The change of the mid-stance speed.
    #[schema(minimum = -1e6, maximum = 1e6, example = 0.15)]
    pub delta_speed: f64,
}

/// A new target speed from a step on (a gait switch, §5.4).
#[derive(Debug, Clone, Copy, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TargetChangeIn {
    /// The first step that aims at the new target (below `step_count`).
    #[schema(maximum = 9999)]
    pub step: u32,
    /// The new target speed (at least 1e-6).
    #[schema(minimum = 1e-6, maximum = 1e6, example = 0.5)]
    pub target_speed: f64,
}

/// Whether to sample the hip's path, and how finely.
#[derive(Debug, Clone, Copy, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryIn {
    /// The sampling interval (non-dimensional time).
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.05)]
    pub dt: f64,
}

/// What the walker does when its controller has no one-step answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RecoveryIn {
    /// Nothing: the walk ends (`fell`).
    #[default]
    None,
    /// Re-plan every step (fewest steps, up to 10) and take the plan's first step.
    Plan,
}

/// `POST /simulate` body.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateRequest {
    /// The nominal gait; its w₀ is the target until a target change.
    pub nominal: GaitIn,
    /// The mid-stance speed of step 0.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.37)]
    pub initial_speed: f64,
    /// How many steps to walk (at most 10000 by default).
    #[schema(minimum = 0, maximum = 10000, example = 10)]
    pub step_count: u32,
    /// The controller (default `switching`).
    #[serde(default)]
    pub strategy: StrategyIn,
    /// For `optimal` and for recovery plans (default `nearest_nominal`); otherwise unused.
    #[serde(default)]
    pub objective: ObjectiveIn,
    /// Limits on every step.
    pub limits: Option<LimitsIn>,
    /// Pushes at mid-stance, at most one a step.
    #[schema(max_items = 10000)]
    pub disturbances: Option<Vec<DisturbanceIn>>,
    /// Target changes (gait switches), at most one a step.
    #[schema(max_items = 10000)]
    pub target_changes: Option<Vec<TargetChangeIn>>,
    /// What to do when the controller has no one-step answer (default `none`).
    #[serde(default)]
    pub recovery: RecoveryIn,
    /// Sample the hip's path every `dt`.
    pub trajectory: Option<TrajectoryIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    pub units: Option<UnitsIn>,
}

/// One simulated step: a full step answer, its index and the push at its mid-stance.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct SimStepOut {
    /// The step's index, from 0.
    pub step: usize,
    /// The disturbance applied at its mid-stance (0 when none); `measured_speed` includes it.
    pub delta_speed: f64,
    /// Whether the step came from a recovery plan.
    pub planned: bool,
    /// The step.
    #[serde(flatten)]
    pub answer: StepOut,
}

/// Where and why a simulated walker fell.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct FallOut {
    /// The step at whose mid-stance no feasible step existed.
    pub step: usize,
    /// The disturbance applied at that mid-stance (0 when none).
    pub delta_speed: f64,
    /// The mid-stance speed the controller faced there, the disturbance included.
    pub measured_speed: f64,
    /// Why.
    pub reason: ReasonCode,
    /// Why, in words.
    pub detail: String,
    /// The margins of the step tried, when one was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ground_force: Option<GroundForceOut>,
    /// The margins that were too small (empty when the fall is not about a margin).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failed_margins: Option<Vec<MarginName>>,
    /// SI values, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<FallSi>,
}

/// Where it fell, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct FallSi {
    /// The disturbance, m/s.
    pub delta_speed_mps: f64,
    /// The hip speed at that mid-stance, m/s.
    pub measured_speed_mps: f64,
    /// The margins of the step tried as leg forces, when one was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ground_force_n: Option<model::GroundForceSi>,
}

/// The hip's path, sampled in time across the steps.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct TrajectoryOut {
    /// The sampling interval.
    pub dt: f64,
    /// Time since the first mid-stance (the last sample is the walk's last mid-stance).
    pub t: Vec<f64>,
    /// Hip position, forward (the first stance foot at 0).
    pub x: Vec<f64>,
    /// Hip height (on a unit circle about the stance foot).
    pub y: Vec<f64>,
    /// The step of each sample.
    pub step: Vec<usize>,
    /// Where each stance foot stood, and the foot after the last heel-strike.
    pub feet: Vec<f64>,
    /// The path in SI units, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<TrajectorySi>,
}

/// The hip's path in SI units: the same samples, scaled.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct TrajectorySi {
    /// The sampling interval, s.
    pub dt_s: f64,
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Hip position forward, m.
    pub x_m: Vec<f64>,
    /// Hip height, m.
    pub y_m: Vec<f64>,
    /// The feet, m.
    pub feet_m: Vec<f64>,
}

/// A simulated walk.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct SimulateOut {
    /// The steps taken.
    pub steps: Vec<SimStepOut>,
    /// Null when every step was taken; else where and why the walker fell.
    pub fell: Option<FallOut>,
    /// Sums over the steps.
    pub totals: TotalsOut,
    /// The hip's path, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<TrajectoryOut>,
}

/// Walks `step_count` steps from `initial_speed` under a controller, with pushes at mid-stance
/// and target changes; records every step, where it fell and why, and on request the hip path.
#[utoipa::path(
    post,
    path = "/simulate",
    tag = "control",
    request_body(content = SimulateRequest, examples(
        ("a push, recovered in one step" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 6, "disturbances": [{"step": 2, "delta_speed": 0.15}]}))),
        ("a gait switch" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 4, "strategy": "optimal", "target_changes": [{"step": 2, "target_speed": 0.5}]}))),
        ("a hard push, recovered by a plan, with the hip path" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 6, "strategy": "optimal", "recovery": "plan", "disturbances": [{"step": 1, "delta_speed": 0.55}], "trajectory": {"dt": 0.1}}))),
    )),
    responses(
        (status = 200, description = "The walk", body = SimulateOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
        (status = 503, response = super::docs::Overloaded),
    )
)]
pub async fn post_simulate(
    _accept: JsonOnly,
    State(state): State<AppState>,
    ApiJson(req): ApiJson<SimulateRequest>,
) -> Result<Json<SimulateOut>, ApiError> {
    let config = &state.config;
    let mut errors = Errors::default();
    let c = model::common(
        &req.nominal,
        req.limits.as_ref(),
        req.units.as_ref(),
        &mut errors,
    );
    let start = model::speed(req.initial_speed, "/initial_speed", &mut errors);
    let step_count = req.step_count as usize;
    if step_count > config.max_simulation_steps {
        errors.push(
            "/step_count",
            format!("at most {} steps", config.max_simulation_steps),
        );
    }
    let disturbances = req.disturbances.unwrap_or_default();
    let target_changes = req.target_changes.unwrap_or_default();
    for (name, len) in [
        ("/disturbances", disturbances.len()),
        ("/target_changes", target_changes.len()),
    ] {
        if len > config.max_simulation_steps {
            errors.push(
                name,
                format!("at most {} entries", config.max_simulation_steps),
            );
        }
    }
    let entries = |list: &[(u32, f64)]| {
        list.iter()
            .map(|&(k, v)| (k as usize, v))
            .collect::<Vec<_>>()
    };
    let schedule = crate::gait::simulate::Schedule::new(
        step_count,
        &entries(
            &disturbances
                .iter()
                .map(|d| (d.step, d.delta_speed))
                .collect::<Vec<_>>(),
        ),
        &entries(
            &target_changes
                .iter()
                .map(|t| (t.step, t.target_speed))
                .collect::<Vec<_>>(),
        ),
        // Level ground until the HTTP layer takes `terrain`.
        &[],
    )
    .map_err(|list| {
        for e in list {
            errors.push(format!("/{}/{}/{}", e.list, e.index, e.field), e.detail);
        }
    })
    .ok();
    if let Some(t) = req.trajectory {
        errors.at("/trajectory/dt", crate::gait::positive("dt", t.dt));
    }
    errors.finish(|| ())?;
    let (Some(c), Some(start)) = (c, start) else {
        return Err(ApiError::Internal);
    };
    let nominal = model::solve_nominal(&c.nominal)?;
    let sim = Simulation {
        nominal,
        initial_speed: start,
        strategy: req.strategy.into(),
        objective: req.objective.into(),
        limits: c.limits,
        schedule: schedule.ok_or(ApiError::Internal)?,
        recovery: match req.recovery {
            RecoveryIn::None => Recovery::None,
            RecoveryIn::Plan => Recovery::Plan {
                max_steps: crate::gait::plan::DEFAULT_MAX_STEPS,
            },
        },
    };
    let (units, dt, max_samples) = (
        c.units,
        req.trajectory.map(|t| t.dt),
        config.max_trajectory_samples,
    );
    super::blocking(move || {
        let walk = simulate(&sim)?;
        let trajectory = match dt {
            Some(dt) => Some(
                trajectory(&walk.steps, dt, max_samples)
                    .map_err(|e| ApiError::Solver(e, "/trajectory".to_owned()))?,
            ),
            None => None,
        };
        let units = units.as_ref();
        Ok(SimulateOut {
            totals: TotalsOut::new(&walk.totals(), units),
            steps: walk
                .steps
                .iter()
                .map(|s| {
                    let mut answer = StepOut::from_control(&s.control, units);
                    if let (Some(si), Some(u)) = (answer.si.as_mut(), units) {
                        si.delta_speed_mps = Some(u.speed_mps(s.delta_speed));
                    }
                    SimStepOut {
                        step: s.index,
                        delta_speed: s.delta_speed,
                        planned: s.planned,
                        answer,
                    }
                })
                .collect(),
            fell: walk.fell.map(|f| {
                let problem = super::error::Problem::from_gait(&f.error, "");
                FallOut {
                    step: f.step,
                    delta_speed: f.delta_speed,
                    measured_speed: f.measured_speed,
                    reason: problem.reason.unwrap_or(ReasonCode::NoSolution),
                    detail: problem.detail,
                    ground_force: problem.ground_force,
                    failed_margins: problem.failed_margins,
                    si: units.map(|u| FallSi {
                        delta_speed_mps: u.speed_mps(f.delta_speed),
                        measured_speed_mps: u.speed_mps(f.measured_speed),
                        ground_force_n: problem
                            .ground_force
                            .as_ref()
                            .map(|g| model::GroundForceSi::of(g, u)),
                    }),
                }
            }),
            trajectory: trajectory.zip(dt).map(|(t, dt)| {
                let si = units.map(|u| TrajectorySi {
                    dt_s: u.time_s(dt),
                    t_s: t.t.iter().map(|&v| u.time_s(v)).collect(),
                    x_m: t.x.iter().map(|&v| u.length_m(v)).collect(),
                    y_m: t.y.iter().map(|&v| u.length_m(v)).collect(),
                    feet_m: t.feet.iter().map(|&v| u.length_m(v)).collect(),
                });
                TrajectoryOut {
                    dt,
                    t: t.t,
                    x: t.x,
                    y: t.y,
                    step: t.step,
                    feet: t.feet,
                    si,
                }
            }),
        })
    })
    .await
    .map(Json)
}
