//! Validation: a request becomes its solver inputs once, at the border, by `TryFrom` (with the
//! configured bounds when the request's size is bounded). The raw request (a wire type) and
//! the resolved input (a type here, holding solver types) differ on purpose: what a handler
//! gets is valid. Every value found wrong is reported, each at its JSON pointer; a nominal gait
//! with no physical answer is then reported as such, located at `/nominal`.

use super::error::ApiError;
use crate::config::Config;
use crate::gait::figures::{
    self, DEFAULT_RESOLUTION, MAX_CURVE_RESOLUTION, MAX_GRID_RESOLUTION, PAPER_GRAVITY_MPS2,
    PAPER_LEG_LENGTH_M, SpeedRange,
};
use crate::gait::horizon::{HorizonInput, HorizonObjective, HorizonSpec, MAX_HORIZON};
use crate::gait::plan::{DEFAULT_MAX_STEPS, MAX_PLAN_STEPS};
use crate::gait::simulate::{Receding, Recovery, Schedule, Simulation, Stepper};
use crate::gait::table::speed_grid;
use crate::gait::{
    self, GaitError, GaitSpec, Ground, Limits, Objective, Quantity, SteadyGait, Strategy, Units,
};
use crate::wire::plan::{Compare, PlanObjective};
use crate::wire::{
    BasinQuery, CaptureRequest, ControlRequest, CurveQuery, Extras, FieldError, GaitIn,
    GaitRequest, LimitsIn, PlanRequest, ReachabilityRequest, SimulateRequest, TableRequest,
    UnitsIn, WalkStrategy,
};

/// What is wrong with a request, collected while it is converted: field errors, and the first
/// physical failure found on the way (a human gait too fast to exist, say).
#[derive(Debug, Default)]
pub struct Errors {
    fields: Vec<FieldError>,
    physical: Option<(GaitError, String)>,
}

impl Errors {
    /// Records a solver error under `prefix` (a JSON pointer), returning `None`.
    pub fn solver<T>(&mut self, prefix: &str, r: Result<T, GaitError>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(GaitError::InvalidInput { quantity, detail }) => {
                self.push(format!("{prefix}/{quantity}"), detail);
                None
            }
            Err(other) => {
                self.physical.get_or_insert((other, prefix.to_owned()));
                None
            }
        }
    }

    /// Records a solver's verdict on one value at exactly `pointer`, returning the value.
    pub fn at<T>(&mut self, pointer: &str, r: Result<T, GaitError>) -> Option<T> {
        match r {
            Err(GaitError::InvalidInput { detail, .. }) => {
                self.push(pointer, detail);
                None
            }
            other => self.solver(pointer, other),
        }
    }

    /// Records a field error.
    pub fn push(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.fields.push(FieldError::new(pointer, detail));
    }

    /// `Ok(value)` when nothing was recorded and every part is there.
    ///
    /// # Errors
    /// [`ApiError::Invalid`] with every field error, else [`ApiError::Solver`] with the
    /// physical failure.
    pub fn finish<T>(self, value: Option<T>) -> Result<T, ApiError> {
        match (self.fields.is_empty(), self.physical) {
            (false, _) => Err(ApiError::Invalid(self.fields)),
            (true, Some((e, prefix))) => Err(ApiError::Solver(e, prefix)),
            (true, None) => value.ok_or(ApiError::Internal),
        }
    }
}

/// Units from the request (defaults for missing fields); `None` when none were given.
fn units(input: Option<&UnitsIn>, errors: &mut Errors) -> Option<Units> {
    let u = input?;
    let d = Units::default();
    let units = Units::new(
        u.leg_length_m.unwrap_or(d.leg_length_m()),
        u.gravity_mps2.unwrap_or(d.gravity_mps2()),
        u.mass_kg.unwrap_or(d.mass_kg()),
    );
    Some(errors.solver("/units", units).unwrap_or(d))
}

/// Limits from the request.
fn limits(input: Option<&LimitsIn>, errors: &mut Errors) -> Limits {
    let Some(l) = input else { return Limits::NONE };
    let limits = Limits::new(
        l.max_push_off,
        l.min_half_angle,
        l.max_half_angle,
        l.min_ground_force,
    );
    errors.solver("/limits", limits).unwrap_or(Limits::NONE)
}

