//! Decoding a request (a JSON body or a query string) into its wire type, with every failure
//! as data: where, as a JSON pointer made from `serde_path_to_error`'s path, and what, in the
//! API's words. No message of serde's is parsed.
//!
//! `Strict` wraps the deserializer, and every visitor, access and seed it hands out, to do
//! what serde alone does not:
//! - take a struct only from a JSON object (serde's derive also takes an array of its fields,
//!   which has no keys to check against a typo);
//! - name what was expected in the API's words ("a number", not "f64"), chosen by the
//!   `deserialize_*` method that asked, and what was found ("the number `2.5`", not
//!   "floating point `2.5`"), chosen by serde's [`Unexpected`] variant;
//! - catch serde's errors about keys (missing, unknown, repeated) as data, in a `Stash`,
//!   before they become the deserializer's opaque error, so that the pointer can name the key
//!   (`/to_speed`, not the object that lacks it).
//!
//! The wrappers make inner visitors report to a `Caught` error, which holds the structure,
//! and turn it back into the deserializer's error on the way out.

use std::cell::Cell;
use std::fmt::{self, Display};

use serde::Deserialize;
use serde::de::{
    self, DeserializeOwned, DeserializeSeed, Deserializer, EnumAccess, Expected, MapAccess,
    SeqAccess, Unexpected, VariantAccess, Visitor,
};
use serde_path_to_error::Segment;

use super::error::ApiError;
use crate::wire::FieldError;

/// What was wrong with a key, caught as data.
#[derive(Debug, Clone, PartialEq, Eq)]
enum KeyError {
    /// A required key is absent.
    Missing(&'static str),
    /// A key the type does not have.
    Unknown(String, &'static [&'static str]),
    /// A key given twice (a query parameter repeated).
    Repeated(&'static str),
}

/// Where the wrappers keep the key error of a failed decode.
type Stash = Cell<Option<KeyError>>;

/// An inner visitor's error: the deserializer's own, or one of serde's structured errors.
#[derive(Debug)]
enum Caught<E> {
    Inner(E),
    Key(KeyError),
    /// What was found (in the API's words) and what the visitor expected.
    InvalidType(String, String),
    Custom(String),
}

impl<E: de::Error> Caught<E> {
    /// The deserializer's error for this one; a key error is stashed first. `expected` is the
    /// API's words for what the asking method expected, when it has them.
    fn into_inner(self, stash: &Stash, expected: Option<&'static str>) -> E {
        match self {
            Caught::Inner(e) => e,
            Caught::Key(k) => {
                let e = match &k {
                    KeyError::Missing(f) => E::missing_field(f),
                    KeyError::Unknown(f, expected) => E::unknown_field(f, expected),
                    KeyError::Repeated(f) => E::duplicate_field(f),
                };
                stash.set(Some(k));
                e
            }
            Caught::InvalidType(found, wanted) => E::custom(format_args!(
                "invalid type: {found}, expected {}",
                expected.unwrap_or(&wanted)
            )),
            Caught::Custom(m) => E::custom(m),
        }
    }
}

impl<E: Display> Display for Caught<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Caught::Inner(e) => e.fmt(f),
            Caught::Key(k) => write!(f, "{k:?}"),
            Caught::InvalidType(found, wanted) => {
                write!(f, "invalid type: {found}, expected {wanted}")
            }
            Caught::Custom(m) => f.write_str(m),
        }
    }
}

impl<E: de::Error> std::error::Error for Caught<E> {}

impl<E: de::Error> de::Error for Caught<E> {
    fn custom<T: Display>(msg: T) -> Self {
        Caught::Custom(msg.to_string())
    }
    fn invalid_type(unexp: Unexpected<'_>, exp: &dyn Expected) -> Self {
        Caught::InvalidType(found(&unexp), exp.to_string())
    }
    fn missing_field(field: &'static str) -> Self {
        Caught::Key(KeyError::Missing(field))
    }
    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        Caught::Key(KeyError::Unknown(field.to_owned(), expected))
    }
    fn duplicate_field(field: &'static str) -> Self {
        Caught::Key(KeyError::Repeated(field))
    }
}

/// What was found, in the API's words.
fn found(unexp: &Unexpected<'_>) -> String {
    match unexp {
        Unexpected::Float(x) => format!("the number `{x}`"),
        Unexpected::Signed(x) => format!("the whole number `{x}`"),
        Unexpected::Unsigned(x) => format!("the whole number `{x}`"),
        other => other.to_string(),
    }
}

