//! Cancellation of long computations: a flag another thread may set, and a deadline.
//!
//! The loops of the long computations (a walk's steps, a plan's steps, a table's rows, a
//! figure's samples and grid cells) call [`Cancel::check`] once per item of work (each a few
//! µs to a millisecond at most), so that a computation nobody waits for any more stops soon:
//! a check is one relaxed atomic load, and a clock read only when a deadline is set.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::GaitError;

/// A cancellation token: cancelled once [`Cancel::cancel`] has been called on it or a clone
/// of it, or once its deadline has passed. Clones share the flag.
///
/// ```
/// use compass_gait::gait::Cancel;
/// let cancel = Cancel::new(None);
/// assert!(cancel.check().is_ok());
/// cancel.clone().cancel();
/// assert!(cancel.check().is_err());
/// ```
#[derive(Debug, Clone)]
pub struct Cancel {
    flag: Arc<AtomicBool>,
    deadline: Option<Instant>,
}

impl Cancel {
    /// A token that is cancelled when told to, or at `deadline` (if any).
    #[must_use]
    pub fn new(deadline: Option<Instant>) -> Self {
        Cancel {
            flag: Arc::new(AtomicBool::new(false)),
            deadline,
        }
    }

    /// A token that is never cancelled (what the functions without a token use).
    #[must_use]
    pub fn never() -> Self {
        Cancel::new(None)
    }

    /// Cancels the computation (and every one sharing this token's flag).
    pub fn cancel(&self) {
        self.flag.store(true, Ordering::Relaxed);
    }

    /// Whether the computation should stop: told to, or past its deadline.
    #[must_use]
    pub fn is_cancelled(&self) -> bool {
        self.flag.load(Ordering::Relaxed) || self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// `Ok` while the computation should go on.
    ///
    /// # Errors
    /// [`GaitError::Cancelled`] once it is cancelled.
    #[inline]
    pub fn check(&self) -> Result<(), GaitError> {
        if self.is_cancelled() {
            Err(GaitError::Cancelled)
        } else {
            Ok(())
        }
    }

    /// The deadline, if any.
    #[must_use]
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }
}

impl Default for Cancel {
    fn default() -> Self {
        Cancel::never()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::simulate::{Recovery, Schedule, Simulation, simulate, simulate_until};
    use crate::gait::{GaitSpec, Limits, Objective, Quantity, Strategy};
    use std::time::Duration;

    fn walk(steps: usize) -> Simulation {
        let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41))
            .and_then(|g| g.solve())
            .expect("nominal");
        Simulation {
            initial_speed: nominal.midstance_speed,
            nominal,
            strategy: Strategy::Optimal.into(),
            objective: Objective::default(),
            limits: Limits::NONE,
            schedule: Schedule::steps(steps),
            recovery: Recovery::Plan { max_steps: 10 },
        }
    }

    #[test]
    fn a_token_is_cancelled_when_told_or_at_its_deadline() {
        let never = Cancel::never();
        assert!(never.check().is_ok() && !never.is_cancelled());
        let told = Cancel::new(None);
        let clone = told.clone();
        clone.cancel();
        assert_eq!(told.check(), Err(GaitError::Cancelled));
        let past = Cancel::new(Some(Instant::now()));
        assert_eq!(past.check(), Err(GaitError::Cancelled));
        let later = Cancel::new(Some(Instant::now() + Duration::from_secs(60)));
        assert!(later.check().is_ok());
    }

    #[test]
    fn a_cancelled_walk_stops_and_an_uncancelled_one_is_the_plain_walk() {
        let sim = walk(200);
        let plain = simulate(&sim).expect("walk");
        assert_eq!(simulate_until(&sim, &Cancel::never()), Ok(plain));
        let cancel = Cancel::new(None);
        cancel.cancel();
        assert_eq!(simulate_until(&sim, &cancel), Err(GaitError::Cancelled));
        assert_eq!(
            simulate_until(&sim, &Cancel::new(Some(Instant::now()))),
            Err(GaitError::Cancelled)
        );
    }

    #[test]
    fn a_walk_cancelled_from_another_thread_stops_within_milliseconds() {
        let sim = walk(crate::gait::plan::MAX_PLAN_STEPS * 100);
        let cancel = Cancel::new(None);
        let remote = cancel.clone();
        let started = Instant::now();
        let stopper = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(20));
            remote.cancel();
            Instant::now()
        });
        let result = simulate_until(&sim, &cancel);
        let stopped = Instant::now();
        let cancelled_at = stopper.join().expect("thread");
        // The walk is long enough (100,000 steps) to still run at 20 ms, even in release.
        assert_eq!(result.map(|w| w.steps.len()), Err(GaitError::Cancelled));
        assert!(
            stopped.duration_since(cancelled_at) < Duration::from_millis(50),
            "stopped {:?} after the cancel ({:?} in all)",
            stopped.duration_since(cancelled_at),
            started.elapsed()
        );
    }
}
