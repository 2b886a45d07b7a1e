//! One-step reachability of a pair of mid-stance speeds (§5.4, Fig 5).

use super::control::{Objective, choose, unreachable};
use super::family::Family;
use super::terrain::{Ground, Surface};
use super::{GaitError, HalfAngleInterval, Limits, Step, positive, target};

/// Which half-angles take the walker from one mid-stance speed to another in one step.
#[derive(Debug, Clone, PartialEq)]
pub struct Reachability {
    /// The maximal intervals of θ that work (at most two on level ground or a step height,
    /// three on an uphill slope), each with its push-off range.
    pub intervals: Vec<HalfAngleInterval>,
    /// A recommended step: the least push-off work (see [`Objective::LeastWork`]).
    pub choice: Option<Step>,
    /// Why the pair is not reachable, when it is not.
    pub unreachable: Option<GaitError>,
}

impl Reachability {
    /// Whether some step works.
    #[must_use]
    pub fn reachable(&self) -> bool {
        !self.intervals.is_empty()
    }
}

/// Every θ for which some push-off `0 ≤ P ≤ max_push_off` takes `from_speed` to `to_speed`
/// with every margin at least the required one, found from the closed form of P(θ).
///
/// # Formula
/// θ must satisfy `3 cos θ − 2 − max(wᵢ, wᵢ₊₁)² ≥ F` (Eqns 3 and 7, closed form) and the
/// half-angle limits; on what is left, P(θ) (see [`super::required_push_off`]) is monotone on
/// at most two pieces, so the band `0 ≤ P ≤ P_max` is cut out by one root per end.
///
/// # Errors
/// [`GaitError::InvalidInput`] for `from` outside (0, 1e6] or `to` outside [1e-6, 1e6]. An
/// unreachable pair is not an
/// error: it has no intervals and says why.
///
/// # Examples
/// ```
/// use compass_gait::gait::{reachability, Limits};
/// // Speeding up is always possible (small step, big push-off) ...
/// assert!(reachability(0.2, 0.8, &Limits::NONE).unwrap().reachable());
/// // ... slowing down hard is not: the long step it needs leaves the ground (Eqn 3).
/// assert!(!reachability(0.95, 0.05, &Limits::NONE).unwrap().reachable());
/// ```
pub fn reachability(
    from_speed: f64,
    to_speed: f64,
    limits: &Limits,
) -> Result<Reachability, GaitError> {
    let wi = positive("from_speed", from_speed)?;
    let wt = target("to_speed", to_speed)?;
    reach(&Family::new(wi, wt), wi, wt, limits)
}

/// [`reachability`] for a step on `ground` (a step up or down ahead, or a slope); on level
/// ground [`reachability`] itself.
///
/// # Formula
/// θ must exceed the shortest step the ground allows ([`Ground::min_half_angle`]) and keep
/// `cos(θ − δ) − v⁻² ≥ F` and `cos(θ + δ) − v⁺² ≥ F` (each a closed-form bound on θ); on what
/// is left P(θ) ([`super::required_push_off_on`]) is monotone on at most three pieces, so the
/// band `0 ≤ P ≤ P_max` is cut out by one root per end.
///
/// # Errors
/// As [`reachability`]. An unreachable pair is not an error; too steep a step for every
/// admissible θ is said in `unreachable` ([`super::Reason::StepTooSteep`]).
///
/// # Examples
/// ```
/// use compass_gait::gait::{reachability, reachability_on, Ground, Limits};
/// let up = Ground::step(0.1).unwrap();
/// let r = reachability_on(0.3, 0.3, &up, &Limits::NONE).unwrap();
/// // A 10 cm step up is reachable at the same speed, but only with steps long enough for it.
/// assert!(r.reachable());
/// assert!(r.intervals[0].min_half_angle > up.min_half_angle());
/// assert_eq!(reachability_on(0.3, 0.5, &Ground::LEVEL, &Limits::NONE).unwrap(),
///            reachability(0.3, 0.5, &Limits::NONE).unwrap());
/// ```
pub fn reachability_on(
    from_speed: f64,
    to_speed: f64,
    ground: &Ground,
    limits: &Limits,
) -> Result<Reachability, GaitError> {
    if ground.is_level() {
        return reachability(from_speed, to_speed, limits);
    }
    let wi = positive("from_speed", from_speed)?;
    let wt = target("to_speed", to_speed)?;
    reach(&Family::on(wi, wt, ground), wi, wt, limits)
}

/// Reachability by `family`'s intervals, with the least-work choice.
fn reach(
    family: &Family<impl Surface>,
    wi: f64,
    wt: f64,
    limits: &Limits,
) -> Result<Reachability, GaitError> {
    let family = *family;
    let intervals = family.feasible_intervals(limits);
    if intervals.is_empty() {
        return Ok(Reachability {
            intervals,
            choice: None,
            unreachable: Some(unreachable(&family, wi, wt, limits)),
        });
    }
    match choose(
        &family,
        &intervals,
        wi,
        wt,
        Objective::LeastWork,
        None,
        limits,
    ) {
        Ok(c) => Ok(Reachability {
            intervals,
            choice: Some(c.step),
            unreachable: None,
        }),
        Err(e) => Ok(Reachability {
            intervals,
            choice: None,
            unreachable: Some(e),
        }),
    }
}