/// The gait spec named by `gait` (at pointer `at`): exactly two quantities, at most one of them
/// an angle, or `human_speed_mps` alone (with `units`).
fn gait_spec(gait: &GaitIn, units: &Units, at: &str, errors: &mut Errors) -> Option<GaitSpec> {
    let quantities = gait.quantities();
    let slope = gait.slope.unwrap_or(0.0);
    if let Some(human) = gait.human_speed_mps {
        if !quantities.is_empty() {
            errors.push(
                format!("{at}/human_speed_mps"),
                "human_speed_mps names a whole gait: give it alone",
            );
            return None;
        }
        let spec = GaitSpec::human(human, units).and_then(|s| s.on_slope(slope));
        return errors.solver(at, spec);
    }
    let angles = quantities
        .iter()
        .filter(|q| {
            matches!(
                q,
                Quantity::HalfAngle(_) | Quantity::InterlegAngle(_) | Quantity::StepLength(_)
            )
        })
        .count();
    if angles > 1 {
        errors.push(
            at,
            "half_angle, interleg_angle and step_length name the same quantity: give at most one",
        );
        return None;
    }
    let [a, b] = quantities[..] else {
        let names: Vec<&str> = quantities.iter().map(|q| q.name()).collect();
        errors.push(
            at,
            format!(
                "a gait is fixed by exactly two quantities (or human_speed_mps alone); got {}",
                if names.is_empty() {
                    "none".to_owned()
                } else {
                    names.join(", ")
                }
            ),
        );
        return None;
    };
    if gait.slope.is_some() {
        // On a slope P₀ = 0 is a gait (a passive one): the slope's constructor says which
        // values are valid there.
        return errors.solver(at, GaitSpec::with_slope(a, b, slope));
    }
    // Validate each on its own first, so that both bad values are reported.
    let (a, b) = (
        errors.solver(at, a.validate()),
        errors.solver(at, b.validate()),
    );
    errors.solver(at, GaitSpec::new(a?, b?))
}

/// The ground of one step: `step_height` (per ℓ) or `step_height_m` (in m, with units), at
/// most one; level when neither is given.
fn step_ground(
    (h, h_m): (Option<f64>, Option<f64>),
    units: Option<&Units>,
    errors: &mut Errors,
) -> Option<Ground> {
    let h = match (h, h_m, units) {
        (None, None, _) => return Some(Ground::LEVEL),
        (Some(h), None, _) => h,
        (None, Some(m), Some(u)) => m / u.leg_length_m(),
        (None, Some(_), None) => {
            errors.push(
                "/step_height_m",
                "give units with it (or step_height, per leg length)",
            );
            return None;
        }
        (Some(_), Some(_), _) => {
            errors.push(
                "/step_height_m",
                "give step_height or step_height_m, not both",
            );
            return None;
        }
    };
    let at = if h_m.is_some() {
        "/step_height_m"
    } else {
        "/step_height"
    };
    errors.at(at, Ground::step(h))
}

/// A plan's arrival time and distance, non-dimensional: each given as itself or in SI
/// (`arrival_time_s`, `distance_m`, with units), at most one of the two; `None` where neither
/// was given.
fn time_and_distance(
    (t, t_s): (Option<f64>, Option<f64>),
    (d, d_m): (Option<f64>, Option<f64>),
    units: Option<&Units>,
    errors: &mut Errors,
) -> Option<(Option<f64>, Option<f64>)> {
    let mut one = |plain: Option<f64>,
                   si: Option<f64>,
                   (name, si_name): (&str, &str),
                   per_si: f64| match (plain, si, units) {
        (Some(_), Some(_), _) => {
            errors.push(
                format!("/{si_name}"),
                format!("give {name} or {si_name}, not both"),
            );
            None
        }
        (None, Some(_), None) => {
            errors.push(
                format!("/{si_name}"),
                format!("give units with it (or {name})"),
            );
            None
        }
        // The SI value is checked as given (the spec's range is in SI); the plan then checks
        // the converted one.
        (None, Some(x), Some(_)) if !(x > 0.0 && x <= 1e6) => {
            errors.push(
                format!("/{si_name}"),
                "must be a number in (0, 1e6]".to_owned(),
            );
            None
        }
        (None, Some(x), Some(_)) => Some(Some(x * per_si)),
        (plain, None, _) => Some(plain),
    };
    // A second of time is 1/√(ℓ/g) time units; a metre 1/ℓ leg lengths.
    let (per_s, per_m) = units.map_or((1.0, 1.0), |u| {
        (1.0 / u.time_s(1.0), 1.0 / u.leg_length_m())
    });
    let t = one(t, t_s, ("arrival_time", "arrival_time_s"), per_s);
    let d = one(d, d_m, ("distance", "distance_m"), per_m);
    Some((t?, d?))
}

/// [`planner_error`], with the pointer of a quantity given in SI at its SI name.
fn planner_error_in(si: (bool, bool)) -> impl Fn(GaitError) -> ApiError {
    move |e| match planner_error(e) {
        ApiError::Invalid(mut fields) => {
            for f in &mut fields {
                match f.pointer.as_str() {
                    "/arrival_time" if si.0 => f.pointer = "/arrival_time_s".to_owned(),
                    "/distance" if si.1 => f.pointer = "/distance_m".to_owned(),
                    _ => {}
                }
            }
            ApiError::Invalid(fields)
        }
        other => other,
    }
}

