//! SI values: every answer that carries a dimensional quantity declares it once, with its
//! [`Dimension`], in its [`Dimensional`] impl; its `si` object ([`Si`]) and that object's
//! schema in the spec are both made from that one declaration.
//!
//! An SI key is the non-dimensional key with its unit's suffix (`step_length` → `step_length_m`),
//! so a reader (or a test) can pair every SI value with the number it scales. The declaration
//! names the SI key itself (a static string: no allocation per answer) and the dimension, whose
//! suffix a test checks against the key.

use std::borrow::Cow;
use std::fmt;

use serde::de::{MapAccess, SeqAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, Schema, Type};
use utoipa::openapi::{RefOr, schema::SchemaType};

use crate::gait::Units;

/// What a quantity measures, and so its SI unit, the suffix of its SI key and its scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// Per ℓ; in m.
    Length,
    /// Per √(ℓ/g); in s.
    Time,
    /// Per √(gℓ); in m/s (a stance-leg angular speed too: the hip's speed).
    Speed,
    /// Per M√(gℓ); in N·s.
    Impulse,
    /// Per Mgℓ; in J.
    Energy,
    /// Per Mg; in N.
    Force,
}

impl Dimension {
    /// The suffix of an SI key.
    #[must_use]
    pub const fn suffix(self) -> &'static str {
        match self {
            Dimension::Length => "_m",
            Dimension::Time => "_s",
            Dimension::Speed => "_mps",
            Dimension::Impulse => "_ns",
            Dimension::Energy => "_j",
            Dimension::Force => "_n",
        }
    }

    /// The unit, for the spec.
    const fn unit(self) -> &'static str {
        match self {
            Dimension::Length => "m",
            Dimension::Time => "s",
            Dimension::Speed => "m/s",
            Dimension::Impulse => "N·s",
            Dimension::Energy => "J",
            Dimension::Force => "N",
        }
    }

    /// `x` in SI units.
    #[must_use]
    pub fn si(self, x: f64, u: &Units) -> f64 {
        match self {
            Dimension::Length => u.length_m(x),
            Dimension::Time => u.time_s(x),
            Dimension::Speed => u.speed_mps(x),
            Dimension::Impulse => u.impulse_ns(x),
            Dimension::Energy => u.energy_j(x),
            Dimension::Force => u.force_n(x),
        }
    }
}

/// An answer with dimensional quantities: it lists each once, in the order of its `si` object.
pub trait Dimensional: Default {
    /// Writes every dimensional quantity to `si`.
    fn quantities(&self, si: &mut impl Sink);
}

