//! Rules between the fields of a request, written into the spec as JSON Schema where JSON
//! Schema can say them, so that the spec accepts what the code accepts (and a generator such as
//! schemathesis makes requests the service can answer). utoipa derives one schema per type,
//! field by field; this modifier adds the cross-field part to those components:
//!
//! - a gait (`GaitIn`, `GaitRequest`): exactly two of the seven quantities, at most one of
//!   them an angle or length (`half_angle`, `interleg_angle`, `step_length`), or
//!   `human_speed_mps` alone. A key given as `null` counts as absent, as in the code.
//! - `ControlRequest`: exactly one of `measured_speed` and `measured_speeds`.
//!
//! What JSON Schema cannot say (`min_half_angle` ≤ `max_half_angle`, the physics) stays a 422.

use utoipa::Modify;
use utoipa::openapi::schema::{AllOf, ObjectBuilder, OneOf, Schema, Type};
use utoipa::openapi::{OpenApi, RefOr};

/// The seven quantities of a gait; the first three are one quantity in three forms.
const QUANTITIES: [&str; 7] = [
    "half_angle",
    "interleg_angle",
    "step_length",
    "midstance_speed",
    "push_off",
    "speed",
    "step_time",
];
const HUMAN: &str = "human_speed_mps";

/// Adds the cross-field rules to the spec's components.
pub struct CrossFieldRules;

impl Modify for CrossFieldRules {
    fn modify(&self, openapi: &mut OpenApi) {
        let Some(components) = openapi.components.as_mut() else {
            return;
        };
        for name in ["GaitIn", "GaitRequest"] {
            constrain(&mut components.schemas, name, gait_forms());
        }
        let measured = OneOf::builder()
            .item(given(&["measured_speed"], &[], Type::Number))
            .item(given(&["measured_speeds"], &[], Type::Array))
            .build();
        constrain(&mut components.schemas, "ControlRequest", measured);
    }
}

/// Replaces component `name` by `allOf: [itself, rule]`.
fn constrain(
    schemas: &mut std::collections::BTreeMap<String, RefOr<Schema>>,
    name: &str,
    rule: OneOf,
) {
    if let Some(schema) = schemas.remove(name) {
        let both = AllOf::builder()
            .item(schema)
            .item(Schema::OneOf(rule))
            .build();
        schemas.insert(name.to_owned(), Schema::AllOf(both).into());
    }
}

/// The ways to name a gait: `human_speed_mps` alone, or each allowed pair of quantities.
fn gait_forms() -> OneOf {
    let mut forms = OneOf::builder().item(given(&[HUMAN], &QUANTITIES, Type::Number));
    for (i, a) in QUANTITIES.iter().enumerate() {
        for (j, b) in QUANTITIES.iter().enumerate().skip(i + 1) {
            if i < 3 && j < 3 {
                continue; // two forms of the same angle
            }
            forms = forms.item(given(&[a, b], &[HUMAN], Type::Number));
        }
    }
    forms.build()
}

/// An object with `present` given (non-null, of type `ty`) and `absent` missing or null.
fn given(present: &[&str], absent: &[&str], ty: Type) -> Schema {
    let mut object = ObjectBuilder::new();
    for key in present {
        object = object
            .property(*key, ObjectBuilder::new().schema_type(ty.clone()))
            .required(*key);
    }
    for key in absent {
        object = object.property(*key, ObjectBuilder::new().schema_type(Type::Null));
    }
    Schema::Object(object.build())
}