/// A list of step heights, per ℓ: `terrain` or `terrain_m` (in m, with units), at most one,
/// and at most `max` long; with the name of the list given (for pointers into it).
fn heights(
    (list, list_m): (Option<&Vec<f64>>, Option<&Vec<f64>>),
    units: Option<&Units>,
    max: usize,
    errors: &mut Errors,
) -> Option<(Vec<f64>, &'static str)> {
    let (heights, name) = match (list, list_m, units) {
        (None, None, _) => return Some((Vec::new(), "terrain")),
        (Some(h), None, _) => (h.clone(), "terrain"),
        (None, Some(m), Some(u)) => {
            let per_leg = m.iter().map(|x| x / u.leg_length_m()).collect();
            (per_leg, "terrain_m")
        }
        (None, Some(_), None) => {
            errors.push(
                "/terrain_m",
                "give units with it (or terrain, per leg length)",
            );
            return None;
        }
        (Some(_), Some(_), _) => {
            errors.push("/terrain_m", "give terrain or terrain_m, not both");
            return None;
        }
    };
    if heights.len() > max {
        errors.push(
            format!("/{name}"),
            format!(
                "holds {} heights; at most {max} (one a step)",
                heights.len()
            ),
        );
        return None;
    }
    Some((heights, name))
}

/// The nominal gait of a controller request, solved and remembered per worker thread: a
/// walking robot sends the same nominal with every step, and its solve (a root search, ~1 µs)
/// need not be repeated. The memo holds answers only (never errors); the solver is
/// deterministic, so an answer from the memo is the answer the solver would give.
///
/// # Errors
/// The solver's, for a nominal gait with no feasible solution.
pub fn nominal_gait(spec: &GaitSpec) -> Result<SteadyGait, GaitError> {
    use std::cell::RefCell;
    const SLOTS: usize = 8;
    /// A ring of the last solves: the next slot to fill, and the slots.
    type Memo = (usize, [Option<(GaitSpec, SteadyGait)>; SLOTS]);
    thread_local! {
        static MEMO: RefCell<Memo> = const { RefCell::new((0, [None; SLOTS])) };
    }
    let hit = MEMO.with_borrow(|(_, slots)| {
        slots
            .iter()
            .flatten()
            .find(|(s, _)| s == spec)
            .map(|(_, g)| *g)
    });
    if let Some(g) = hit {
        return Ok(g);
    }
    let gait = spec.solve()?;
    MEMO.with_borrow_mut(|(next, slots)| {
        slots[*next] = Some((*spec, gait));
        *next = (*next + 1) % SLOTS;
    });
    Ok(gait)
}

/// The nominal gait, limits and units that every controller request takes.
pub struct Controller {
    /// The nominal gait, solved.
    pub nominal: SteadyGait,
    /// The limits on every step.
    pub limits: Limits,
    /// What the answer shows: SI values with units, the terrain's keys when the nominal gait
    /// is on a slope or the request gives a terrain.
    pub extras: Extras,
}

/// Validates a request's nominal gait, limits and units with `rest` (the request's own checks,
/// run on the same `errors`), then solves the nominal (its failure located at `/nominal`).
fn controller<T>(
    (nominal, l, u): (&GaitIn, Option<&LimitsIn>, Option<&UnitsIn>),
    rest: impl FnOnce(&mut Errors, Option<&Units>) -> Option<T>,
) -> Result<(Controller, T), ApiError> {
    let mut errors = Errors::default();
    let units = units(u, &mut errors);
    let limits = limits(l, &mut errors);
    let nominal_slope = nominal.slope;
    let spec = gait_spec(nominal, &units.unwrap_or_default(), "/nominal", &mut errors);
    let rest = rest(&mut errors, units.as_ref());
    let (spec, rest) = errors.finish(spec.zip(rest))?;
    let nominal = nominal_gait(&spec).map_err(|e| ApiError::Solver(e, "/nominal".to_owned()))?;
    let extras = Extras {
        units,
        terrain: nominal_slope.is_some(),
    };
    Ok((
        Controller {
            nominal,
            limits,
            extras,
        },
        rest,
    ))
}

/// The ground of a controller's step: the step height asked for, or else the nominal gait's
/// slope (level on level ground); either shows the terrain's keys.
fn step_or_slope(step: Ground, controller: &mut Controller, asked: Option<f64>) -> Ground {
    if asked.is_some() {
        controller.extras.terrain = true;
        return step;
    }
    Ground::slope(controller.nominal.slope).unwrap_or(Ground::LEVEL)
}

/// A speed to start from (in (0, 1e6]) at `pointer`.
fn speed(x: f64, pointer: &str, errors: &mut Errors) -> Option<f64> {
    errors.at(pointer, gait::positive("speed", x))
}

/// A speed to reach (in [1e-6, 1e6]) at `pointer`, when given.
fn target(w: Option<f64>, pointer: &str, errors: &mut Errors) -> Option<Option<f64>> {
    match w {
        None => Some(None),
        Some(w) => errors
            .at(pointer, gait::target("target_speed", w))
            .map(Some),
    }
}

/// A validated `POST /gait`.
pub struct GaitInput {
    /// The gait named.
    pub spec: GaitSpec,
    /// SI values with units; the slope's keys when it was given.
    pub extras: Extras,
}

