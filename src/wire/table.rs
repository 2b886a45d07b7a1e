//! `POST /control/table`: a controller tabulated over a grid of measured speeds, JSON or CSV.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{GaitIn, LimitsIn, UnitsIn, is_default};
use super::si::{Dimension, Dimensional, Si, SiValue, Sink};
use crate::gait::control::Control;
use crate::gait::{GaitError, Objective, Reason, Strategy, Units};

/// `POST /control/table` body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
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
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The controller (default `switching`).
    #[serde(default, skip_serializing_if = "is_default")]
    pub strategy: Strategy,
    /// For `optimal` (default `nearest_nominal`); the other strategies take no notice of it.
    #[serde(default, skip_serializing_if = "is_default")]
    pub objective: Objective,
    /// Limits on every step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// One row of a control table: the controls at one measured speed, or why there are none.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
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
    pub strategy_used: Option<Strategy>,
    /// Why there is no step, when there is none.
    pub reason: Option<Reason>,
    /// SI values, when `units` were given (each null where the row has no step). In CSV these
    /// are the extra columns, in this order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<TableRow>)]
    pub si: Option<Si>,
}

impl TableRow {
    /// The row for measured speed `w` and the controller's answer there.
    #[must_use]
    pub fn new(w: f64, answer: &Result<Control, GaitError>, units: Option<&Units>) -> Self {
        let mut row = match answer {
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
                    strategy_used: Some(c.strategy_used),
                    ..TableRow::default()
                }
            }
            Err(e) => TableRow {
                measured_speed: w,
                reason: Some(e.reason().unwrap_or(Reason::NoSolution)),
                ..TableRow::default()
            },
        };
        row.si = units.map(|u| Si::of(&row, u));
        row
    }

    fn csv_line(&self, out: &mut String) {
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            self.measured_speed,
            self.ok,
            cell(self.half_angle),
            cell(self.interleg_angle),
            cell(self.push_off),
            cell(self.next_speed),
            cell(self.step_length),
            cell(self.step_time),
            cell(self.first_half_time),
            cell(self.push_off_work),
            cell(self.collision_loss),
            cell(self.min_ground_force),
            self.strategy_used.map_or("", Strategy::code),
            self.reason.map_or("", Reason::code),
        );
        for (_, v) in self.si.iter().flat_map(Si::iter) {
            out.push(',');
            if let SiValue::Number(x) = v {
                let _ = write!(out, "{x}");
            }
        }
        out.push('\n');
    }
}

impl Dimensional for TableRow {
    fn quantities(&self, si: &mut impl Sink) {
        use Dimension::{Energy, Force, Impulse, Length, Speed, Time};
        si.number("measured_speed_mps", Speed, self.measured_speed);
        si.maybe("push_off_ns", Impulse, self.push_off);
        si.maybe("next_speed_mps", Speed, self.next_speed);
        si.maybe("step_length_m", Length, self.step_length);
        si.maybe("step_time_s", Time, self.step_time);
        si.maybe("first_half_time_s", Time, self.first_half_time);
        si.maybe("push_off_work_j", Energy, self.push_off_work);
        si.maybe("collision_loss_j", Energy, self.collision_loss);
        si.maybe("min_ground_force_n", Force, self.min_ground_force);
    }
}

/// A control table.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct TableOut {
    /// The speed every row aims at.
    pub target_speed: f64,
    /// The rows, by increasing measured speed.
    pub rows: Vec<TableRow>,
    /// SI values, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<TableOut>)]
    pub si: Option<Si>,
}

/// The CSV columns of a table, before its SI columns.
const COLUMNS: &str = "measured_speed,ok,half_angle,interleg_angle,push_off,next_speed,step_length,step_time,first_half_time,push_off_work,collision_loss,min_ground_force,strategy_used,reason";

impl TableOut {
    /// The table of `rows`, each aimed at `target`.
    #[must_use]
    pub fn new(target: f64, rows: Vec<TableRow>, units: Option<&Units>) -> Self {
        let mut out = TableOut {
            target_speed: target,
            rows,
            si: None,
        };
        out.si = units.map(|u| Si::of(&out, u));
        out
    }

    /// The table as CSV: a header, then a line per row; with units, the rows' SI values as
    /// extra columns (named by their keys), empty cells where a row has no step.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::with_capacity(64 + self.rows.len() * 300);
        out.push_str(COLUMNS);
        if self.si.is_some() {
            for (key, _) in Si::keys_of::<TableRow>() {
                out.push(',');
                out.push_str(key);
            }
        }
        out.push('\n');
        self.rows.iter().for_each(|r| r.csv_line(&mut out));
        out
    }
}

impl Dimensional for TableOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("target_speed_mps", Dimension::Speed, self.target_speed);
    }
}

/// An optional number as a CSV cell (empty when absent).
pub(crate) fn cell(x: Option<f64>) -> String {
    x.map(|v| v.to_string()).unwrap_or_default()
}
