//! A controller tabulated over a grid of measured speeds: what an embedded controller
//! interpolates between steps (as Cornell Ranger does).

use rayon::prelude::*;

use super::cancel::Cancel;
use super::control::{Control, Objective, Strategy, control, control_on};
use super::terrain::Ground;
use super::{GaitError, Limits, SteadyGait, positive};

/// Grids at least this long are computed in parallel (below it, threads cost more than they save).
pub const PARALLEL_ROWS: usize = 256;

/// `count` evenly spaced speeds from `from` to `to`, both included.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a speed outside (0, 1e6], `from > to`, `count` of 0, or a
/// single row with `from ≠ to`.
///
/// # Examples
/// ```
/// use compass_gait::gait::table::speed_grid;
/// assert_eq!(speed_grid(0.2, 0.4, 3).unwrap(), vec![0.2, 0.3, 0.4]);
/// assert_eq!(speed_grid(0.2, 0.9, 8).unwrap()[3], 0.5);
/// assert!(speed_grid(0.4, 0.2, 3).is_err());
/// ```
pub fn speed_grid(from: f64, to: f64, count: usize) -> Result<Vec<f64>, GaitError> {
    let (from, to) = (positive("from_speed", from)?, positive("to_speed", to)?);
    let bad = |quantity, detail| Err(GaitError::InvalidInput { quantity, detail });
    if from > to {
        return bad("to_speed", "must not be below from_speed");
    }
    match count {
        0 => bad("count", "must be at least 1"),
        1 if from != to => bad(
            "count",
            "must be at least 2 when from_speed differs from to_speed",
        ),
        1 => Ok(vec![from]),
        // Each point rounded to 15 significant digits (a change below 1e-15 relative), so that
        // a decimal grid prints as decimals: 0.4, not 0.39999999999999997.
        n => {
            let last = (n - 1) as f64;
            let round15 = |x: f64| format!("{x:.14e}").parse().unwrap_or(x);
            Ok((0..n)
                .map(|i| round15((from * (last - i as f64) + to * i as f64) / last))
                .collect())
        }
    }
}

/// The controller's answer at each speed, in order (in parallel for long grids).
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Limits, Objective, Quantity, Strategy, Reason};
/// use compass_gait::gait::table::{control_table, speed_grid};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let speeds = speed_grid(0.1, 0.9, 9).unwrap();
/// let rows = control_table(&nominal, &speeds, nominal.midstance_speed, Strategy::PushOff, Objective::default(), &Limits::NONE);
/// // Push-off control answers below the target and needs a pull well above it.
/// assert!(rows[0].is_ok());
/// assert_eq!(rows[7].as_ref().unwrap_err().reason(), Some(Reason::NegativePushOff));
/// ```
#[must_use]
pub fn control_table(
    nominal: &SteadyGait,
    speeds: &[f64],
    target: f64,
    strategy: Strategy,
    objective: Objective,
    limits: &Limits,
) -> Vec<Result<Control, GaitError>> {
    let row = |&w: &f64| control(nominal, w, target, strategy, objective, limits);
    if speeds.len() >= PARALLEL_ROWS {
        speeds.par_iter().map(row).collect()
    } else {
        speeds.iter().map(row).collect()
    }
}

/// [`control_table`] for one step height (or slope) for the whole table: a robot's table for
/// a stair, each row the controller's answer for a step onto `ground`. On level ground it is
/// [`control_table`] (the same rows, bit for bit).
///
/// # Formula
/// Row k is [`control_on`] at `speeds[k]` (in parallel from [`PARALLEL_ROWS`] rows).
///
/// # Errors
/// None for the table; each row is the controller's answer or its error.
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Ground, Limits, Objective, Quantity, Strategy};
/// use compass_gait::gait::table::{control_table, control_table_on, speed_grid};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let speeds = speed_grid(0.2, 0.5, 4).unwrap();
/// let stair = Ground::step(0.15).unwrap();
/// let rows = control_table_on(&nominal, &speeds, nominal.midstance_speed, &stair, Strategy::PushOff, Objective::default(), &Limits::NONE);
/// let flat = control_table(&nominal, &speeds, nominal.midstance_speed, Strategy::PushOff, Objective::default(), &Limits::NONE);
/// // Every row that answers on the stair pushes off harder than on level ground.
/// for (up, level) in rows.iter().zip(&flat) {
///     if let (Ok(up), Ok(level)) = (up, level) {
///         assert!(up.step.push_off > level.step.push_off && up.step.rise == 0.15);
///     }
/// }
/// ```
#[must_use]
pub fn control_table_on(
    nominal: &SteadyGait,
    speeds: &[f64],
    target: f64,
    ground: &Ground,
    strategy: Strategy,
    objective: Objective,
    limits: &Limits,
) -> Vec<Result<Control, GaitError>> {
    if ground.is_level() {
        return control_table(nominal, speeds, target, strategy, objective, limits);
    }
    let row = |&w: &f64| control_on(nominal, w, target, ground, strategy, objective, limits);
    if speeds.len() >= PARALLEL_ROWS {
        speeds.par_iter().map(row).collect()
    } else {
        speeds.iter().map(row).collect()
    }
}

/// [`control_table_on`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled:
/// each row looks at the token before it is computed (a row costs microseconds), and a
/// cancelled table computes no more rows.
///
/// # Errors
/// [`GaitError::Cancelled`]; otherwise each row is the controller's answer or its error.
#[allow(clippy::too_many_arguments)]
pub fn control_table_until(
    nominal: &SteadyGait,
    speeds: &[f64],
    target: f64,
    ground: &Ground,
    strategy: Strategy,
    objective: Objective,
    limits: &Limits,
    cancel: &Cancel,
) -> Result<Vec<Result<Control, GaitError>>, GaitError> {
    let row = |&w: &f64| {
        cancel.check()?;
        control_on(nominal, w, target, ground, strategy, objective, limits)
    };
    let rows: Vec<_> = if speeds.len() >= PARALLEL_ROWS {
        speeds.par_iter().map(row).collect()
    } else {
        speeds.iter().map(row).collect()
    };
    cancel.check()?;
    Ok(rows)
}