impl TryFrom<GaitRequest> for GaitInput {
    type Error = ApiError;
    fn try_from(req: GaitRequest) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let units = units(req.units.as_ref(), &mut errors);
        let spec = gait_spec(&req.gait(), &units.unwrap_or_default(), "", &mut errors);
        Ok(GaitInput {
            spec: errors.finish(spec)?,
            extras: Extras {
                units,
                terrain: req.slope.is_some(),
            },
        })
    }
}

/// The measured speed(s) of a `POST /control`.
pub enum Measured {
    /// `measured_speed`.
    One(f64),
    /// `measured_speeds`: each checked on its own, a bad one a problem of its own entry.
    Many(Vec<f64>),
}

/// A validated `POST /control`.
pub struct ControlInput {
    /// The nominal gait, limits and units.
    pub controller: Controller,
    /// What was measured.
    pub measured: Measured,
    /// The target: the request's, or the nominal w₀.
    pub target: f64,
    /// The ground of the step asked about.
    pub ground: Ground,
    /// The controller.
    pub strategy: Strategy,
    /// What the optimal controller minimises.
    pub objective: Objective,
}

impl TryFrom<(ControlRequest, &Config)> for ControlInput {
    type Error = ApiError;
    fn try_from((req, config): (ControlRequest, &Config)) -> Result<Self, ApiError> {
        let max_batch = config.max_batch;
        let common = (&req.nominal, req.limits.as_ref(), req.units.as_ref());
        let (mut controller, (measured, target, ground)) = controller(common, |errors, units| {
            let ground = step_ground((req.step_height, req.step_height_m), units, errors);
            let target = target(req.target_speed, "/target_speed", errors);
            let measured = match (req.measured_speed, &req.measured_speeds) {
                (Some(w), None) => speed(w, "/measured_speed", errors).map(Measured::One),
                (None, Some(ws)) if ws.is_empty() => {
                    errors.push("/measured_speeds", "must hold at least one speed");
                    None
                }
                (None, Some(ws)) if ws.len() > max_batch => {
                    errors.push(
                        "/measured_speeds",
                        format!("holds {} speeds; at most {max_batch} are allowed", ws.len()),
                    );
                    None
                }
                // Bad entries of a batch become problems of their own, not a rejection.
                (None, Some(ws)) => Some(Measured::Many(ws.clone())),
                (Some(_), Some(_)) => {
                    errors.push(
                        "/measured_speeds",
                        "give measured_speed or measured_speeds, not both",
                    );
                    None
                }
                (None, None) => {
                    errors.push(
                        "/measured_speed",
                        "required (or measured_speeds for a batch)",
                    );
                    None
                }
            };
            Some((measured?, target?, ground?))
        })?;
        let ground = step_or_slope(
            ground,
            &mut controller,
            req.step_height_m.or(req.step_height),
        );
        Ok(ControlInput {
            target: target.unwrap_or(controller.nominal.midstance_speed),
            controller,
            measured,
            ground,
            strategy: req.strategy,
            objective: req.objective,
        })
    }
}

/// A validated `POST /reachability`.
pub struct ReachInput {
    /// wᵢ.
    pub from: f64,
    /// wᵢ₊₁.
    pub to: f64,
    /// The ground of the step.
    pub ground: Ground,
    /// The limits.
    pub limits: Limits,
    /// SI values with units; the terrain's keys with a step height.
    pub extras: Extras,
}

impl TryFrom<ReachabilityRequest> for ReachInput {
    type Error = ApiError;
    fn try_from(req: ReachabilityRequest) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let units = units(req.units.as_ref(), &mut errors);
        let limits = limits(req.limits.as_ref(), &mut errors);
        let from = speed(req.from_speed, "/from_speed", &mut errors);
        let to = errors.at("/to_speed", gait::target("to_speed", req.to_speed));
        let asked = (req.step_height, req.step_height_m);
        let ground = step_ground(asked, units.as_ref(), &mut errors);
        let ((from, to), ground) = errors.finish(from.zip(to).zip(ground))?;
        Ok(ReachInput {
            from,
            to,
            ground,
            limits,
            extras: Extras {
                units,
                terrain: asked.0.or(asked.1).is_some(),
            },
        })
    }
}

/// A validated `POST /capture`.
pub struct CaptureInput {
    /// wᵢ.
    pub speed: f64,
    /// The ground of the capture step.
    pub ground: Ground,
    /// The limits.
    pub limits: Limits,
    /// SI values with units; the terrain's keys with a step height.
    pub extras: Extras,
}

impl TryFrom<CaptureRequest> for CaptureInput {
    type Error = ApiError;
    fn try_from(req: CaptureRequest) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let units = units(req.units.as_ref(), &mut errors);
        let limits = limits(req.limits.as_ref(), &mut errors);
        let speed = speed(req.speed, "/speed", &mut errors);
        let asked = (req.step_height, req.step_height_m);
        let ground = step_ground(asked, units.as_ref(), &mut errors);
        let (speed, ground) = errors.finish(speed.zip(ground))?;
        Ok(CaptureInput {
            speed,
            ground,
            limits,
            extras: Extras {
                units,
                terrain: asked.0.or(asked.1).is_some(),
            },
        })
    }
}