/// What a [`Dimensional`] answer writes its quantities to (its SI values, or its SI schema).
pub trait Sink {
    /// A quantity; `key` is its SI key.
    fn number(&mut self, key: &'static str, dimension: Dimension, x: f64);
    /// A quantity that an answer may lack (null then).
    fn maybe(&mut self, key: &'static str, dimension: Dimension, x: Option<f64>);
    /// A quantity that only some answers have (absent, not null, in the others: the terrain's).
    fn optional(&mut self, key: &'static str, dimension: Dimension, x: Option<f64>);
    /// A list of quantities of one dimension.
    fn list(&mut self, key: &'static str, dimension: Dimension, xs: &[f64]);
    /// A part of the answer with quantities of its own, as an object (omitted when `None`).
    fn nested<T: Dimensional>(&mut self, key: &'static str, x: Option<&T>);
    /// The units themselves: `leg_length_m`, `gravity_mps2`, `mass_kg`.
    fn units(&mut self);
}

/// One SI value.
#[derive(Debug, Clone, PartialEq)]
pub enum SiValue {
    /// A number.
    Number(f64),
    /// No value (the answer has none there either).
    Null,
    /// Numbers.
    List(Vec<f64>),
    /// An object of SI values.
    Object(Si),
}

/// The SI values of an answer, in the order its type declares them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Si(Vec<(Cow<'static, str>, SiValue)>);

impl Si {
    /// The SI values of `answer` in `units`.
    #[must_use]
    pub fn of<T: Dimensional>(answer: &T, units: &Units) -> Self {
        let mut writer = Writer {
            units,
            si: Si(Vec::with_capacity(16)),
        };
        answer.quantities(&mut writer);
        writer.si
    }

    /// The value of `key`.
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&SiValue> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }

    /// The number at `key`, when there is one.
    #[must_use]
    pub fn number(&self, key: &str) -> Option<f64> {
        match self.get(key) {
            Some(SiValue::Number(x)) => Some(*x),
            _ => None,
        }
    }

    /// The keys and values, in order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &SiValue)> {
        self.0.iter().map(|(k, v)| (k.as_ref(), v))
    }

    /// The SI keys of `T`'s answers, in order, with their dimensions (`None` for a nested
    /// object or a given value): e.g. a CSV table's SI columns.
    #[must_use]
    pub fn keys_of<T: Dimensional>() -> Vec<(&'static str, Option<Dimension>)> {
        let mut keys = Keys(Vec::new());
        T::default().quantities(&mut keys);
        keys.0
    }
}

/// The keys of the units in an `si` object, and what they are.
const UNITS: [(&str, &str); 3] = [
    ("leg_length_m", "ℓ used, m."),
    ("gravity_mps2", "g used, m/s²."),
    ("mass_kg", "M used, kg."),
];

/// Makes an [`Si`].
struct Writer<'a> {
    units: &'a Units,
    si: Si,
}

impl Sink for Writer<'_> {
    fn number(&mut self, key: &'static str, dimension: Dimension, x: f64) {
        let v = SiValue::Number(dimension.si(x, self.units));
        self.si.0.push((Cow::Borrowed(key), v));
    }

    fn maybe(&mut self, key: &'static str, dimension: Dimension, x: Option<f64>) {
        let v = x.map_or(SiValue::Null, |x| {
            SiValue::Number(dimension.si(x, self.units))
        });
        self.si.0.push((Cow::Borrowed(key), v));
    }

    fn optional(&mut self, key: &'static str, dimension: Dimension, x: Option<f64>) {
        if let Some(x) = x {
            self.number(key, dimension, x);
        }
    }

    fn list(&mut self, key: &'static str, dimension: Dimension, xs: &[f64]) {
        let v = SiValue::List(xs.iter().map(|&x| dimension.si(x, self.units)).collect());
        self.si.0.push((Cow::Borrowed(key), v));
    }

    fn nested<T: Dimensional>(&mut self, key: &'static str, x: Option<&T>) {
        if let Some(x) = x {
            let v = SiValue::Object(Si::of(x, self.units));
            self.si.0.push((Cow::Borrowed(key), v));
        }
    }

    fn units(&mut self) {
        let u = self.units;
        for (key, x) in [
            ("leg_length_m", u.leg_length_m()),
            ("gravity_mps2", u.gravity_mps2()),
            ("mass_kg", u.mass_kg()),
        ] {
            self.si.0.push((Cow::Borrowed(key), SiValue::Number(x)));
        }
    }
}

/// Lists the keys.
struct Keys(Vec<(&'static str, Option<Dimension>)>);

impl Sink for Keys {
    fn number(&mut self, key: &'static str, dimension: Dimension, _: f64) {
        self.0.push((key, Some(dimension)));
    }
    fn maybe(&mut self, key: &'static str, dimension: Dimension, _: Option<f64>) {
        self.0.push((key, Some(dimension)));
    }
    fn optional(&mut self, key: &'static str, dimension: Dimension, _: Option<f64>) {
        self.0.push((key, Some(dimension)));
    }
    fn list(&mut self, key: &'static str, dimension: Dimension, _: &[f64]) {
        self.0.push((key, Some(dimension)));
    }
    fn nested<T: Dimensional>(&mut self, key: &'static str, _: Option<&T>) {
        self.0.push((key, None));
    }
    fn units(&mut self) {
        self.0.extend(UNITS.map(|(key, _)| (key, None)));
    }
}

/// Builds the schema of an `si` object.
struct SchemaSink(ObjectBuilder);

impl SchemaSink {
    fn add(&mut self, key: &'static str, schema: impl Into<RefOr<Schema>>, required: bool) {
        let object = std::mem::take(&mut self.0).property(key, schema);
        self.0 = if required {
            object.required(key)
        } else {
            object
        };
    }

    fn number(dimension: Dimension, nullable: bool) -> ObjectBuilder {
        let ty = if nullable {
            SchemaType::from_iter([Type::Number, Type::Null])
        } else {
            SchemaType::new(Type::Number)
        };
        let null = if nullable {
            " (null where the answer has none)"
        } else {
            ""
        };
        ObjectBuilder::new()
            .schema_type(ty)
            .description(Some(format!("In {}{null}.", dimension.unit())))
    }
}

impl Sink for SchemaSink {
    fn number(&mut self, key: &'static str, dimension: Dimension, _: f64) {
        self.add(key, Self::number(dimension, false), true);
    }
    fn maybe(&mut self, key: &'static str, dimension: Dimension, _: Option<f64>) {
        self.add(key, Self::number(dimension, true), true);
    }
    fn optional(&mut self, key: &'static str, dimension: Dimension, _: Option<f64>) {
        self.add(key, Self::number(dimension, false), false);
    }
    fn list(&mut self, key: &'static str, dimension: Dimension, _: &[f64]) {
        let items = ArrayBuilder::new().items(Self::number(dimension, false));
        self.add(key, items, true);
    }
    fn nested<T: Dimensional>(&mut self, key: &'static str, _: Option<&T>) {
        self.add(key, schema::<T>(), false);
    }
    fn units(&mut self) {
        for (key, description) in UNITS {
            let number = ObjectBuilder::new()
                .schema_type(Type::Number)
                .description(Some(description));
            self.add(key, number, true);
        }
    }
}

/// The schema of `T`'s `si` object (for `#[schema(schema_with = ...)]`).
#[must_use]
pub fn schema<T: Dimensional>() -> Schema {
    let mut sink = SchemaSink(ObjectBuilder::new().description(Some(
        "SI values, when `units` were given: each key is the non-dimensional key with its unit's suffix.",
    )));
    T::default().quantities(&mut sink);
    Schema::Object(sink.0.build())
}

impl Serialize for Si {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k.as_ref(), v)?;
        }
        map.end()
    }
}

