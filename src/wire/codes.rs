//! The solver's enums on the wire: each is written as its own `code()` (`"negative_push_off"`,
//! `"step_length"`, ...) and read back from it, and its schema is the list of those codes. There
//! are no mirror enums: a variant added to the solver is on the wire, in the spec and in the
//! client at once.

use std::borrow::Cow;
use std::fmt;

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::openapi::RefOr;
use utoipa::openapi::schema::{ObjectBuilder, Schema, Type};
use utoipa::{PartialSchema, ToSchema};

use crate::gait::figures::BasinEdge;
use crate::gait::simulate::Recovery;
use crate::gait::{Margin, Objective, Reason, Strategy};
use crate::wire::simulate::WalkStrategy;

/// Reads one of `codes`.
struct CodeVisitor(&'static [&'static str]);

impl<'de> Visitor<'de> for CodeVisitor {
    type Value = usize;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "one of {}", self.0.join(", "))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<usize, E> {
        self.0
            .iter()
            .position(|c| *c == v)
            .ok_or_else(|| E::unknown_variant(v, self.0))
    }
}

macro_rules! by_code {
    ($($ty:ty, $name:literal: $doc:literal;)*) => {$(
        impl Serialize for $ty {
            /// # Errors
            /// For a value the wire has no code for (a recovery plan of another length than
            /// the API's): refused, not sent as another.
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                if !<$ty>::ALL.contains(self) {
                    return Err(serde::ser::Error::custom(format_args!(
                        "{self:?} has no code on the wire"
                    )));
                }
                serializer.serialize_str(self.code())
            }
        }

        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                const N: usize = <$ty>::ALL.len();
                const CODES: [&str; N] = {
                    let mut codes = [""; N];
                    let mut i = 0;
                    while i < N {
                        codes[i] = <$ty>::ALL[i].code();
                        i += 1;
                    }
                    codes
                };
                let i = deserializer.deserialize_str(CodeVisitor(&CODES))?;
                Ok(<$ty>::ALL[i])
            }
        }

        impl PartialSchema for $ty {
            fn schema() -> RefOr<Schema> {
                ObjectBuilder::new()
                    .schema_type(Type::String)
                    .enum_values(Some(<$ty>::ALL.iter().map(|v| v.code())))
                    .description(Some($doc))
                    .into()
            }
        }

        impl ToSchema for $ty {
            fn name() -> Cow<'static, str> {
                Cow::Borrowed($name)
            }
        }
    )*};
}

by_code! {
    Reason, "Reason": "Why a well-formed request has no physical answer.";
    Margin, "Margin": "A ground-force margin, as named in a `ground_force` object.";
    Strategy, "Strategy": "A one-step controller: `push_off` (θ = θ₀, P solved, §5.3.1), `step_length` (P = P₀, θ solved, §5.3.2), `switching` (push-off control below the target, step-length control at or above it, §5.3.3), `optimal` (both inputs free, chosen by `objective` within `limits`).";
    Objective, "Objective": "What the optimal controller minimises: `nearest_nominal`, the least change from the nominal step ((θ − θ₀)/θ₀)² + ((P − P₀)/P₀)²; `least_work`, the least push-off work P²/2 (favours short steps: bound them with `min_half_angle`).";
    Recovery, "Recovery": "What a simulated walker does when its controller has no one-step answer: `none`, the walk ends (`fell`); `plan`, it re-plans every step (the fewest steps, up to 10) and takes the plan's first step.";
    WalkStrategy, "WalkStrategy": "How a simulated walker chooses its steps: a one-step controller (the codes of `Strategy`), or `plan`, the first step of a new least-energy `horizon`-step plan at every step (receding horizon).";
    BasinEdge, "BasinEdge": "An edge of the one-step basin (§5.4): `bottom` (wᵢ₊₁ = 0, excluded), `right` (the passive step on the take-off bound of Eqn 3), `top` (wᵢ₊₁ = 1, Eqn 7), `left` (wᵢ = 0, excluded).";
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<T: Serialize + for<'de> Deserialize<'de> + PartialEq + fmt::Debug + Copy>(
        all: &[T],
        code: impl Fn(T) -> &'static str,
    ) {
        for &v in all {
            let json = serde_json::to_string(&v).unwrap();
            assert_eq!(json, format!("\"{}\"", code(v)));
            assert_eq!(serde_json::from_str::<T>(&json).unwrap(), v);
        }
        let e = serde_json::from_str::<T>("\"no such code\"").unwrap_err();
        assert!(e.to_string().contains("unknown variant"), "{e}");
    }

    #[test]
    fn a_value_without_a_code_is_refused_not_sent_as_another() {
        let three = Recovery::Plan { max_steps: 3 };
        assert!(serde_json::to_string(&three).is_err());
    }

    #[test]
    fn every_variant_is_written_and_read_as_its_code() {
        round_trip(&Reason::ALL, Reason::code);
        round_trip(&Margin::ALL, Margin::code);
        round_trip(&Strategy::ALL, Strategy::code);
        round_trip(&Objective::ALL, Objective::code);
        round_trip(&Recovery::ALL, Recovery::code);
        round_trip(&BasinEdge::ALL, BasinEdge::code);
        round_trip(&WalkStrategy::ALL, WalkStrategy::code);
    }
}