/// A validated `POST /control/plan`.
pub struct PlanInput {
    /// The nominal gait, limits and units.
    pub controller: Controller,
    /// wᵢ.
    pub start: f64,
    /// The target: the request's, or the nominal w₀.
    pub target: f64,
    /// The ground of each coming step (level past the list).
    pub terrain: Vec<Ground>,
    /// Which plan.
    pub kind: PlanKind,
}

/// The two kinds of plan `/control/plan` makes.
pub enum PlanKind {
    /// The fewest steps, at most `max_steps`, each chosen by the optimal controller.
    Fewest {
        /// The most steps.
        max_steps: usize,
        /// How each step is chosen.
        objective: Objective,
    },
    /// Exactly N steps of least energy (boxed: the spec holds the terrain and limits).
    Horizon {
        /// The validated plan request.
        spec: Box<HorizonSpec>,
        /// Whether to plan as a reacting walker too.
        reactive: bool,
        /// The arrival time and distance asked for.
        asked: (Option<f64>, Option<f64>),
    },
}

impl TryFrom<PlanRequest> for PlanInput {
    type Error = ApiError;
    fn try_from(req: PlanRequest) -> Result<Self, ApiError> {
        let common = (&req.nominal, req.limits.as_ref(), req.units.as_ref());
        let most = req.horizon.map_or(MAX_PLAN_STEPS, |n| n as usize);
        let (mut controller, (start, target, terrain, ((arrival_time, distance), chosen))) =
            controller(common, |errors, units| {
                let start = speed(req.measured_speed, "/measured_speed", errors);
                let asked = time_and_distance(
                    (req.arrival_time, req.arrival_time_s),
                    (req.distance, req.distance_m),
                    units,
                    errors,
                );
                let lists = (req.terrain.as_ref(), req.terrain_m.as_ref());
                let terrain = heights(lists, units, most, errors).and_then(|(hs, name)| {
                    let grounds: Vec<Option<Ground>> = hs
                        .iter()
                        .enumerate()
                        .map(|(i, &h)| errors.at(&format!("/{name}/{i}"), Ground::step(h)))
                        .collect();
                    grounds.into_iter().collect::<Option<Vec<Ground>>>()
                });
                let target = target(req.target_speed, "/target_speed", errors);
                let chosen = plan_words(&req, errors);
                Some((start?, target?, terrain?, (asked?, chosen?)))
            })?;
        controller.extras.terrain |= req.terrain.is_some() || req.terrain_m.is_some();
        let target = target.unwrap_or(controller.nominal.midstance_speed);
        let kind = match req.horizon {
            None => PlanKind::Fewest {
                max_steps: req.max_steps.map_or(DEFAULT_MAX_STEPS, |n| n as usize),
                objective: chosen.0,
            },
            Some(n) => {
                let mut input = HorizonInput::new(start, n as usize, target);
                input.terrain.clone_from(&terrain);
                input.arrival_time = arrival_time;
                input.distance = distance;
                input.limits = controller.limits;
                input.objective = chosen.1;
                let si = (req.arrival_time_s.is_some(), req.distance_m.is_some());
                let spec = HorizonSpec::new(input).map_err(planner_error_in(si))?;
                PlanKind::Horizon {
                    spec: Box::new(spec),
                    reactive: req.compare == Some(Compare::Reactive),
                    asked: (arrival_time, distance),
                }
            }
        };
        Ok(PlanInput {
            target,
            controller,
            start,
            terrain,
            kind,
        })
    }
}

/// A planner's refusal of its request ([`HorizonSpec::new`], [`Receding::check`]) at the field
/// it names: the half-angle bounds under `/limits`, the rest at the body's root.
fn planner_error(e: GaitError) -> ApiError {
    match e {
        GaitError::InvalidInput { quantity, detail } => {
            let at = match quantity {
                "min_half_angle" | "max_half_angle" => "/limits/",
                _ => "/",
            };
            ApiError::Invalid(vec![FieldError::new(format!("{at}{quantity}"), detail)])
        }
        other => ApiError::Solver(other, String::new()),
    }
}

