//! The OpenAPI document, generated from the handlers and types with utoipa.

use utoipa::openapi::OpenApi as Document;
use utoipa::{OpenApi, ToResponse};

use super::error::Problem;

mod rules;
use rules::CrossFieldRules;

/// The committed `openapi.yaml`, served as `GET /openapi.yaml`; a test keeps it equal to
/// [`openapi`]'s output.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

/// Malformed JSON (bad syntax, trailing data): the `errors` list points at where it broke.
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct BadRequest(pub Problem);

/// The client did not send the whole body within the request time limit; the server closes
/// the connection (`Connection: close`).
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct RequestTimeout(pub Problem);

/// The body is larger than the configured limit.
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct PayloadTooLarge(pub Problem);

/// The body is not JSON (send `Content-Type: application/json`).
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct UnsupportedMediaType(pub Problem);

/// Invalid input (`errors` lists each offending value by JSON pointer), or a valid request
/// with no physical answer (`reason`, with the margins of the step tried).
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct Unprocessable(pub Problem);

/// The `Accept` header asks for a media type this resource does not offer.
#[derive(ToResponse)]
#[response(content_type = "application/problem+json")]
pub struct NotAcceptable(pub Problem);

/// Too many heavy requests in flight, or the request timed out: retry after `Retry-After` s.
#[derive(ToResponse)]
#[response(
    content_type = "application/problem+json",
    headers(("Retry-After" = u64, description = "Seconds to wait before retrying"))
)]
pub struct Overloaded(pub Problem);

#[derive(OpenApi)]
#[openapi(
    info(
        title = "compass-gait",
        description = "Gait computations of a point-mass compass-gait walker controlled by ankle push-off and foot placement (Bhounsule): steady gaits, one-step control, reachability, capture point. Every number is non-dimensional (length / ℓ, time / √(ℓ/g), speed / √(gℓ), impulse / (M√(gℓ)), energy / (Mgℓ), force / (Mg)) unless its key ends in a unit; angles are in radians. Errors are RFC 9457 problem details.",
        license(name = "MIT OR Apache-2.0"),
    ),
    paths(
        super::gait::post_gait,
        super::control::post_control,
        super::walk::post_plan,
        super::walk::post_table,
        super::walk::post_simulate,
        super::gait::post_reachability,
        super::gait::post_capture,
        super::health::healthz,
        super::health::readyz,
        super::health::metrics,
        super::health::openapi_yaml,
        super::figures::get_feasible_region,
        super::figures::get_feasible_region_svg,
        super::figures::get_controllers,
        super::figures::get_controllers_svg,
        super::figures::get_basin,
        super::figures::get_basin_svg,
        super::figures::get_capture,
        super::figures::get_capture_svg,
        super::page::index,
    ),
    modifiers(&CrossFieldRules),
    components(responses(BadRequest, RequestTimeout, PayloadTooLarge, UnsupportedMediaType, Unprocessable, NotAcceptable, Overloaded)),
    tags(
        (name = "gaits", description = "Steady (periodic) gaits"),
        (name = "control", description = "One-step control, reachability and capture"),
        (name = "figures", description = "The paper's Figs 3-6 as data (JSON, CSV) and as SVG, for its parameters or others"),
        (name = "operations", description = "Health, readiness, metrics, this document and the home page"),
    )
)]
struct ApiDoc;

/// The OpenAPI document.
#[must_use]
pub fn openapi() -> Document {
    ApiDoc::openapi()
}

/// The OpenAPI document as YAML, as committed in `openapi.yaml`.
#[must_use]
pub fn openapi_yaml() -> String {
    openapi().to_yaml().unwrap_or_default()
}
