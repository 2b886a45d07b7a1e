//! The inputs of the solver benches, shared by `benches/solver.rs` (criterion) and
//! `examples/solver_counts.rs` (callgrind counts), so that both measure the same calls.

use compass_gait::gait::{Ground, Objective, Quantity, SteadyGait, Strategy};

/// The step height of the terrain benches: a 2 cm curb for a 1 m leg.
pub const STEP_UP: f64 = 0.02;

/// The slope of the steady-gait benches on a slope, in radians.
pub const SLOPE: f64 = 0.05;

/// The 2 cm step up.
pub fn step_up() -> Ground {
    Ground::step(STEP_UP).unwrap()
}

/// The paper's human gait (1.3 m/s, ℓ = 1 m, g = 10 m/s²).
pub fn human() -> SteadyGait {
    compass_gait::gait::figures::paper_nominal().unwrap()
}

/// The one-step controllers benched on level ground and onto the step: name, strategy,
/// objective and the start speed as a multiple of the target (below it on push-off's side,
/// above it on step-length's).
pub const CONTROLS: [(&str, Strategy, Objective, f64); 6] = [
    (
        "push_off",
        Strategy::PushOff,
        Objective::NearestNominal,
        0.9,
    ),
    (
        "step_length",
        Strategy::StepLength,
        Objective::NearestNominal,
        1.1,
    ),
    (
        "switching_below",
        Strategy::Switching,
        Objective::NearestNominal,
        0.9,
    ),
    (
        "switching_above",
        Strategy::Switching,
        Objective::NearestNominal,
        1.1,
    ),
    (
        "optimal_nearest_nominal",
        Strategy::Optimal,
        Objective::NearestNominal,
        1.1,
    ),
    (
        "optimal_least_work",
        Strategy::Optimal,
        Objective::LeastWork,
        1.1,
    ),
];

/// One quantity's constructor (`Quantity::HalfAngle`, …).
pub type Kind = fn(f64) -> Quantity;

/// The steady routes benched on level ground and on a slope.
pub const SLOPE_ROUTES: [(Kind, Kind); 6] = [
    (Quantity::HalfAngle, Quantity::MidstanceSpeed),
    (Quantity::HalfAngle, Quantity::PushOff),
    (Quantity::StepLength, Quantity::Speed),
    (Quantity::MidstanceSpeed, Quantity::PushOff),
    (Quantity::MidstanceSpeed, Quantity::Speed),
    (Quantity::PushOff, Quantity::Speed),
];

/// Each route's bench name (`half_angle+push_off`) and its two quantities at the gait `g`.
pub fn routes(g: &SteadyGait, kinds: &[(Kind, Kind)]) -> Vec<(String, Quantity, Quantity)> {
    kinds
        .iter()
        .map(|&(a, b)| {
            let (qa, qb) = (a(0.0), b(0.0));
            let name = format!("{}+{}", qa.name(), qb.name());
            (name, a(qa.of(g)), b(qb.of(g)))
        })
        .collect()
}

/// The gait on the slope with the same step length and speed as `g` (each slope route is
/// benched on it).
pub fn on_slope(g: &SteadyGait) -> SteadyGait {
    compass_gait::gait::GaitSpec::with_slope(
        Quantity::StepLength(g.step_length),
        Quantity::Speed(g.speed),
        SLOPE,
    )
    .unwrap()
    .solve()
    .unwrap()
}