/// The words of a plan request that belong to one kind of plan only: `max_steps` and
/// `nearest_nominal` to the fewest steps; `arrival_time`, `distance`, `energy_time`,
/// `time_cost` and `compare` to a `horizon`; `time_cost` to `energy_time`, which needs it.
/// The objectives read ([`objectives`]).
fn plan_words(req: &PlanRequest, errors: &mut Errors) -> Option<(Objective, HorizonObjective)> {
    let horizon = req.horizon.is_some();
    if let Some(n) = req.horizon
        && !(1..=MAX_HORIZON).contains(&(n as usize))
    {
        errors.push(
            "/horizon",
            format!("must be an integer in [1, {MAX_HORIZON}]"),
        );
    }
    if let Some(n) = req.max_steps {
        if horizon {
            errors.push("/max_steps", "give horizon or max_steps, not both");
        } else if !(1..=MAX_PLAN_STEPS).contains(&(n as usize)) {
            errors.push(
                "/max_steps",
                format!("must be an integer in [1, {MAX_PLAN_STEPS}]"),
            );
        }
    }
    if !horizon {
        let needs = [
            ("/arrival_time", req.arrival_time.is_some()),
            ("/distance", req.distance.is_some()),
            ("/arrival_time_s", req.arrival_time_s.is_some()),
            ("/distance_m", req.distance_m.is_some()),
            ("/compare", req.compare.is_some()),
        ];
        for (pointer, given) in needs {
            if given {
                errors.push(pointer, "needs horizon (a plan of exactly N steps)");
            }
        }
    }
    objectives(req.objective, req.time_cost, (horizon, "horizon"), errors)
}

/// The one `objective` word (with `time_cost`) of both kinds of planner, read once: the
/// one-step controller's objective and the N-step plan's. `planning` says whether N-step plans
/// were asked for, and by which word (`horizon`, `strategy plan`): `energy_time` needs them and
/// a `time_cost`; `nearest_nominal` is for one step; `time_cost` only with `energy_time`.
fn objectives(
    objective: Option<PlanObjective>,
    time_cost: Option<f64>,
    (planning, by): (bool, &str),
    errors: &mut Errors,
) -> Option<(Objective, HorizonObjective)> {
    let horizon = match (objective, time_cost, planning) {
        (Some(PlanObjective::EnergyTime), _, false) => {
            errors.push("/objective", format!("energy_time needs {by}"));
            None
        }
        (Some(PlanObjective::EnergyTime), None, true) => {
            errors.push("/time_cost", "energy_time needs a time_cost");
            None
        }
        (Some(PlanObjective::NearestNominal), _, true) => {
            errors.push(
                "/objective",
                format!("with {by}, least_work or energy_time (nearest_nominal chooses one step)"),
            );
            None
        }
        (Some(PlanObjective::EnergyTime), Some(time_cost), true) => {
            Some(HorizonObjective::EnergyTime { time_cost })
        }
        (Some(PlanObjective::LeastWork | PlanObjective::NearestNominal) | None, Some(_), _) => {
            errors.push("/time_cost", "only with objective energy_time");
            None
        }
        (Some(PlanObjective::LeastWork | PlanObjective::NearestNominal) | None, None, _) => {
            Some(HorizonObjective::LeastWork)
        }
    };
    let controller = match objective {
        Some(PlanObjective::LeastWork) => Objective::LeastWork,
        Some(PlanObjective::NearestNominal | PlanObjective::EnergyTime) | None => {
            Objective::NearestNominal
        }
    };
    Some((controller, horizon?))
}

/// A validated `POST /control/table`.
pub struct TableInput {
    /// The nominal gait, limits and units.
    pub controller: Controller,
    /// The measured speeds of the rows.
    pub grid: Vec<f64>,
    /// The target of every row: the request's, or the nominal w₀.
    pub target: f64,
    /// The ground of every row's step.
    pub ground: Ground,
    /// The controller.
    pub strategy: Strategy,
    /// What the optimal controller minimises.
    pub objective: Objective,
}

impl TryFrom<(TableRequest, &Config)> for TableInput {
    type Error = ApiError;
    fn try_from((req, config): (TableRequest, &Config)) -> Result<Self, ApiError> {
        let max_rows = config.max_table_rows;
        let common = (&req.nominal, req.limits.as_ref(), req.units.as_ref());
        let (mut controller, (grid, target, ground)) = controller(common, |errors, units| {
            let ground = step_ground((req.step_height, req.step_height_m), units, errors);
            let target = target(req.target_speed, "/target_speed", errors);
            let count = req.count as usize;
            // The grid only within the bound: a count of 4e9 must not be allocated to be refused.
            let grid = if count > max_rows {
                errors.push("/count", format!("at most {max_rows} rows"));
                None
            } else {
                errors.solver("", speed_grid(req.from_speed, req.to_speed, count))
            };
            Some((grid?, target?, ground?))
        })?;
        let ground = step_or_slope(
            ground,
            &mut controller,
            req.step_height_m.or(req.step_height),
        );
        Ok(TableInput {
            target: target.unwrap_or(controller.nominal.midstance_speed),
            controller,
            grid,
            ground,
            strategy: req.strategy,
            objective: req.objective,
        })
    }
}

/// A validated `POST /simulate`.
pub struct SimulateInput {
    /// The walk.
    pub simulation: Simulation,
    /// The hip path's sampling interval, when asked for.
    pub dt: Option<f64>,
    /// The most hip-path samples.
    pub max_samples: usize,
    /// SI values with units; the terrain's keys with a terrain.
    pub extras: Extras,
}

