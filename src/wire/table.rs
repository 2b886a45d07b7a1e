//! `POST /control/table`: a controller tabulated over a grid of measured speeds, JSON or CSV.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{Extras, GaitIn, LimitsIn, UnitsIn, is_default};
use super::si::{Dimension, Dimensional, Si, SiValue, Sink};
use crate::gait::control::Control;
use crate::gait::{GaitError, Objective, Reason, Strategy};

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
    /// One step height for every row, per ℓ (default 0: level): a robot's table for a stair.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = -2.0, exclusive_maximum = 2.0, example = 0.15)]
    pub step_height: Option<f64>,
    /// The step height in m (with `units`), instead of `step_height`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_height_m: Option<f64>,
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
    /// On terrain: the step height of every row, as asked (also where a row has no step).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_height: Option<f64>,
    /// On terrain: the rise of the row's step (null where it has none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rise: Option<Option<f64>>,
    /// T.
    pub step_time: Option<f64>,
    /// T½(wᵢ, θ), mid-stance to heel-strike.
    pub first_half_time: Option<f64>,
    /// Wₚ.
    pub push_off_work: Option<f64>,
    /// C.
    pub collision_loss: Option<f64>,
    /// On terrain: the potential energy gained, h (null where the row has no step).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_gain: Option<Option<f64>>,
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
    /// The row for measured speed `w` and the controller's answer there, over ground of
    /// `step_height`.
    #[must_use]
    pub fn new(
        w: f64,
        answer: &Result<Control, GaitError>,
        step_height: f64,
        extras: Extras,
    ) -> Self {
        let step = answer.as_ref().ok().map(|c| &c.step);
        let terrain = |x: Option<f64>| extras.terrain.then_some(x);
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
        row.step_height = extras.terrain(step_height);
        row.rise = terrain(step.map(|s| s.rise));
        row.height_gain = terrain(step.map(|s| s.energy.height_gain));
        row.si = extras.si(&row);
        row
    }

    fn csv_line(&self, out: &mut String) {
        let _ = write!(
            out,
            "{},{},{},{},{},{},{}",
            self.measured_speed,
            self.ok,
            cell(self.half_angle),
            cell(self.interleg_angle),
            cell(self.push_off),
            cell(self.next_speed),
            cell(self.step_length),
        );
        if let (Some(h), Some(rise)) = (self.step_height, self.rise) {
            let _ = write!(out, ",{h},{}", cell(rise));
        }
        let _ = write!(
            out,
            ",{},{},{},{}",
            cell(self.step_time),
            cell(self.first_half_time),
            cell(self.push_off_work),
            cell(self.collision_loss),
        );
        if let Some(gain) = self.height_gain {
            let _ = write!(out, ",{}", cell(gain));
        }
        let _ = write!(
            out,
            ",{},{},{}",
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
        si.optional("step_height_m", Length, self.step_height);
        if let Some(rise) = self.rise {
            si.maybe("rise_m", Length, rise);
        }
        si.maybe("step_time_s", Time, self.step_time);
        si.maybe("first_half_time_s", Time, self.first_half_time);
        si.maybe("push_off_work_j", Energy, self.push_off_work);
        si.maybe("collision_loss_j", Energy, self.collision_loss);
        if let Some(gain) = self.height_gain {
            si.maybe("height_gain_j", Energy, gain);
        }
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

/// The CSV columns of a table, before its SI columns (the terrain's only on terrain).
const COLUMNS: [(&str, bool); 17] = [
    ("measured_speed", false),
    ("ok", false),
    ("half_angle", false),
    ("interleg_angle", false),
    ("push_off", false),
    ("next_speed", false),
    ("step_length", false),
    ("step_height", true),
    ("rise", true),
    ("step_time", false),
    ("first_half_time", false),
    ("push_off_work", false),
    ("collision_loss", false),
    ("height_gain", true),
    ("min_ground_force", false),
    ("strategy_used", false),
    ("reason", false),
];

impl TableOut {
    /// The table of `rows`, each aimed at `target`.
    #[must_use]
    pub fn new(target: f64, rows: Vec<TableRow>, extras: Extras) -> Self {
        let mut out = TableOut {
            target_speed: target,
            rows,
            si: None,
        };
        out.si = extras.si(&out);
        out
    }

    /// The table as CSV: a header, then a line per row (the columns of a JSON row, the
    /// terrain's only on terrain); with units, the rows' SI values as extra columns (named by
    /// their keys), empty cells where a row has no step.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::with_capacity(64 + self.rows.len() * 300);
        let first = self.rows.first();
        let terrain = first.is_some_and(|r| r.step_height.is_some());
        let columns = COLUMNS.iter().filter(|(_, t)| terrain || !t);
        let si = first.and_then(|r| r.si.as_ref());
        let si_columns = si.into_iter().flat_map(Si::iter).map(|(k, _)| k);
        let header: Vec<&str> = columns.map(|(c, _)| *c).chain(si_columns).collect();
        out.push_str(&header.join(","));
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
