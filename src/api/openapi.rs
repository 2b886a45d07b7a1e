//! The OpenAPI document: the operations from the handlers' `#[utoipa::path]`s and the
//! figures' [`Drawn`] impls, the schemas from the wire types, the error answers from
//! [`super::error::RESPONSES`]. The only module that depends on the routes.

use utoipa::openapi::path::{HttpMethod, OperationBuilder, ParameterBuilder, ParameterIn};
use utoipa::openapi::response::{ResponseBuilder, Responses};
use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, OneOf, Schema, SchemaType, Type};
use utoipa::openapi::{
    Components, ContentBuilder, Header, OpenApi as Document, Ref, RefOr, Required,
};
use utoipa::{Modify, OpenApi, PartialSchema, ToSchema};

use super::error::RESPONSES;
use super::figures::Drawn;
use crate::gait::figures::{Basin, CaptureCurve, Controllers, FeasibleRegion};
use crate::wire::Problem;

/// The committed `openapi.yaml`, served as `GET /openapi.yaml`; a test keeps it equal to
/// [`openapi`]'s output.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

#[derive(OpenApi)]
#[openapi(
    info(
        title = "compass-gait",
        description = "Gait computations of a point-mass compass-gait walker controlled by ankle push-off and foot placement (Bhounsule): steady gaits, one-step control, reachability, capture point, multi-step plans, simulations and the paper's figures. Every number is non-dimensional (length / ℓ, time / √(ℓ/g), speed / √(gℓ), impulse / (M√(gℓ)), energy / (Mgℓ), force / (Mg)) unless its key ends in a unit; angles are in radians. Errors are RFC 9457 problem details.",
        license(name = "MIT OR Apache-2.0", identifier = "MIT OR Apache-2.0"),
    ),
    servers((url = "/", description = "This server")),
    paths(
        super::gait::post_gait,
        super::control::post_control,
        super::plan::post_plan,
        super::table::post_table,
        super::simulate::post_simulate,
        super::reachability::post_reachability,
        super::capture::post_capture,
        super::ops::healthz,
        super::ops::readyz,
        super::ops::metrics,
        super::ops::openapi_yaml,
        super::page::index,
    ),
    components(schemas(Problem)),
    modifiers(&Everything),
    tags(
        (name = "gaits", description = "Steady (periodic) gaits"),
        (name = "control", description = "One-step control, reachability and capture; plans, tables and simulations over many steps"),
        (name = "figures", description = "The paper's Figs 3-6 as data (JSON, CSV) and as SVG, for its parameters or others"),
        (name = "operations", description = "Health, readiness, metrics, this document and the home page"),
    )
)]
struct ApiDoc;

/// What the derive cannot say: the error answers, the figures' operations, the rule between
/// `measured_speed` and `measured_speeds`, and no security.
struct Everything;

impl Modify for Everything {
    fn modify(&self, doc: &mut Document) {
        let components = doc.components.get_or_insert_with(Components::new);
        for (name, _, description) in RESPONSES {
            let mut response = ResponseBuilder::new().description(description).content(
                "application/problem+json",
                ContentBuilder::new()
                    .schema(Some(Ref::from_schema_name("Problem")))
                    .build(),
            );
            if name == "Overloaded" {
                let seconds = ObjectBuilder::new()
                    .schema_type(Type::Integer)
                    .minimum(Some(0));
                let mut header = Header::new(seconds);
                header.description = Some("Seconds to wait before retrying".to_owned());
                response = response.header("Retry-After", header);
            }
            components
                .responses
                .insert(name.to_owned(), response.build().into());
        }
        one_of_measured(components);
        figure::<FeasibleRegion>(doc);
        figure::<Controllers>(doc);
        figure::<Basin>(doc);
        figure::<CaptureCurve>(doc);
        // Nothing is secured: an empty list of requirements, not one empty requirement.
        doc.security = Some(Vec::new());
    }
}