impl TryFrom<(SimulateRequest, &Config)> for SimulateInput {
    type Error = ApiError;
    fn try_from((req, config): (SimulateRequest, &Config)) -> Result<Self, ApiError> {
        let max = config.max_simulation_steps;
        let common = (&req.nominal, req.limits.as_ref(), req.units.as_ref());
        let (mut controller, (start, schedule, dt, asked)) =
            controller(common, |errors, units| {
                let start = speed(req.initial_speed, "/initial_speed", errors);
                let asked = time_and_distance(
                    (req.arrival_time, req.arrival_time_s),
                    (req.distance, req.distance_m),
                    units,
                    errors,
                );
                let step_count = req.step_count as usize;
                if step_count > max {
                    errors.push("/step_count", format!("at most {max} steps"));
                }
                let entries = |list: &str, len: usize, errors: &mut Errors| {
                    if len > max {
                        errors.push(list, format!("at most {max} entries"));
                    }
                };
                let pushes: Vec<(usize, f64)> = req
                    .disturbances
                    .iter()
                    .flatten()
                    .map(|d| (d.step as usize, d.delta_speed))
                    .collect();
                let targets: Vec<(usize, f64)> = req
                    .target_changes
                    .iter()
                    .flatten()
                    .map(|t| (t.step as usize, t.target_speed))
                    .collect();
                entries("/disturbances", pushes.len(), errors);
                entries("/target_changes", targets.len(), errors);
                let lists = (req.terrain.as_ref(), req.terrain_m.as_ref());
                let (terrain, name) = heights(lists, units, step_count, errors)?;
                let schedule = Schedule::new(step_count, &pushes, &targets, &terrain)
                    .map_err(|list| {
                        for e in list {
                            let list = if e.list == "terrain" { name } else { e.list };
                            let field = if e.field.is_empty() {
                                String::new()
                            } else {
                                format!("/{}", e.field)
                            };
                            errors.push(format!("/{list}/{}{field}", e.index), e.detail);
                        }
                    })
                    .ok();
                let dt = match req.trajectory {
                    Some(t) => Some(Some(
                        errors.at("/trajectory/dt", gait::positive("dt", t.dt))?,
                    )),
                    None => Some(None),
                };
                Some((start?, schedule?, dt?, asked?))
            })?;
        controller.extras.terrain |= req.terrain.is_some() || req.terrain_m.is_some();
        let (strategy, objective) = walk_strategy(&req, asked)?;
        let simulation = Simulation {
            nominal: controller.nominal,
            initial_speed: start,
            strategy,
            objective,
            limits: controller.limits,
            schedule,
            recovery: req.recovery,
        };
        if let Stepper::Plan(r) = &simulation.strategy {
            let si = (req.arrival_time_s.is_some(), req.distance_m.is_some());
            r.check(&simulation).map_err(planner_error_in(si))?;
        }
        Ok(SimulateInput {
            simulation,
            dt,
            max_samples: config.max_trajectory_samples,
            extras: controller.extras,
        })
    }
}

/// How a simulated walker steps, and its controller's objective: the words of
/// `strategy: plan` (`horizon`, `arrival_time`, `distance`, `energy_time`, `time_cost`) only
/// with it, `recovery` and `nearest_nominal` only without it.
fn walk_strategy(
    req: &SimulateRequest,
    (arrival_time, distance): (Option<f64>, Option<f64>),
) -> Result<(Stepper, Objective), ApiError> {
    let mut errors = Errors::default();
    let planning = req.strategy == WalkStrategy::Plan;
    if planning {
        if req.horizon.is_none() {
            errors.push(
                "/horizon",
                "strategy plan needs a horizon (the steps each plan looks ahead)",
            );
        }
        if req.recovery != Recovery::None {
            errors.push("/recovery", "not with strategy plan: every step is planned");
        }
    } else {
        let words = [
            ("/horizon", req.horizon.is_some()),
            ("/arrival_time", req.arrival_time.is_some()),
            ("/distance", req.distance.is_some()),
            ("/arrival_time_s", req.arrival_time_s.is_some()),
            ("/distance_m", req.distance_m.is_some()),
        ];
        for (pointer, given) in words {
            if given {
                errors.push(pointer, "only with strategy plan");
            }
        }
    }
    let chosen = objectives(
        req.objective,
        req.time_cost,
        (planning, "strategy plan"),
        &mut errors,
    );
    let (controller_objective, objective) = errors.finish(chosen)?;
    let stepper = match req.strategy {
        WalkStrategy::Control(s) => Stepper::Control(s),
        WalkStrategy::Plan => Stepper::Plan(Receding {
            horizon: req.horizon.map_or(0, |n| n as usize),
            arrival_time,
            distance,
            objective,
        }),
    };
    Ok((stepper, controller_objective))
}

