//! The wire model: every request and answer of the HTTP API, defined once, used by the server
//! (it deserializes requests and serializes answers) and by the client (the reverse), and
//! described by the spec from the same types. It depends on nothing but the solver.
//!
//! # Design
//! - One file per resource, named as its route: [`gait`], [`control`], [`reachability`],
//!   [`capture`], [`plan`], [`table`], [`simulate`], [`figures`], [`ops`]; what several share
//!   (units, limits, a gait named by its quantities, a step, sums, the problem document) is in
//!   [`common`].
//! - Requests are what a caller writes: optional keys are `Option`s, skipped when absent; the
//!   server validates them once, at its border (`TryFrom` in `crate::api::input`), into the
//!   solver's inputs.
//! - Answers are made from the solver's results by their `new`/`From` constructors, nothing
//!   else (a few are derived: 2θ, the strategy used, a table row's least margin).
//! - SI values come from one mechanism ([`si`]): an answer declares each dimensional quantity
//!   once, with its dimension, and its `si` object and that object's schema are made from
//!   that declaration.
//! - Enums are the solver's own (`Reason`, `Margin`, `Strategy`, `Objective`, `Recovery`,
//!   `BasinEdge`), written as their `code()` ([`codes`]): no mirror enums.

pub mod capture;
pub mod codes;
pub mod common;
pub mod control;
pub mod figures;
pub mod gait;
pub mod ops;
pub mod plan;
pub mod reachability;
pub mod si;
pub mod simulate;
pub mod table;

pub use capture::{CaptureOut, CaptureRequest};
pub use common::{
    AttemptOut, EnergyOut, Extras, FieldError, GaitIn, GroundForceOut, LimitsIn, OtherRootOut,
    Problem, StepOut, TotalsOut, UnitsIn,
};
pub use control::{BatchEntry, BatchOut, ControlOut, ControlRequest};
pub use figures::{
    BasinOut, BasinQuery, CaptureFigureOut, ControllersOut, CurveQuery, FeasibleRegionOut,
};
pub use gait::{GaitOut, GaitRequest};
pub use ops::Health;
pub use plan::{
    Compare, HorizonOut, HorizonPlanOut, MultipliersOut, OptimalityOut, PlanAnswer, PlanObjective,
    PlanOut, PlanRequest, ReactiveOut, ResidualsOut,
};
pub use reachability::{IntervalOut, ReachabilityOut, ReachabilityRequest};
pub use si::{Dimension, Si, SiValue};
pub use simulate::{
    DisturbanceIn, FallOut, SimStepOut, SimulateOut, SimulateRequest, TargetChangeIn, TrajectoryIn,
    TrajectoryOut, WalkStrategy,
};
pub use table::{TableOut, TableRequest, TableRow};