/// Wraps a deserializer, visitor, seed or access, with the stash of this decode and, for a
/// visitor, the API's words for what it expects.
struct Strict<'s, T> {
    inner: T,
    stash: &'s Stash,
    expected: Option<&'static str>,
}

impl<'s, T> Strict<'s, T> {
    fn new(inner: T, stash: &'s Stash) -> Self {
        Strict {
            inner,
            stash,
            expected: None,
        }
    }

    fn wrap<U>(&self, inner: U) -> Strict<'s, U> {
        Strict::new(inner, self.stash)
    }
}

/// A struct's visitor: a sequence is refused.
struct StructOnly<'s, V>(Strict<'s, V>);

macro_rules! forward_deserialize {
    ($($method:ident $(= $words:literal)?),* $(,)?) => {$(
        fn $method<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, D::Error> {
            #[allow(unused_mut)]
            let mut visitor = Strict::new(visitor, self.stash);
            $(visitor.expected = Some($words);)?
            self.inner.$method(visitor)
        }
    )*};
}

impl<'de, D: Deserializer<'de>> Deserializer<'de> for Strict<'_, D> {
    type Error = D::Error;

    forward_deserialize!(
        deserialize_any,
        deserialize_bool,
        deserialize_i8 = "a whole number from -128 to 127",
        deserialize_i16 = "a whole number from -32768 to 32767",
        deserialize_i32 = "a whole number from -2147483648 to 2147483647",
        deserialize_i64 = "a whole number",
        deserialize_i128 = "a whole number",
        deserialize_u8 = "a whole number from 0 to 255",
        deserialize_u16 = "a whole number from 0 to 65535",
        deserialize_u32 = "a whole number from 0 to 4294967295",
        deserialize_u64 = "a whole number ≥ 0",
        deserialize_u128 = "a whole number ≥ 0",
        deserialize_f32 = "a number",
        deserialize_f64 = "a number",
        deserialize_char,
        deserialize_str,
        deserialize_string,
        deserialize_bytes,
        deserialize_byte_buf,
        deserialize_option,
        deserialize_unit,
        deserialize_seq,
        deserialize_map,
        deserialize_identifier,
        deserialize_ignored_any,
    );

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = self.wrap(visitor);
        self.inner.deserialize_unit_struct(name, visitor)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = self.wrap(visitor);
        self.inner.deserialize_newtype_struct(name, visitor)
    }

    fn deserialize_tuple<V: Visitor<'de>>(
        self,
        len: usize,
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = self.wrap(visitor);
        self.inner.deserialize_tuple(len, visitor)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        len: usize,
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = self.wrap(visitor);
        self.inner.deserialize_tuple_struct(name, len, visitor)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = StructOnly(self.wrap(visitor));
        self.inner.deserialize_struct(name, fields, visitor)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        let visitor = self.wrap(visitor);
        self.inner.deserialize_enum(name, variants, visitor)
    }

    fn is_human_readable(&self) -> bool {
        self.inner.is_human_readable()
    }
}

macro_rules! forward_visit {
    ($($method:ident: $ty:ty),* $(,)?) => {$(
        fn $method<E: de::Error>(self, v: $ty) -> Result<Self::Value, E> {
            let (stash, expected) = (self.stash, self.expected);
            self.inner.$method::<Caught<E>>(v).map_err(|e| e.into_inner(stash, expected))
        }
    )*};
}

/// The visitor methods of [`Strict`] but `visit_seq` and `expecting`: each runs the inner
/// visitor with its errors caught.
macro_rules! visitor_body {
    () => {
        forward_visit!(
            visit_bool: bool,
            visit_i8: i8,
            visit_i16: i16,
            visit_i32: i32,
            visit_i64: i64,
            visit_i128: i128,
            visit_u8: u8,
            visit_u16: u16,
            visit_u32: u32,
            visit_u64: u64,
            visit_u128: u128,
            visit_f32: f32,
            visit_f64: f64,
            visit_char: char,
            visit_str: &str,
            visit_borrowed_str: &'de str,
            visit_string: String,
            visit_bytes: &[u8],
            visit_borrowed_bytes: &'de [u8],
            visit_byte_buf: Vec<u8>,
        );

        fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
            let (stash, expected) = (self.stash, self.expected);
            self.inner.visit_none::<Caught<E>>().map_err(|e| e.into_inner(stash, expected))
        }

        fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
            let (stash, expected) = (self.stash, self.expected);
            self.inner.visit_unit::<Caught<E>>().map_err(|e| e.into_inner(stash, expected))
        }

        fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
            let d = self.wrap(d);
            self.inner.visit_some(d)
        }

        fn visit_newtype_struct<D: Deserializer<'de>>(
            self,
            d: D,
        ) -> Result<Self::Value, D::Error> {
            let d = self.wrap(d);
            self.inner.visit_newtype_struct(d)
        }

        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
            let (stash, expected) = (self.stash, self.expected);
            let map = self.wrap(map);
            self.inner.visit_map(map).map_err(|e| e.into_inner(stash, expected))
        }

        fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Self::Value, A::Error> {
            let (stash, expected) = (self.stash, self.expected);
            let data = self.wrap(data);
            self.inner.visit_enum(data).map_err(|e| e.into_inner(stash, expected))
        }
    };
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Strict<'_, V> {
    type Value = V::Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.expected {
            Some(words) => f.write_str(words),
            None => self.inner.expecting(f),
        }
    }

    visitor_body!();

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        let (stash, expected) = (self.stash, self.expected);
        let seq = self.wrap(seq);
        self.inner
            .visit_seq(seq)
            .map_err(|e| e.into_inner(stash, expected))
    }
}