/// `ControlRequest`: exactly one of `measured_speed` and `measured_speeds` (a key given as
/// null counts as absent, as in the code).
fn one_of_measured(components: &mut Components) {
    let number = || ObjectBuilder::new().schema_type(Type::Number);
    let one = ObjectBuilder::new()
        .property("measured_speed", number())
        .required("measured_speed");
    let many = ObjectBuilder::new()
        .property("measured_speeds", ArrayBuilder::new().items(number()))
        .required("measured_speeds");
    let rule = OneOf::builder().item(one).item(many).build();
    if let Some(schema) = components.schemas.remove("ControlRequest") {
        let both = utoipa::openapi::schema::AllOf::builder()
            .item(schema)
            .item(Schema::OneOf(rule))
            .build();
        components
            .schemas
            .insert("ControlRequest".to_owned(), Schema::AllOf(both).into());
    }
}

/// What every figure's query says of its nominal gait.
const NOMINAL: &str = "The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper's §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).";

/// The two operations of figure `F`, its query's parameters, and its schemas.
fn figure<F: Drawn>(doc: &mut Document) {
    let components = doc.components.get_or_insert_with(Components::new);
    let mut schemas = vec![(F::Out::name().into_owned(), F::Out::schema())];
    F::Out::schemas(&mut schemas);
    components.schemas.extend(schemas);
    // A query parameter is absent or a value: the query type's properties, without null.
    let parameters: Vec<_> = match F::Query::schema() {
        RefOr::T(Schema::Object(query)) => query
            .properties
            .into_iter()
            .map(|(name, schema)| {
                let (description, schema) = match schema {
                    RefOr::T(Schema::Object(mut o)) => {
                        if let SchemaType::Array(types) = &o.schema_type {
                            let types: Vec<Type> = types
                                .iter()
                                .filter(|t| **t != Type::Null)
                                .cloned()
                                .collect();
                            if let [one] = &types[..] {
                                o.schema_type = SchemaType::Type(one.clone());
                            }
                        }
                        (o.description.take(), RefOr::T(Schema::Object(o)))
                    }
                    other => (None, other),
                };
                ParameterBuilder::new()
                    .name(name)
                    .parameter_in(ParameterIn::Query)
                    .required(Required::False)
                    .description(description)
                    .schema(Some(schema))
                    .build()
            })
            .collect(),
        _ => Vec::new(),
    };
    let errors = |statuses: &[&str]| {
        let mut responses = Responses::new();
        for (name, status, _) in RESPONSES.iter().filter(|r| statuses.contains(&r.1)) {
            responses
                .responses
                .insert((*status).to_owned(), Ref::from_response_name(*name).into());
        }
        responses
    };
    let name = F::NAME.replace('-', "_");
    let string = || ObjectBuilder::new().schema_type(Type::String);
    let mut data_responses = errors(&["406", "414", "422", "431", "503"]);
    data_responses.responses.insert(
        "200".to_owned(),
        ResponseBuilder::new()
            .description(format!("The figure's data (CSV: {})", F::CSV))
            .content(
                "application/json",
                ContentBuilder::new()
                    .schema(Some(Ref::from_schema_name(F::Out::name())))
                    .build(),
            )
            .content(
                "text/csv; charset=utf-8",
                ContentBuilder::new().schema(Some(string())).build(),
            )
            .build()
            .into(),
    );
    let data = OperationBuilder::new()
        .tag("figures")
        .operation_id(Some(format!("get_{name}")))
        .summary(Some(F::DATA.split(": ").next().unwrap_or(F::DATA)))
        .description(Some(format!("{} {NOMINAL}", F::DATA)))
        .parameters(Some(parameters.clone()))
        .responses(data_responses);
    let mut svg_responses = errors(&["414", "422", "431", "503"]);
    svg_responses.responses.insert(
        "200".to_owned(),
        ResponseBuilder::new()
            .description("The figure as SVG")
            .content(
                "image/svg+xml",
                ContentBuilder::new().schema(Some(string())).build(),
            )
            .build()
            .into(),
    );
    let svg = OperationBuilder::new()
        .tag("figures")
        .operation_id(Some(format!("get_{name}_svg")))
        .summary(Some(F::DRAWING.split(": ").next().unwrap_or(F::DRAWING)))
        .description(Some(format!("{} {NOMINAL}", F::DRAWING)))
        .parameters(Some(parameters))
        .responses(svg_responses);
    let path = format!("/figures/{}", F::NAME);
    doc.paths
        .add_path_operation(&path, vec![HttpMethod::Get], data);
    doc.paths
        .add_path_operation(format!("{path}.svg"), vec![HttpMethod::Get], svg);
}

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
