//! `POST /gait`, `POST /reachability`, `POST /capture`.

use axum::Json;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::error::{ApiError, ReasonCode};
use super::json::ApiJson;
use super::model::{self, CaptureOut, Errors, GaitOut, GaitRequest, LimitsIn, StepOut, UnitsIn};
use super::negotiate::JsonOnly;
use crate::gait::{self, GaitSpec, Limits, Strategy, Units};

/// A validated `POST /gait` request.
struct GaitInput {
    spec: GaitSpec,
    units: Option<Units>,
}

impl TryFrom<GaitRequest> for GaitInput {
    type Error = ApiError;
    fn try_from(req: GaitRequest) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let (units, given) = model::units(req.units.as_ref(), &mut errors);
        let spec = model::gait_spec(&req.gait(), &units, "", &mut errors);
        errors.finish(|| ())?;
        let spec = spec.ok_or(ApiError::Internal)?;
        Ok(GaitInput {
            spec,
            units: given.then_some(units),
        })
    }
}

/// The steady gait fixed by two quantities.
#[utoipa::path(
    post,
    path = "/gait",
    tag = "gaits",
    request_body(content = GaitRequest, examples(
        ("step length and speed" = (value = json!({"step_length": 0.73, "speed": 0.41}))),
        ("human walking, §5.1" = (value = json!({"human_speed_mps": 1.3, "units": {"gravity_mps2": 10}}))),
        ("half-angle and mid-stance speed" = (value = json!({"half_angle": 0.3754, "midstance_speed": 0.3702}))),
    )),
    responses(
        (status = 200, description = "The gait", body = GaitOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
    )
)]
pub async fn post_gait(
    _accept: JsonOnly,
    ApiJson(req): ApiJson<GaitRequest>,
) -> Result<Json<GaitOut>, ApiError> {
    let input = GaitInput::try_from(req)?;
    let gait = input.spec.solve()?;
    Ok(Json(GaitOut::new(&gait, input.units.as_ref())))
}

/// `POST /reachability` body.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ReachabilityRequest {
    /// wᵢ, the mid-stance speed now.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.3)]
    pub from_speed: f64,
    /// wᵢ₊₁, the mid-stance speed wanted at the next step (at least 1e-6).
    #[schema(minimum = 1e-6, maximum = 1e6, example = 0.5)]
    pub to_speed: f64,
    /// Actuator and safety limits.
    pub limits: Option<LimitsIn>,
    /// Units for the `si` objects of the answer, its intervals and its recommended step.
    pub units: Option<UnitsIn>,
}

/// An interval of half-angles that reach the target, with the push-off range over it.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct IntervalOut {
    /// Smallest θ, rad (at least 1e-12, the shortest step the model allows).
    pub min_half_angle: f64,
    /// Largest θ, rad.
    pub max_half_angle: f64,
    /// Least push-off over the interval.
    pub min_push_off: f64,
    /// Largest push-off over the interval (at most 1e6, the model's range: P grows without
    /// bound as θ → 0 when speeding up).
    pub max_push_off: f64,
    /// The push-off range in N·s, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<IntervalSi>,
}

/// An interval's push-off range in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct IntervalSi {
    /// Least push-off, N·s.
    pub min_push_off_ns: f64,
    /// Largest push-off, N·s.
    pub max_push_off_ns: f64,
}

/// The two speeds of a reachability question in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct ReachabilitySi {
    /// Hip speed at mid-stance now, m/s.
    pub from_speed_mps: f64,
    /// Hip speed wanted at the next mid-stance, m/s.
    pub to_speed_mps: f64,
}

/// Whether one step takes the walker from one mid-stance speed to another.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct ReachabilityOut {
    /// wᵢ.
    pub from_speed: f64,
    /// wᵢ₊₁.
    pub to_speed: f64,
    /// Whether some step (θ, P) within the limits works.
    pub reachable: bool,
    /// The half-angles that work (at most two intervals), each with its push-off range.
    pub half_angle_intervals: Vec<IntervalOut>,
    /// The recommended step: the least push-off work; null when unreachable.
    pub choice: Option<StepOut>,
    /// Why not, when unreachable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<ReasonCode>,
    /// Why not, in words, when unreachable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// SI values, when `units` were given (the intervals and the choice carry their own).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<ReachabilitySi>,
}

/// Validated reachability or capture inputs.
struct SpeedInput {
    speeds: Vec<f64>,
    limits: Limits,
    units: Option<Units>,
}

