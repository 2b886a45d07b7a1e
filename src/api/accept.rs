//! Content negotiation by the `Accept` header (RFC 9110 §12.5.1).
//!
//! Each offered media type gets the quality of the most specific media range that matches it
//! (`type/subtype` with parameters, then `type/subtype`, then `type/*`, then `*/*`): a more
//! specific range wins even when its q is lower, so `application/json;q=0, */*` refuses JSON.
//! A type with q = 0 is not acceptable. The offered type with the highest quality is chosen; on a
//! tie, the one the endpoint offers first. No `Accept` (or an empty one) accepts anything.
//! Ranges that do not parse are ignored.

/// A format an endpoint answers in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `application/json`.
    Json,
    /// `text/csv; charset=utf-8`.
    Csv,
    /// `image/svg+xml`.
    Svg,
}

impl Format {
    /// The `Content-Type` of an answer in this format.
    #[must_use]
    pub const fn content_type(self) -> &'static str {
        match self {
            Format::Json => "application/json",
            Format::Csv => "text/csv; charset=utf-8",
            Format::Svg => "image/svg+xml",
        }
    }
}

/// One media range of an `Accept` header: type, subtype, parameters and weight.
struct Range<'a> {
    kind: &'a str,
    subtype: &'a str,
    params: Vec<(&'a str, &'a str)>,
    q: f64,
}

/// The media ranges of an `Accept` value (those that parse).
fn ranges(accept: &str) -> impl Iterator<Item = Range<'_>> {
    accept.split(',').filter_map(|part| {
        let mut pieces = part.split(';');
        let (kind, subtype) = pieces.next()?.trim().split_once('/')?;
        let (kind, subtype) = (kind.trim(), subtype.trim());
        let token = |s: &str| {
            !s.is_empty()
                && s.bytes()
                    .all(|b| b.is_ascii_graphic() && !b"()<>@,;:\\\"/[]?={}".contains(&b))
        };
        if !token(kind) || !token(subtype) || (kind == "*" && subtype != "*") {
            return None;
        }
        let mut params = Vec::new();
        let mut q = 1.0;
        for p in pieces {
            let (name, value) = p.trim().split_once('=')?;
            let (name, value) = (name.trim(), value.trim().trim_matches('"'));
            if name.eq_ignore_ascii_case("q") {
                q = qvalue(value)?;
                // Anything after the weight is an extension, not a media-type parameter.
                break;
            }
            params.push((name, value));
        }
        Some(Range {
            kind,
            subtype,
            params,
            q,
        })
    })
}

/// A qvalue: 0 to 1 with at most three decimals.
fn qvalue(v: &str) -> Option<f64> {
    let ok = match v.split_once('.') {
        None => v == "0" || v == "1",
        Some((int, frac)) => {
            frac.len() <= 3
                && frac.bytes().all(|b| b.is_ascii_digit())
                && (int == "0" || (int == "1" && frac.bytes().all(|b| b == b'0')))
        }
    };
    ok.then(|| v.parse().ok()).flatten()
}

/// How specific a range is for a type it matches (higher wins), or `None` when it does not
/// match `kind/subtype` with `params`.
fn specificity(r: &Range<'_>, kind: &str, subtype: &str, params: &[(&str, &str)]) -> Option<usize> {
    if r.kind == "*" {
        return Some(0);
    }
    if !r.kind.eq_ignore_ascii_case(kind) {
        return None;
    }
    if r.subtype == "*" {
        return Some(1);
    }
    if !r.subtype.eq_ignore_ascii_case(subtype) {
        return None;
    }
    let has = |(n, v): &(&str, &str)| {
        params
            .iter()
            .any(|(pn, pv)| pn.eq_ignore_ascii_case(n) && pv.eq_ignore_ascii_case(v))
    };
    r.params.iter().all(has).then_some(2 + r.params.len())
}

/// The quality an `Accept` value gives a media type (`type/subtype;param=value...`): that of
/// the most specific range matching it, 0 when none does; 1 without an `Accept`.
///
/// # Examples
/// ```
/// use compass_gait::api::accept::quality;
/// let accept = "text/*;q=0.3, text/plain;q=0.7, text/plain;format=flowed, */*;q=0.5";
/// assert_eq!(quality(Some(accept), "text/plain;format=flowed"), 1.0);
/// assert_eq!(quality(Some(accept), "text/plain"), 0.7);
/// assert_eq!(quality(Some(accept), "text/html"), 0.3);
/// assert_eq!(quality(Some(accept), "image/jpeg"), 0.5);
/// ```
#[must_use]
pub fn quality(accept: Option<&str>, media_type: &str) -> f64 {
    let Some(accept) = accept.filter(|a| !a.trim().is_empty()) else {
        return 1.0;
    };
    let mut pieces = media_type.split(';');
    let Some((kind, subtype)) = pieces.next().and_then(|t| t.trim().split_once('/')) else {
        return 0.0;
    };
    let params: Vec<(&str, &str)> = pieces
        .filter_map(|p| p.trim().split_once('='))
        .map(|(n, v)| (n.trim(), v.trim()))
        .collect();
    ranges(accept)
        .filter_map(|r| specificity(&r, kind, subtype, &params).map(|s| (s, r.q)))
        // The most specific match; of equally specific ones, the first.
        .fold(None, |best: Option<(usize, f64)>, (s, q)| match best {
            Some((bs, _)) if bs >= s => best,
            _ => Some((s, q)),
        })
        .map_or(0.0, |(_, q)| q)
}