impl<'s, V> std::ops::Deref for StructOnly<'s, V> {
    type Target = Strict<'s, V>;
    fn deref(&self) -> &Strict<'s, V> {
        &self.0
    }
}

impl<'de, V: Visitor<'de>> Visitor<'de> for StructOnly<'_, V> {
    type Value = V::Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON object")
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
        self.0.visit_map(map)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, _seq: A) -> Result<Self::Value, A::Error> {
        Err(de::Error::invalid_type(Unexpected::Seq, &self))
    }
}

impl<'de, S: DeserializeSeed<'de>> DeserializeSeed<'de> for Strict<'_, S> {
    type Value = S::Value;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        let d = self.wrap(d);
        self.inner.deserialize(d)
    }
}

impl<'de, A: SeqAccess<'de>> SeqAccess<'de> for Strict<'_, A> {
    type Error = Caught<A::Error>;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Self::Error> {
        let seed = self.wrap(seed);
        self.inner.next_element_seed(seed).map_err(Caught::Inner)
    }

    fn size_hint(&self) -> Option<usize> {
        self.inner.size_hint()
    }
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Strict<'_, A> {
    type Error = Caught<A::Error>;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Self::Error> {
        let seed = self.wrap(seed);
        self.inner.next_key_seed(seed).map_err(Caught::Inner)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, Self::Error> {
        let seed = self.wrap(seed);
        self.inner.next_value_seed(seed).map_err(Caught::Inner)
    }

    fn size_hint(&self) -> Option<usize> {
        self.inner.size_hint()
    }
}

impl<'de, 's, A: EnumAccess<'de>> EnumAccess<'de> for Strict<'s, A> {
    type Error = Caught<A::Error>;
    type Variant = Strict<'s, A::Variant>;

    fn variant_seed<V: DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, Self::Variant), Self::Error> {
        let (stash, seed) = (self.stash, self.wrap(seed));
        self.inner
            .variant_seed(seed)
            .map(|(value, variant)| (value, Strict::new(variant, stash)))
            .map_err(Caught::Inner)
    }
}

impl<'de, A: VariantAccess<'de>> VariantAccess<'de> for Strict<'_, A> {
    type Error = Caught<A::Error>;

    fn unit_variant(self) -> Result<(), Self::Error> {
        self.inner.unit_variant().map_err(Caught::Inner)
    }

    fn newtype_variant_seed<T: DeserializeSeed<'de>>(
        self,
        seed: T,
    ) -> Result<T::Value, Self::Error> {
        let seed = self.wrap(seed);
        self.inner.newtype_variant_seed(seed).map_err(Caught::Inner)
    }

    fn tuple_variant<V: Visitor<'de>>(
        self,
        len: usize,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        let visitor = self.wrap(visitor);
        self.inner
            .tuple_variant(len, visitor)
            .map_err(Caught::Inner)
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        let visitor = StructOnly(self.wrap(visitor));
        self.inner
            .struct_variant(fields, visitor)
            .map_err(Caught::Inner)
    }
}

/// Where a decode went wrong: the pointer, and the key error when there was one.
fn locate(path: &serde_path_to_error::Path, key: Option<&KeyError>) -> String {
    let mut out = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => {
                out.push('/');
                out.push_str(&index.to_string());
            }
            Segment::Map { key } | Segment::Enum { variant: key } => {
                out.push('/');
                out.push_str(&escape(key));
            }
            Segment::Unknown => {}
        }
    }
    // The path of a missing or repeated key is the object that has it (or lacks it); the
    // path of an unknown key is the key itself.
    if let Some(KeyError::Missing(f) | KeyError::Repeated(f)) = key {
        out.push('/');
        out.push_str(&escape(f));
    }
    out
}