/// A speed's check: [`model::speed`] for one to start from, [`model::target_speed`] for one to
/// reach (it must be resolvable by the step map).
type SpeedCheck = fn(f64, &str, &mut Errors) -> Option<f64>;

fn speed_input(
    speeds: &[(&str, f64, SpeedCheck)],
    limits: Option<&LimitsIn>,
    units: Option<&UnitsIn>,
) -> Result<SpeedInput, ApiError> {
    let mut errors = Errors::default();
    let (u, given) = model::units(units, &mut errors);
    let limits = model::limits(limits, &mut errors);
    let speeds: Vec<f64> = speeds
        .iter()
        .filter_map(|&(name, x, check)| check(x, &format!("/{name}"), &mut errors))
        .collect();
    errors.finish(|| SpeedInput {
        speeds,
        limits,
        units: given.then_some(u),
    })
}

/// Whether one step takes wᵢ to wᵢ₊₁ (the one-step basin of Fig 5), which half-angles do it,
/// and a recommended step.
#[utoipa::path(
    post,
    path = "/reachability",
    tag = "control",
    request_body(content = ReachabilityRequest, examples(
        ("speed up" = (value = json!({"from_speed": 0.3, "to_speed": 0.5}))),
        ("slow down within limits" = (value = json!({"from_speed": 0.7, "to_speed": 0.3, "limits": {"max_half_angle": 0.6}}))),
    )),
    responses(
        (status = 200, description = "Reachable or not, and how", body = ReachabilityOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
    )
)]
pub async fn post_reachability(
    _accept: JsonOnly,
    ApiJson(req): ApiJson<ReachabilityRequest>,
) -> Result<Json<ReachabilityOut>, ApiError> {
    let input = speed_input(
        &[
            ("from_speed", req.from_speed, model::speed),
            ("to_speed", req.to_speed, model::target_speed),
        ],
        req.limits.as_ref(),
        req.units.as_ref(),
    )?;
    let [wi, wt] = input.speeds[..] else {
        return Err(ApiError::Internal);
    };
    let r = gait::reachability(wi, wt, &input.limits)?;
    let units = input.units.as_ref();
    Ok(Json(ReachabilityOut {
        from_speed: wi,
        to_speed: wt,
        reachable: r.reachable(),
        half_angle_intervals: r
            .intervals
            .iter()
            .map(|i| IntervalOut {
                min_half_angle: i.min_half_angle,
                max_half_angle: i.max_half_angle,
                min_push_off: i.min_push_off,
                max_push_off: i.max_push_off,
                si: units.map(|u| IntervalSi {
                    min_push_off_ns: u.impulse_ns(i.min_push_off),
                    max_push_off_ns: u.impulse_ns(i.max_push_off),
                }),
            })
            .collect(),
        choice: r
            .choice
            .as_ref()
            .map(|s| StepOut::new(s, wt, Strategy::Optimal, units)),
        reason: r
            .unreachable
            .as_ref()
            .and_then(gait::GaitError::reason)
            .map(Into::into),
        detail: r.unreachable.as_ref().map(ToString::to_string),
        si: units.map(|u| ReachabilitySi {
            from_speed_mps: u.speed_mps(wi),
            to_speed_mps: u.speed_mps(wt),
        }),
    }))
}

/// `POST /capture` body.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CaptureRequest {
    /// wᵢ, the mid-stance speed to bring to rest.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.5)]
    pub speed: f64,
    /// Limits on the capture step (its push-off is 0).
    pub limits: Option<LimitsIn>,
    /// Units for the `si` object.
    pub units: Option<UnitsIn>,
}

/// The one-step capture point (Fig 6): where to step, without push-off, to stop upright.
#[utoipa::path(
    post,
    path = "/capture",
    tag = "control",
    request_body(content = CaptureRequest, examples(
        ("a push" = (value = json!({"speed": 0.5}))),
        ("in metres" = (value = json!({"speed": 0.5, "units": {"leg_length_m": 0.9}}))),
    )),
    responses(
        (status = 200, description = "The capture step", body = CaptureOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
    )
)]
pub async fn post_capture(
    _accept: JsonOnly,
    ApiJson(req): ApiJson<CaptureRequest>,
) -> Result<Json<CaptureOut>, ApiError> {
    let input = speed_input(
        &[("speed", req.speed, model::speed)],
        req.limits.as_ref(),
        req.units.as_ref(),
    )?;
    let [w] = input.speeds[..] else {
        return Err(ApiError::Internal);
    };
    let c = gait::capture(w, &input.limits)?;
    Ok(Json(CaptureOut::new(&c, input.units.as_ref())))
}