impl Serialize for SiValue {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            SiValue::Number(x) => serializer.serialize_f64(*x),
            SiValue::Null => serializer.serialize_none(),
            SiValue::List(xs) => xs.serialize(serializer),
            SiValue::Object(si) => si.serialize(serializer),
        }
    }
}

impl<'de> Deserialize<'de> for Si {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        match SiValue::deserialize(deserializer)? {
            SiValue::Object(si) => Ok(si),
            _ => Err(serde::de::Error::custom(
                "an si object must be a JSON object",
            )),
        }
    }
}

impl<'de> Deserialize<'de> for SiValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(SiVisitor)
    }
}

struct SiVisitor;

impl<'de> Visitor<'de> for SiVisitor {
    type Value = SiValue;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an SI value: a number, null, a list of numbers or an object")
    }

    fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<SiValue, E> {
        Ok(SiValue::Number(x))
    }

    fn visit_i64<E: serde::de::Error>(self, x: i64) -> Result<SiValue, E> {
        Ok(SiValue::Number(x as f64))
    }

    fn visit_u64<E: serde::de::Error>(self, x: u64) -> Result<SiValue, E> {
        Ok(SiValue::Number(x as f64))
    }

    fn visit_unit<E: serde::de::Error>(self) -> Result<SiValue, E> {
        Ok(SiValue::Null)
    }

    fn visit_none<E: serde::de::Error>(self) -> Result<SiValue, E> {
        Ok(SiValue::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<SiValue, A::Error> {
        let mut xs = Vec::new();
        while let Some(x) = seq.next_element::<f64>()? {
            xs.push(x);
        }
        Ok(SiValue::List(xs))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<SiValue, A::Error> {
        let mut si = Si::default();
        while let Some((k, v)) = map.next_entry::<String, SiValue>()? {
            si.0.push((Cow::Owned(k), v));
        }
        Ok(SiValue::Object(si))
    }
}