/// Escapes a key for a JSON pointer (RFC 6901).
pub fn escape(key: &str) -> String {
    key.replace('~', "~0").replace('/', "~1")
}

/// What a key error of a query says: serde's words, "query parameter" for "field".
fn query_detail(key: &KeyError) -> String {
    match key {
        KeyError::Missing(f) => format!("missing query parameter `{f}`"),
        KeyError::Repeated(f) => format!("repeated query parameter `{f}`"),
        KeyError::Unknown(f, []) => {
            format!("unknown query parameter `{f}`, there are no query parameters")
        }
        KeyError::Unknown(f, [one]) => format!("unknown query parameter `{f}`, expected `{one}`"),
        KeyError::Unknown(f, many) => {
            let many: Vec<String> = many.iter().map(|k| format!("`{k}`")).collect();
            format!(
                "unknown query parameter `{f}`, expected one of {}",
                many.join(", ")
            )
        }
    }
}

/// Decodes a JSON body into `T`.
///
/// # Errors
/// [`ApiError::Malformed`] (400) when the body is not exactly one JSON value, with the pointer
/// where it broke; [`ApiError::Invalid`] (422) when it does not fit `T`: a wrong type, an
/// unknown or missing key, each at its pointer.
pub fn json<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    let stash = Stash::new(None);
    // The fast path: no path tracking (it allocates a string per key). Only a body that fails
    // is decoded again, with the path, to say where.
    let mut de = serde_json::Deserializer::from_slice(bytes);
    if let Ok(value) = T::deserialize(Strict::new(&mut de, &stash))
        && de.end().is_ok()
    {
        return Ok(value);
    }
    stash.set(None);
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let value: T = serde_path_to_error::deserialize(Strict::new(&mut de, &stash)).map_err(|e| {
        let key = stash.take();
        let pointer = locate(e.path(), key.as_ref());
        let inner = e.into_inner();
        match inner.classify() {
            // A body that does not fit is only "invalid" if it is JSON at all.
            serde_json::error::Category::Data if !well_formed(bytes) => ApiError::Malformed(
                FieldError::new("", "malformed JSON: the body is not one JSON value"),
            ),
            // serde's own words, with the position (a key error was made by serde too).
            serde_json::error::Category::Data => {
                ApiError::Invalid(vec![FieldError::new(pointer, inner.to_string())])
            }
            _ => ApiError::Malformed(FieldError::new(pointer, format!("malformed JSON: {inner}"))),
        }
    })?;
    de.end()
        .map_err(|e| ApiError::Malformed(FieldError::new("", format!("malformed JSON: {e}"))))?;
    Ok(value)
}

/// Whether `bytes` is exactly one JSON value (checked only on the error path).
fn well_formed(bytes: &[u8]) -> bool {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    de::IgnoredAny::deserialize(&mut de).is_ok() && de.end().is_ok()
}