/// The best of `offered` for an `Accept` value; `None` when none is acceptable.
#[must_use]
pub fn negotiate(accept: Option<&str>, offered: &[Format]) -> Option<Format> {
    offered
        .iter()
        .map(|&f| (f, quality(accept, f.content_type())))
        .filter(|&(_, q)| q > 0.0)
        .fold(None, |best: Option<(Format, f64)>, (f, q)| match best {
            Some((_, bq)) if bq >= q => best,
            _ => Some((f, q)),
        })
        .map(|(f, _)| f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RFC 9110 §12.5.1's example of quality values.
    #[test]
    fn the_rfc_example_gives_each_type_its_most_specific_quality() {
        let accept = "text/*;q=0.3, text/plain;q=0.7, text/plain;format=flowed, \
                      text/plain;format=fixed;q=0.4, */*;q=0.5";
        for (media, q) in [
            ("text/plain;format=flowed", 1.0),
            ("text/plain", 0.7),
            ("text/html", 0.3),
            ("image/jpeg", 0.5),
            ("text/plain;format=fixed", 0.4),
            // A parameter no range names: the range without parameters applies.
            ("text/plain;format=other", 0.7),
        ] {
            assert_eq!(quality(Some(accept), media), q, "{media}");
        }
    }

    /// RFC 9110 §12.5.1: "Media ranges can be overridden by more specific media ranges or
    /// specific media types", in the order of its example.
    #[test]
    fn more_specific_ranges_override_less_specific_ones() {
        let accept = "text/*, text/plain, text/plain;format=flowed, */*";
        let r: Vec<Range<'_>> = ranges(accept).collect();
        let (k, s, p) = ("text", "plain", [("format", "flowed")]);
        let spec: Vec<Option<usize>> = r.iter().map(|r| specificity(r, k, s, &p)).collect();
        assert!(
            spec[2] > spec[1] && spec[1] > spec[0] && spec[0] > spec[3],
            "{spec:?}"
        );
    }

    #[test]
    fn q_zero_refuses_even_under_a_wildcard() {
        let json = [Format::Json];
        assert_eq!(negotiate(Some("application/json;q=0, */*"), &json), None);
        assert_eq!(
            negotiate(
                Some("application/json;q=0, */*"),
                &[Format::Json, Format::Csv]
            ),
            Some(Format::Csv)
        );
        assert_eq!(negotiate(Some("*/*;q=0"), &json), None);
        assert_eq!(
            negotiate(Some("*/*;q=0, application/json"), &json),
            Some(Format::Json)
        );
        assert_eq!(
            negotiate(Some("text/csv;q=0"), &[Format::Json, Format::Csv]),
            None
        );
    }

    #[test]
    fn accept_headers_choose_the_format() {
        let both = [Format::Json, Format::Csv];
        for (accept, want) in [
            (None, Some(Format::Json)),
            (Some(""), Some(Format::Json)),
            (Some("text/csv"), Some(Format::Csv)),
            (Some("*/*"), Some(Format::Json)),
            (
                Some("text/csv;q=0.5, application/json;q=0.4"),
                Some(Format::Csv),
            ),
            (Some("application/json, text/csv"), Some(Format::Json)),
            (Some("text/csv;charset=utf-8"), Some(Format::Csv)),
            (Some("TEXT/CSV"), Some(Format::Csv)),
            (Some("text/csv;charset=latin1"), None),
            (Some("image/png"), None),
            (Some("text/csv;q=0"), None),
        ] {
            assert_eq!(negotiate(accept, &both), want, "{accept:?}");
        }
    }

    #[test]
    fn json_only_routes_take_any_accept_that_allows_json() {
        let json = |a: Option<&str>| negotiate(a, &[Format::Json]).is_some();
        for ok in [
            None,
            Some(""),
            Some("*/*"),
            Some("application/json"),
            Some("application/*"),
            Some("application/problem+json, application/json"),
            Some("text/csv, application/json;q=0.1"),
            Some("application/json;q=0.001"),
        ] {
            assert!(json(ok), "{ok:?}");
        }
        for no in [
            Some("text/csv"),
            Some("image/png"),
            Some("application/json;q=0"),
            Some("application/json;q=0.0"),
            // Only errors acceptable: a success is JSON, which it does not allow.
            Some("application/problem+json"),
            Some("application/json;q=0, */*"),
        ] {
            assert!(!json(no), "{no:?}");
        }
    }

    #[test]
    fn ranges_that_do_not_parse_are_ignored() {
        let json = [Format::Json];
        for bad in [
            "json",
            "application/json;q=2",
            "application/json;q=abc",
            "*/json",
            "/",
        ] {
            assert_eq!(negotiate(Some(bad), &json), None, "{bad}");
        }
        assert_eq!(
            negotiate(Some("nonsense, application/json"), &json),
            Some(Format::Json)
        );
    }
}