/// The nominal gait of a figure's query (named as a `gait` object, or the paper's §5.1 gait),
/// with its units (the paper's ℓ = 1 m and g = 10 m/s² by default).
fn figure_nominal(
    gait: GaitIn,
    (leg_length_m, gravity_mps2): (Option<f64>, Option<f64>),
    errors: &mut Errors,
) -> Option<GaitSpec> {
    let units = Units::new(
        leg_length_m.unwrap_or(PAPER_LEG_LENGTH_M),
        gravity_mps2.unwrap_or(PAPER_GRAVITY_MPS2),
        1.0,
    );
    let units = errors.solver("", units)?;
    // No quantity named: the paper's gait (on the slope asked for, if any).
    let gait = if gait.quantities().is_empty() && gait.human_speed_mps.is_none() {
        GaitIn {
            human_speed_mps: Some(figures::PAPER_HUMAN_SPEED_MPS),
            ..gait
        }
    } else {
        gait
    };
    gait_spec(&gait, &units, "", errors)
}

/// A validated query of Figs 4, 3 and 6.
pub struct CurveInput {
    /// The nominal gait, solved (on its slope, when `slope` was given).
    pub nominal: SteadyGait,
    /// The speed axis.
    pub speeds: SpeedRange,
    /// Samples along it.
    pub resolution: usize,
    /// The step ahead of every step (Fig 3), when `step_height` was given.
    pub step: Option<Ground>,
}

impl CurveInput {
    /// 422 unless the query is on level ground: the figures that have no terrain.
    ///
    /// # Errors
    /// [`ApiError::Invalid`] at `/slope` or `/step_height`.
    pub fn level(self, figure: &str) -> Result<Self, ApiError> {
        let at = if self.nominal.slope != 0.0 {
            "/slope"
        } else if self.step.is_some() {
            "/step_height"
        } else {
            return Ok(self);
        };
        Err(ApiError::Invalid(vec![FieldError::new(
            at,
            format!("the {figure} figure is drawn on level ground"),
        )]))
    }
}

impl TryFrom<CurveQuery> for CurveInput {
    type Error = ApiError;
    fn try_from(q: CurveQuery) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let nominal = figure_nominal(q.gait(), (q.leg_length_m, q.gravity_mps2), &mut errors);
        let range = SpeedRange::new(
            q.min_speed.unwrap_or(0.0),
            q.max_speed.unwrap_or(1.0),
            ("min_speed", "max_speed"),
        );
        let speeds = errors.solver("", range);
        let n = q.resolution.unwrap_or(DEFAULT_RESOLUTION);
        let resolution = errors.solver("", figures::resolution(n, MAX_CURVE_RESOLUTION));
        let step = match q.step_height {
            None => Some(None),
            Some(_) if q.slope.is_some() => {
                errors.push("/step_height", "give a slope or a step height, not both");
                None
            }
            Some(h) => errors.at("/step_height", Ground::step(h)).map(Some),
        };
        let (nominal, ((speeds, resolution), step)) =
            errors.finish(nominal.zip(speeds.zip(resolution).zip(step)))?;
        Ok(CurveInput {
            nominal: nominal.solve()?,
            speeds,
            resolution,
            step,
        })
    }
}

/// A validated query of Fig 5.
pub struct BasinInput {
    /// The nominal gait, solved.
    pub nominal: SteadyGait,
    /// The wᵢ axis.
    pub from: SpeedRange,
    /// The wᵢ₊₁ axis.
    pub to: SpeedRange,
    /// Samples along the right edge (and per grid axis).
    pub resolution: usize,
    /// Whether to compute the grid.
    pub grid: bool,
}

impl TryFrom<BasinQuery> for BasinInput {
    type Error = ApiError;
    fn try_from(q: BasinQuery) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let nominal = figure_nominal(q.gait(), (q.leg_length_m, q.gravity_mps2), &mut errors);
        let axis = |min: Option<f64>, max: Option<f64>, names, errors: &mut Errors| {
            errors.solver(
                "",
                SpeedRange::new(min.unwrap_or(0.0), max.unwrap_or(1.0), names),
            )
        };
        let from = axis(
            q.min_from_speed,
            q.max_from_speed,
            ("min_from_speed", "max_from_speed"),
            &mut errors,
        );
        let to = axis(
            q.min_to_speed,
            q.max_to_speed,
            ("min_to_speed", "max_to_speed"),
            &mut errors,
        );
        let grid = q.grid.unwrap_or(false);
        let max = if grid {
            MAX_GRID_RESOLUTION
        } else {
            MAX_CURVE_RESOLUTION
        };
        let n = q.resolution.unwrap_or(DEFAULT_RESOLUTION);
        let resolution = errors.solver("", figures::resolution(n, max));
        if q.slope.is_some() {
            errors.push("/slope", "the basin figure is drawn on level ground");
        }
        let (nominal, ((from, to), resolution)) =
            errors.finish(nominal.zip(from.zip(to).zip(resolution)))?;
        Ok(BasinInput {
            nominal: nominal.solve()?,
            from,
            to,
            resolution,
            grid,
        })
    }
}