/// Decodes a query string into `T` (which should refuse unknown keys): each parameter is
/// checked like a body's key, its pointer `/name`.
///
/// # Errors
/// [`ApiError::Invalid`] with the offending parameter.
pub fn query<T: DeserializeOwned>(query: &str) -> Result<T, ApiError> {
    let stash = Stash::new(None);
    let de = serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
    serde_path_to_error::deserialize(Strict::new(de, &stash)).map_err(|e| {
        let key = stash.take();
        let pointer = locate(e.path(), key.as_ref());
        let detail = key.map_or_else(
            || format!("invalid value: {}", e.inner()),
            |k| query_detail(&k),
        );
        ApiError::Invalid(vec![FieldError::new(pointer, detail)])
    })
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Inner {
        x: f64,
    }

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Outer {
        inner: Inner,
        list: Option<Vec<f64>>,
    }

    fn failure(body: &str) -> (String, String, bool) {
        match json::<Outer>(body.as_bytes()) {
            Err(ApiError::Invalid(e)) => (e[0].pointer.clone(), e[0].detail.clone(), false),
            Err(ApiError::Malformed(e)) => (e.pointer.clone(), e.detail.clone(), true),
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn objects_and_lists_decode_as_serde_would() {
        assert_eq!(
            json::<Outer>(br#"{"inner": {"x": 1.5}, "list": [1, 2]}"#).unwrap(),
            Outer {
                inner: Inner { x: 1.5 },
                list: Some(vec![1.0, 2.0])
            }
        );
    }

    #[test]
    fn an_array_where_a_struct_belongs_is_refused_at_any_depth() {
        let (pointer, detail, malformed) = failure("[[1.5], null]");
        assert_eq!((pointer.as_str(), malformed), ("", false));
        assert!(
            detail.starts_with("invalid type: sequence, expected a JSON object"),
            "{detail}"
        );
        let (pointer, detail, _) = failure(r#"{"inner": [1.5]}"#);
        assert_eq!(pointer, "/inner");
        assert!(detail.contains("expected a JSON object"), "{detail}");
    }

    #[test]
    fn errors_name_no_rust_type() {
        let (_, detail, _) = failure("0.3");
        assert!(!detail.contains("Outer"), "{detail}");
        assert!(detail.contains("expected a JSON object"), "{detail}");
    }

    #[test]
    fn a_wrong_type_says_what_is_expected_in_the_api_s_words() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct N {
            count: u32,
        }
        let detail = |body: &str| match json::<N>(body.as_bytes()) {
            Err(ApiError::Invalid(e)) => e[0].detail.clone(),
            other => panic!("unexpected {other:?}"),
        };
        let d = detail(r#"{"count": 2.5}"#);
        assert!(d.contains("the number `2.5`"), "{d}");
        assert!(d.contains("a whole number from 0 to 4294967295"), "{d}");
        assert!(!d.contains("u32") && !d.contains("floating point"), "{d}");
        let d = detail(r#"{"count": "x"}"#);
        assert!(d.contains("a whole number from 0 to 4294967295"), "{d}");
        let (pointer, detail, _) = failure(r#"{"inner": {"x": "a"}}"#);
        assert_eq!(pointer, "/inner/x");
        assert!(detail.contains("expected a number"), "{detail}");
    }

    #[test]
    fn a_wrong_type_points_at_the_value() {
        assert_eq!(failure(r#"{"inner": {"x": "a"}}"#).0, "/inner/x");
        assert_eq!(
            failure(r#"{"inner": {"x": 1}, "list": [1, "b"]}"#).0,
            "/list/1"
        );
    }

    #[test]
    fn an_unknown_key_points_at_the_key() {
        let (pointer, detail, _) = failure(r#"{"inner": {"x": 1, "y/z": 2}}"#);
        assert_eq!(pointer, "/inner/y~1z");
        assert!(
            detail.starts_with("unknown field `y/z`, expected `x`"),
            "{detail}"
        );
    }

    #[test]
    fn a_missing_key_points_at_where_it_belongs() {
        let (pointer, detail, _) = failure(r#"{"inner": {}}"#);
        assert_eq!(pointer, "/inner/x");
        assert!(detail.starts_with("missing field `x`"), "{detail}");
        assert_eq!(failure(r#"{"list": null}"#).0, "/inner");
    }

    #[test]
    fn bad_syntax_and_trailing_data_are_malformed() {
        assert!(failure(r#"{"inner": "#).2);
        assert!(failure(r#"{"inner": {"x": 1}} x"#).2);
        assert!(failure(r#"{"inner": {"x": 1}, "list": [1, "b"] x"#).2);
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Q {
        resolution: Option<usize>,
        min_speed: Option<f64>,
        grid: Option<bool>,
    }

    fn query_failure(q: &str) -> (String, String) {
        match query::<Q>(q) {
            Err(ApiError::Invalid(e)) => (e[0].pointer.clone(), e[0].detail.clone()),
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn good_parameters_parse() {
        let q: Q = query("resolution=11&min_speed=0.2&grid=true").unwrap();
        assert_eq!(q.resolution, Some(11));
        assert_eq!(q.min_speed, Some(0.2));
        assert_eq!(q.grid, Some(true));
        assert!(query::<Q>("").is_ok());
    }

    #[test]
    fn a_bad_parameter_is_named_by_its_pointer() {
        assert_eq!(query_failure("resolution=many").0, "/resolution");
        assert_eq!(query_failure("resolution=-3").0, "/resolution");
        assert_eq!(query_failure("min_speed=x&resolution=3").0, "/min_speed");
        assert_eq!(query_failure("colour=red").0, "/colour");
        assert_eq!(query_failure("grid=maybe").0, "/grid");
        let (pointer, detail) = query_failure("resolution=3&resolution=4");
        assert_eq!(
            (pointer.as_str(), detail.as_str()),
            ("/resolution", "repeated query parameter `resolution`")
        );
        assert!(
            query_failure("colour=red")
                .1
                .starts_with("unknown query parameter `colour`, expected one of `resolution`")
        );
        assert!(
            query_failure("resolution=many")
                .1
                .starts_with("invalid value: ")
        );
    }
}
